// fluence_probe: method fluence (PreparedScene's solved fluence, read by CpuRayCaster) on the
// benchmark's scenes, standalone. For each scene of `diaphane-cli bench --quick` it prepares the
// fluence with each configuration asked for, renders the bench's camera with the CPU ray caster
// and compares with the cached path-traced reference by the project's ImageMetrics: build time,
// RMSE, SSIM and the least-squares exposure gain, next to phong, shadow and templates-cached
// rendered in the same run. Images go to --out as PNG.
//
//   fluence_probe --cache /tmp/solver-refcache --out /tmp/probe [--scenes head,hand-colour]
//                 [--config "cell=0,avg=8"]...
//
// Configuration keys (FluenceSettings): cell (mm, 0 = the plan's rule), f (cells of f voxels),
// across (cells across the largest extent), budget (most cells), avg (averaged sweeps), coarse
// (1: the coarse first level that follows an edit, coarse-across and coarse-iter its size),
// steps (camera-ray step factors, '/'-separated, rendered from the same solve), nojitter (1: the
// same without the per-pixel jitter), sgain (0: without FluencePlan::surfaceGainFor).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench/BenchPlan.h"
#include "bench/BenchScenes.h"
#include "bench/ReferenceCache.h"
#include "core/CpuRayCaster.h"
#include "core/FluenceSolver.h"
#include "core/ImageMetrics.h"
#include "support/Preparing.h"

using namespace diaphane;

namespace {

std::map<std::string, std::string> parseConfig(const std::string& text) {
    std::map<std::string, std::string> kv;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const auto eq = item.find('=');
        if (eq != std::string::npos) kv[item.substr(0, eq)] = item.substr(eq + 1);
    }
    return kv;
}

double number(const std::map<std::string, std::string>& kv, const std::string& key, double def) {
    const auto it = kv.find(key);
    return it == kv.end() ? def : std::atof(it->second.c_str());
}

double msSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// Process CPU time, ms: on a shared machine the wall clock says more about the others' load.
double cpuMs() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

