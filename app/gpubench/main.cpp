// diaphane-gpubench: the GPU renderer's frame and light-change times on a bare GPU machine, with
// nothing but core and render (no Qt, VTK or DCMTK): phantoms made here and volumes read from raw
// NRRD files carried along, rendered on a headless EGL context (the device platform on NVIDIA,
// Mesa's surfaceless one on llvmpipe). Writes one CSV row per volume, image size and method:
// frame times (wall and GL_TIME_ELAPSED, median of N), and what a light change costs by stage
// (prepare on the CPU, upload, the first frame); and per volume the lighting stages the GPU
// computes (the transmittance sweep, at the volume's cells and at 2 voxels per cell), timed on
// the GPU next to the same stage on the CPU. scripts/gpubench-bundle.sh builds the bundle.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "RawNrrd.h"
#include "core/Error.h"
#include "core/Methods.h"
#include "core/Phantoms.h"
#include "core/PreparedScene.h"
#include "core/TransmittanceSweep.h"
#include "render/EglOffscreenContext.h"
#include "render/GpuError.h"
#include "render/GpuRayCaster.h"
#include "render/GpuTransmittanceSweep.h"

namespace {

using namespace diaphane;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

struct Options {
    std::string out = "gpubench.csv";
    std::vector<int> phantomSizes{256, 512};
    std::vector<int> imageSizes{512, 1024};
    std::vector<std::string> volumes;
    int frames = 10;
    bool stagesOnly = false;
};

void usage(FILE* to) {
    std::fprintf(
        to,
        "usage: diaphane-gpubench [--out FILE.csv] [--phantoms 256,512] "
        "[--images 512,1024]\n"
        "                         [--frames N] [--volume FILE.nhdr]... [--stages-only]\n"
        "  Renders every method the GPU renders (core/Methods.h) on a headless EGL\n"
        "  context and writes frame and light-change times per volume and image size.\n"
        "  --phantoms  sizes of the head phantom (voxels along its largest axis; 0: none)\n"
        "  --volume    a raw little-endian NRRD (int16/uint16/uint8) to render as well\n"
        "  --stages-only  time only the lighting stages, GPU against CPU (no frames)\n");
}

std::vector<int> intList(const std::string& s) {
    std::vector<int> out;
    std::size_t pos = 0;
    while (pos < s.size()) {
        const std::size_t next = s.find(',', pos);
        const int v = std::stoi(s.substr(pos, next - pos));
        if (v > 0) out.push_back(v);
        if (next == std::string::npos) break;
        pos = next + 1;
    }
    return out;
}

struct Row {
    std::string volume;
    std::size_t voxels = 0;
    int image = 0;
    std::string method;
    double frameMs = 0, frameGpuMs = 0;
    double prepareMs = 0, lightVolumeMs = 0, uploadMs = 0, firstFrameMs = 0;
    std::uint64_t lightVolumeCells = 0;
    double cpuMs = 0;  ///< stage rows: the same stage on the CPU (all cores)
    /// GPU lighting: the light change's stages on the GPU, within light_upload_ms.
    double gpuSweepMs = 0, gpuEstimateMs = 0;
    std::string note;
};

// The lighting stages on the GPU against the CPU, once per volume: rows with method
// "stage:<name>/cells<N>", frame_ms the stage's wall time to glFinish, frame_gpu_ms its timer.
void benchStages(const std::string& name, const Scene& scene, const Options& o,
                 std::vector<Row>& rows) {
    for (int cells : {1, 2}) {
        Row r;
        r.volume = name;
        r.voxels = scene.volume->voxelCount();
        r.method = "stage:transmittance-sweep/cells" + std::to_string(cells);
        try {
            RenderSettings s;
            s.method = Method::Phong;
            PreparedScene prepared;
            prepared.prepare(scene, s);
            const render::GpuVolume volume(prepared.volume(), prepared.blocks().blockSize());
            render::GpuClassification classification;
            classification.upload(prepared.classification(), prepared.volume().valueRange());
            const render::GpuSweepRequest request =
                render::sweepRequest(prepared, scene.lighting.lights.at(0), cells);
            const render::GlTexture target =
                render::GpuTransmittanceSweep::allocate(volume.dims(), cells);
            render::GpuPrograms programs;
            render::GpuTransmittanceSweep sweep;
            sweep.sweep(programs, volume, classification, request, target, true);  // warm-up
            std::vector<double> wall, gpu, cpu;
            for (int f = 0; f < std::max(1, o.frames / 3); ++f) {
                const render::GpuSweepStats st =
                    sweep.sweep(programs, volume, classification, request, target, true);
                wall.push_back(st.wallMilliseconds);
                gpu.push_back(st.gpuMilliseconds);
                const auto t0 = Clock::now();
                sweepTransmittance(prepared.sampler(), prepared.classification(),
                                   prepared.voxelFromWorld(), request.light, cells,
                                   prepared.referenceStepMm());
                cpu.push_back(msSince(t0));
            }
            auto median = [](std::vector<double> v) {
                std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
                return v[v.size() / 2];
            };
            r.frameMs = median(wall);
            r.frameGpuMs = median(gpu);
            r.cpuMs = median(cpu);
        } catch (const std::exception& e) {
            r.note = e.what();
        }
        std::fprintf(stderr, "%-14s %-36s gpu %8.2f ms (timer %8.2f), cpu %8.1f ms %s\n",
                     name.c_str(), r.method.c_str(), r.frameMs, r.frameGpuMs, r.cpuMs,
                     r.note.c_str());
        rows.push_back(r);
    }
}

// One scene: every GPU method at every image size.
void benchScene(const std::string& name, const Scene& base, const Options& o,
                std::vector<Row>& rows) {
    struct Variant {
        const MethodInfo* method;
        bool lightingOnGpu;
    };
    std::vector<Variant> variants;
    for (const MethodInfo& m : methods()) {
        if (!m.gpu) continue;
        variants.push_back({&m, false});
        // The light volume built on the GPU too (render::GpuRayCasterOptions::lightingOnGpu).
        if (m.needsLightVolume) variants.push_back({&m, true});
    }
    for (int image : o.imageSizes) {
        for (const Variant& v : variants) {
            const MethodInfo& m = *v.method;
            Row r;
            r.volume = name;
            r.voxels = base.volume->voxelCount();
            r.image = image;
            r.method = std::string(m.name) + (v.lightingOnGpu ? "/gpu-lighting" : "");
            try {
                Scene scene = base;
                RenderSettings s;
                s.method = m.method;
                s.lightVolume.downsample = 2;
                // GPU lighting: the CPU prepares the templates only.
                RenderSettings prepareFor = s;
                if (v.lightingOnGpu) prepareFor.method = Method::Templates;
                PreparedScene prepared;
                prepared.prepare(scene, prepareFor);
                render::GpuRayCasterOptions go;
                go.debugOutput = false;
                go.lightingOnGpu = v.lightingOnGpu;
                render::GpuRayCaster gpu(go);
                gpu.upload(prepared, s);
                const render::FrameTimings t =
                    gpu.timeFrames(scene.camera, image, image, s, o.frames);
                r.frameMs = t.medianWallMs();
                r.frameGpuMs = t.medianGpuMs();
                // A light change: prepare on the CPU (the light volume), upload, one frame.
                scene.lighting.lights.at(0).direction =
                    glm::normalize(scene.lighting.lights.at(0).direction + glm::dvec3(0.4, 0, 0.2));
                gpu.setTimedLighting(true);
                const auto t0 = Clock::now();
                const PrepareResult p = prepared.prepare(scene, prepareFor);
                r.prepareMs = msSince(t0);
                r.lightVolumeMs = p.lightVolume.milliseconds;
                r.lightVolumeCells = p.lightVolume.evaluated;
                const auto t1 = Clock::now();
                gpu.upload(prepared, s);
                gpu.finish();
                r.uploadMs = msSince(t1);
                if (v.lightingOnGpu) {
                    r.gpuSweepMs = gpu.lastLightVolumeBuild().sweepMilliseconds;
                    r.gpuEstimateMs = gpu.lastLightVolumeBuild().estimateMilliseconds;
                }
                const auto t2 = Clock::now();
                gpu.render(scene.camera, image, image, s);
                gpu.finish();
                r.firstFrameMs = msSince(t2);
            } catch (const std::exception& e) {
                r.note = e.what();
            }
            std::fprintf(stderr,
                         "%-14s %4d^2 %-17s frame %8.2f ms (gpu %8.2f), light change: prepare "
                         "%8.1f ms, upload %6.1f ms, frame %7.2f ms %s\n",
                         name.c_str(), image, r.method.c_str(), r.frameMs, r.frameGpuMs,
                         r.prepareMs, r.uploadMs, r.firstFrameMs, r.note.c_str());
            rows.push_back(r);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "diaphane-gpubench: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            usage(stdout);
            return 0;
        } else if (a == "--out") {
            o.out = value();
        } else if (a == "--phantoms") {
            o.phantomSizes = intList(value());
        } else if (a == "--images") {
            o.imageSizes = intList(value());
        } else if (a == "--frames") {
            o.frames = std::max(1, std::stoi(value()));
        } else if (a == "--stages-only") {
            o.stagesOnly = true;
        } else if (a == "--volume") {
            o.volumes.push_back(value());
        } else {
            std::fprintf(stderr, "diaphane-gpubench: unknown option %s\n", a.c_str());
            usage(stderr);
            return 2;
        }
    }
    try {
        render::EglOffscreenContext::Options co;
        co.debug = false;
        const render::EglOffscreenContext context(co);
        std::fprintf(stderr, "context: %s (%s)\n", context.description().c_str(),
                     context.platform().c_str());
        std::vector<Row> rows;
        for (int n : o.phantomSizes) {
            const Scene scene = makePhantom("head", {false, n});
            if (!o.stagesOnly) benchScene("head@" + std::to_string(n), scene, o, rows);
            benchStages("head@" + std::to_string(n), scene, o, rows);
        }
        for (const std::string& path : o.volumes) {
            Scene scene = makePhantom("head", {false, 16});  // its light and materials
            scene.volume = gpubench::readRawNrrd(path);
            glm::dvec3 lo, hi;
            scene.worldBounds(lo, hi);
            scene.camera.frame(lo, hi);
            if (!o.stagesOnly) benchScene(scene.volume->description, scene, o, rows);
            benchStages(scene.volume->description, scene, o, rows);
        }
        std::ofstream csv(o.out);
        csv << "device,platform,volume,voxels,image,method,frame_ms,frame_gpu_ms,"
               "light_prepare_ms,light_volume_ms,light_upload_ms,light_first_frame_ms,"
               "light_volume_cells,light_gpu_sweep_ms,light_gpu_estimate_ms,cpu_ms,note\n";
        for (const Row& r : rows) {
            std::string note = r.note;
            for (char& c : note) {
                if (c == ',' || c == '\n') c = ';';
            }
            csv << '"' << context.description() << "\"," << context.platform() << ',' << r.volume
                << ',' << r.voxels << ',' << r.image << ',' << r.method << ',' << r.frameMs << ','
                << r.frameGpuMs << ',' << r.prepareMs << ',' << r.lightVolumeMs << ',' << r.uploadMs
                << ',' << r.firstFrameMs << ',' << r.lightVolumeCells << ',' << r.cpuMs << ','
                << note << '\n';
        }
        std::printf("%s\n", o.out.c_str());
        return 0;
    } catch (const render::GpuError& e) {
        std::fprintf(stderr, "diaphane-gpubench: no OpenGL 4.5 context: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "diaphane-gpubench: %s\n", e.what());
        return 1;
    }
}
