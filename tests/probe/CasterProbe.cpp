// caster_probe: our CPU ray caster against VTK's vtkFixedPointVolumeRayCastMapper on the real
// scenes, frame by frame interleaved in one process (the machine is shared, so only the ratios
// hold). A measuring tool for issue 16's per-step gains, not a test.
//
//   xvfb-run -a caster_probe [--size N] [--frames N] [--threads N] [--scenes lidc,cthead,...]
//                            [--no-vtk] [--resample 512] [--methods unlit,phong]
//                            [--gradients]
//
// Prints per scene and method: our median ms, VTK's median ms, the median of per-frame ratios
// ours / VTK (unlit against vtk-cpu, phong against vtk-cpu-shaded), and the samples per ray.
// With --no-vtk it prints our median wall and process CPU time per frame instead (CPU time
// summed over threads: for A/B comparisons of two builds while others load the machine).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "bench/FrameTiming.h"
#include "bench/RealScenes.h"
#include "bench/VtkPeer.h"
#include "core/CpuRayCaster.h"
#include "core/Image.h"
#include "core/PreparedScene.h"

using namespace diaphane;
using namespace diaphane::bench;

namespace {

/// CPU time of the whole process (every thread), ms: under load it moves less than wall time.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

}  // namespace

int main(int argc, char** argv) {
    int size = 512, frames = 9, threads = 2, resample = 0;
    bool vtk = true;
    PrepareOptions prepareOptions;
    std::vector<std::string> only, methods = {"unlit", "phong"};
    std::string outDir;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
        if (a == "--size")
            size = std::atoi(next().c_str());
        else if (a == "--frames")
            frames = std::atoi(next().c_str());
        else if (a == "--threads")
            threads = std::atoi(next().c_str());
        else if (a == "--scenes")
            only = splitCommaList(next());
        else if (a == "--no-vtk")
            vtk = false;
        else if (a == "--gradients")
            prepareOptions.gradients = true;
        else if (a == "--methods")
            methods = splitCommaList(next());
        else if (a == "--resample")
            resample = std::atoi(next().c_str());
        else if (a == "--out")
            outDir = next();
        else {
            std::fprintf(stderr, "unknown option %s\n", a.c_str());
            return 2;
        }
    }
    std::vector<std::string> notes;
    RealSceneOptions ro;
    ro.dataRoot = defaultDataRoot();
    ro.workDir = "/tmp/caster_probe";
    ro.only = only;
    const std::vector<RealScene> scenes = makeRealScenes(ro, notes);
    for (const std::string& n : notes) std::printf("note: %s\n", n.c_str());
    for (const RealScene& rs : scenes) {
        BenchScene bs = rs.bench;
        if (resample > 0) bs = resampledTo(bs, resample);
        const Scene& scene = bs.scene;
        PreparedScene prepared;
        RenderSettings s;
        s.threads = threads;
        s.method = Method::Unlit;
        if (std::getenv("PROBE_NO_SKIP")) s.emptySpaceSkipping = false;
        prepared.prepare(scene, s);
        const CpuRayCaster caster(prepared);
        const double stepMm = s.stepFactor * scene.referenceStepMm();
        const glm::ivec3 d = scene.volume->dims();
        std::printf("%s %dx%dx%d at %dx%d, %d threads\n", bs.id.c_str(), d.x, d.y, d.z, size, size,
                    threads);
        for (Method m : {Method::Unlit, Method::Phong}) {
            if (std::find(methods.begin(), methods.end(), methodName(m)) == methods.end()) continue;
            s.method = m;
            prepared.prepare(scene, s, prepareOptions);  // phong: the gradient volume
            if (m == Method::Phong && prepared.gradients()) {
                std::printf("  gradient volume %.1f MiB (%s)\n",
                            double(prepared.gradients()->bytes()) / (1024.0 * 1024.0),
                            prepared.gradients()->exact() ? "exact" : "quantised");
            }
            RayCastStats st;
            const Image img = caster.render(scene.camera, size, size, s, &st);
            if (!outDir.empty()) {
                writePng(outDir + "/" + bs.id + "-" + std::string(methodName(m)) + ".png", img,
                         ToneMapping{});
            }
            auto ours = [&](int f) { caster.render(movedCamera(scene.camera, f), size, size, s); };
            const double spr = double(st.samples) / (double(size) * size);
            const double skipped = double(st.skippedBlocks) / (double(size) * size);
            if (!vtk) {
                Timing cpu;
                const Timing t = timeFrames(frames, [&](int f) {
                    const double c0 = processCpuMs();
                    ours(f);
                    cpu.ms.push_back(processCpuMs() - c0);
                });
                std::printf(
                    "  %-6s ours %8.1f ms  cpu %8.1f ms  samples/pixel %.1f  skipped blocks/pixel "
                    "%.1f\n",
                    std::string(methodName(m)).c_str(), t.median(), cpu.median(), spr, skipped);
                continue;
            }
            VtkPeer peer(scene, prepared.classification(), size, size, VtkMapper::Cpu,
                         m == Method::Phong, stepMm, threads);
            peer.renderFrame(scene.camera);
            const PairedTiming p = timeInterleaved(
                frames, ours, [&](int f) { peer.renderFrame(movedCamera(scene.camera, f)); });
            std::printf("  %-6s ours %8.1f ms  %-15s %8.1f ms  ratio %.3f  samples/pixel %.1f\n",
                        std::string(methodName(m)).c_str(), p.subject.median(), peer.name().c_str(),
                        p.baseline.median(), p.ratio(), spr);
        }
        std::fflush(stdout);
    }
    return 0;
}