void row(const std::string& scene, const std::string& solver, const std::string& options, double ms,
         double cpu, const ImageComparison& c, double phongRmse) {
    std::printf("| %s | %s | %s | %.0f | %.0f | %.4f | %.3f | %.3f | %.2f |\n", scene.c_str(),
                solver.c_str(), options.c_str(), ms, cpu, c.raw.rmse, c.raw.ssim, c.exposureFit,
                phongRmse > 0.0 ? c.raw.rmse / phongRmse : 0.0);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    std::string cache = "/tmp/solver-refcache", out = "/tmp/fluence-probe";
    std::vector<std::string> configs, sceneIds;
    int threads = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
        if (a == "--cache")
            cache = next();
        else if (a == "--out")
            out = next();
        else if (a == "--config")
            configs.push_back(next());
        else if (a == "--threads")
            threads = std::atoi(next().c_str());
        else if (a == "--scenes") {
            std::stringstream ss(next());
            std::string id;
            while (std::getline(ss, id, ',')) sceneIds.push_back(id);
        } else {
            std::fprintf(stderr, "unknown argument %s\n", a.c_str());
            return 2;
        }
    }
    if (configs.empty()) configs.push_back("");
    std::filesystem::create_directories(out);
    bench::BenchOptions bo;
    bo.mode = bench::BenchMode::Quick;
    bo.dataRoot = bench::defaultDataRoot();
    const bench::BenchPlan plan = bench::BenchPlan::forOptions(bo);
    std::vector<std::string> notes;
    std::vector<bench::BenchScene> scenes = bench::makeBenchScenes(plan, bo, notes);
    for (const std::string& n : notes) std::fprintf(stderr, "%s\n", n.c_str());
    bench::ReferenceCache refs(cache);
    const int size = plan.imageSize;
    std::printf(
        "| scene | solver | options | build ms | build CPU ms | RMSE | SSIM | gain | RMSE / "
        "phong |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (const bench::BenchScene& bs : scenes) {
        if (!sceneIds.empty() &&
            std::find(sceneIds.begin(), sceneIds.end(), bs.id) == sceneIds.end()) {
            continue;
        }
        const Scene& scene = bs.scene;
        const bench::Reference ref =
            refs.get(bs, size, size, plan, threads,
                     [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); });
        writePng(out + "/" + bs.id + "-reference.png", ref.image);
        const Volume& volume = *scene.volume;

        // The ray caster's own methods, for the comparison.
        test::PreparingCaster caster(scene);
        RenderSettings rs;
        rs.threads = threads;
        rs.method = Method::Phong;
        const Image phong = caster.render(scene.camera, size, size, rs);
        const ImageComparison cp = compareImages(phong, ref.image);
        row(bs.id, "phong", "-", 0.0, 0.0, cp, cp.raw.rmse);
        rs.method = Method::Shadow;
        const Image shadow = caster.render(scene.camera, size, size, rs);
        row(bs.id, "shadow", "-", 0.0, 0.0, compareImages(shadow, ref.image), cp.raw.rmse);
        writePng(out + "/" + bs.id + "-shadow.png", shadow);
        rs.method = Method::TemplatesCached;
        rs.lightVolume.downsample = 2;
        auto t0 = std::chrono::steady_clock::now();
        double c0 = cpuMs();
        const Image cached = caster.render(scene.camera, size, size, rs);
        row(bs.id, "templates-cached (<H>^2)", "half res", msSince(t0), cpuMs() - c0,
            compareImages(cached, ref.image), cp.raw.rmse);

        for (std::size_t ci = 0; ci < configs.size(); ++ci) {
            const auto kv = parseConfig(configs[ci]);
            RenderSettings fs;
            fs.threads = threads;
            fs.method = Method::Fluence;
            fs.fluence.cellMm = number(kv, "cell", 0.0);
            if (kv.count("across")) {
                const glm::dvec3 ext = glm::dvec3(volume.dims()) * volume.spacing();
                fs.fluence.cellMm = std::max({ext.x, ext.y, ext.z}) / number(kv, "across", 32);
            }
            if (kv.count("f")) {
                const glm::dvec3 sp = volume.spacing();
                fs.fluence.cellMm = number(kv, "f", 1) * std::min({sp.x, sp.y, sp.z});
            }
            fs.fluence.maxCells = int(number(kv, "budget", 0));
            fs.fluence.averagedSweeps = int(number(kv, "avg", fs.fluence.averagedSweeps));
            fs.fluence.coarseCellsAcross =
                int(number(kv, "coarse-across", fs.fluence.coarseCellsAcross));
            fs.fluence.coarseIterations =
                int(number(kv, "coarse-iter", fs.fluence.coarseIterations));
            fs.fluence.surfaceGain = number(kv, "sgain", 1) != 0;
            const bool coarse = number(kv, "coarse", 0) != 0;
            // A fresh prepared scene per configuration: its build is timed from nothing (no
            // warm start), as after opening a volume.
            test::PreparingCaster fluence(scene);
            PrepareOptions po;
            po.coarseFirst = coarse;
            t0 = std::chrono::steady_clock::now();
            c0 = cpuMs();
            const PrepareResult prep = fluence.prepareFor(fs, po);
            const double ms = msSince(t0), cpu = cpuMs() - c0;
            const FluenceStats& st = prep.fluence;
            double frame = cpuMs();
            const Image img = fluence.CpuRayCaster::render(scene.camera, size, size, fs);
            frame = cpuMs() - frame;
            // A camera move's cost against unlit's, same caster and step (CPU time).
            RenderSettings unlit = fs;
            unlit.method = Method::Unlit;
            double unlitFrame = cpuMs();
            fluence.CpuRayCaster::render(scene.camera, size, size, unlit);
            unlitFrame = cpuMs() - unlitFrame;
            const ImageComparison c = compareImages(img, ref.image);
            std::string opts = configs[ci].empty() ? "defaults" : configs[ci];
            row(bs.id, coarse ? "fluence, coarse level" : "fluence", opts, ms, cpu, c, cp.raw.rmse);
            std::printf(
                "    %s; T %.0f ms, cells %.0f ms, solve %.0f ms; frame CPU %.0f ms, unlit %.0f ms",
                st.plan.describe().c_str(), st.msTransmittance, st.msCells, st.msSolve, frame,
                unlitFrame);
            for (const FluenceLightStats& ls : st.lights)
                std::printf("; %d iterations (%d CG)%s", ls.iterations, ls.diffusionIterations,
                            ls.converged ? "" : " NOT CONVERGED");
            std::printf("\n");
            writePng(out + "/" + bs.id + "-config" + std::to_string(ci) + ".png", img);
            // The same solved fluence through other camera-ray steps (`steps=0.25/0.125`) and
            // without the per-pixel jitter (`nojitter=1`): what the ray's quadrature costs.
            const auto steps = kv.find("steps");
            std::vector<double> factors;
            if (steps != kv.end()) {
                std::stringstream ss(steps->second);
                std::string f;
                while (std::getline(ss, f, '/')) factors.push_back(std::atof(f.c_str()));
            }
            if (number(kv, "nojitter", 0) != 0) factors.push_back(-fs.stepFactor);
            for (const double factor : factors) {
                RenderSettings rf = fs;
                rf.stepFactor = std::abs(factor);
                rf.jitter = factor > 0.0;
                const Image other = fluence.CpuRayCaster::render(scene.camera, size, size, rf);
                char label[64];
                std::snprintf(label, sizeof label, "step %.3g%s", rf.stepFactor,
                              rf.jitter ? "" : ", no jitter");
                row(bs.id, "fluence, same solve", label, 0.0, 0.0, compareImages(other, ref.image),
                    cp.raw.rmse);
                writePng(out + "/" + bs.id + "-config" + std::to_string(ci) + "-step" +
                             std::to_string(rf.stepFactor) + (rf.jitter ? "" : "-nojitter") +
                             ".png",
                         other);
            }
        }
    }
    return 0;
}
