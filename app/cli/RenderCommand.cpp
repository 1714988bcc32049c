#include <chrono>
#include <cstdio>

#include "Commands.h"
#include "SceneSource.h"
#include "StderrProgress.h"
#include "StreamedRender.h"
#include "core/AutoExposure.h"
#include "core/CpuRayCaster.h"
#include "core/Error.h"
#include "core/PathTracer.h"
#include "core/Phantoms.h"
#include "core/PreparedScene.h"
#include "render/GpuError.h"
#include "render/OffscreenRender.h"

namespace diaphane::cli {
namespace {

// Writes the PNG and its path on stdout; says on stderr which exposure an automatic one chose.
void writeToneMapped(const std::string& out, const Image& image, const ToneMapping& tone) {
    const ToneMapping fixed = resolvedToneMapping(tone, image);
    writePng(out, image, fixed);
    std::printf("%s\n", out.c_str());
    std::fprintf(stderr, "exposure %.4g (%s), tone curve %s\n", fixed.exposure,
                 tone.autoExposure ? "automatic" : "fixed",
                 std::string(toneCurveName(fixed.curve)).c_str());
}

// --gpu: renders on the GPU and writes the PNG; false (after one line on stderr saying why)
// when the GPU cannot, so the caller renders on the CPU instead.
bool renderOnGpu(const Scene& scene, glm::ivec2 size, const RenderSettings& settings,
                 const ToneMapping& tone, const std::string& out) {
    if (!methodInfo(settings.method).gpu) {
        std::fprintf(stderr,
                     "diaphane-cli: the GPU does not render method '%s'; rendering on the CPU\n",
                     std::string(methodName(settings.method)).c_str());
        return false;
    }
    try {
        const auto start = std::chrono::steady_clock::now();
        const render::OffscreenResult r =
            render::renderOffscreen(scene, scene.camera, size.x, size.y, settings);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        writeToneMapped(out, r.image, tone);
        std::fprintf(stderr, "rendered %dx%d with %s on the GPU (%s) in %.0f ms\n", size.x, size.y,
                     std::string(methodName(settings.method)).c_str(), r.renderer.c_str(), ms);
        return true;
    } catch (const render::GpuError& e) {
        std::fprintf(stderr, "diaphane-cli: GPU renderer unavailable (%s); rendering on the CPU\n",
                     e.reason().c_str());
        return false;
    }
}

}  // namespace

int runRender(const ArgList& argv) {
    std::set<std::string> valued = {"method",
                                    "size",
                                    "out",
                                    "threads",
                                    "azimuth",
                                    "elevation",
                                    "step",
                                    "exposure",
                                    "tone-curve",
                                    "light-dir",
                                    "ambient",
                                    "thin-part",
                                    "early-photon",
                                    "templates-per-sample",
                                    "template-count",
                                    "initial-lights",
                                    "threshold",
                                    "spp",
                                    "seed",
                                    "max-depth",
                                    "light-volume-resolution"};
    std::set<std::string> flags = {"no-jitter",     "no-skipping", "packed",
                                   "no-boundaries", "gpu",         "no-global-shadow"};
    valued.insert(kSceneValued.begin(), kSceneValued.end());
    flags.insert(kSceneFlags.begin(), kSceneFlags.end());
    valued.insert("project");
    valued.insert(kStreamValued.begin(), kStreamValued.end());
    flags.insert(kStreamFlags.begin(), kStreamFlags.end());
    const Args args(argv, valued, flags, 1);

    if (args.has("project")) return renderProject(args, valued, flags);
    const auto out = args.get("out");
    if (!out) throw UsageError("render needs --out FILE.png");
    RenderSettings settings;
    const std::string methodText = args.getOr("method", "phong");
    const auto method = methodFromName(methodText);
    if (!method) {
        throw UsageError("unknown method '" + methodText + "' (expected " + methodNameList() + ")");
    }
    settings.method = *method;
    settings.threads = args.getInt("threads", 0, 0, 1024);
    settings.stepFactor = args.getDouble("step", settings.stepFactor, 0.01, 4.0);
    settings.jitter = !args.flag("no-jitter");
    settings.emptySpaceSkipping = !args.flag("no-skipping");
    const glm::ivec2 size = args.getSize("size", {512, 512});
    // Automatic exposure unless --exposure fixes it (core/AutoExposure.h).
    ToneMapping tone;
    tone.autoExposure = true;
    applyToneOptions(args, tone);

    settings.thinPartMultiple =
        float(args.getDouble("thin-part", settings.thinPartMultiple, 1, 64));
    settings.earlyPhotonThreshold =
        float(args.getDouble("early-photon", settings.earlyPhotonThreshold, 0.0, 1.0));
    settings.templatesPerSample =
        args.getInt("templates-per-sample", settings.templatesPerSample, 1, 64);
    settings.packedTemplates = args.flag("packed");
    settings.templateBoundaries = !args.flag("no-boundaries");
    if (const auto res = args.get("light-volume-resolution")) {
        if (*res == "full") {
            settings.lightVolume.downsample = 1;
        } else if (*res == "half") {
            settings.lightVolume.downsample = 2;
        } else if (*res == "quarter") {
            settings.lightVolume.downsample = 4;
        } else {
            throw UsageError(
                "option --light-volume-resolution expects full, half or quarter, got '" + *res +
                "'");
        }
    }
    if (args.flag("no-global-shadow")) settings.lightVolume.globalShadow = false;

    const std::optional<StreamPlan> stream = planStreaming(args);
    Scene scene = loadScene(args, stream ? std::optional(stream->proxyBudgetBytes) : std::nullopt);
    for (Material& m : scene.materials) {
        m.templates.count = args.getInt("template-count", m.templates.count, 1, 64);
        m.templates.initialLights = args.getInt("initial-lights", m.templates.initialLights, 1, 64);
        m.templates.threshold =
            float(args.getDouble("threshold", m.templates.threshold, 1e-6, 1.0));
    }
    if (const auto dir = args.getVec3("light-dir")) {
        if (glm::length(*dir) <= 0.0) throw UsageError("option --light-dir must not be zero");
        for (Light& l : scene.lighting.lights) l.direction = glm::normalize(*dir);
    }
    scene.lighting.ambient =
        glm::vec3(float(args.getDouble("ambient", scene.lighting.ambient.x, 0.0, 1e6)));
    scene.camera.orbit(args.getDouble("azimuth", 0.0, -3600.0, 3600.0),
                       args.getDouble("elevation", 0.0, -90.0, 90.0));
    if (stream) return renderStreamed(*stream, args, scene, size, settings, tone, *out);
    if (args.flag("gpu") && renderOnGpu(scene, size, settings, tone, *out)) return 0;
    const auto start = std::chrono::steady_clock::now();
    StderrProgress progress;
    PrepareOptions prepareOptions;
    const bool fluence = methodInfo(settings.method).needsFluence;
    prepareOptions.progress = [&](double f) {
        progress.show(fluence ? "solving the fluence" : "building the light volume", f);
    };
    PreparedScene prepared;
    const PrepareResult prep = prepared.prepare(scene, settings, prepareOptions);
    progress.done();
    if (prep.fluenceBuilt) {
        std::fprintf(stderr, "%s; solved in %.0f ms\n", prep.fluence.plan.describe().c_str(),
                     prep.fluence.msTotal);
    }
    Image image;
    double meanStandardError = -1.0;
    if (!methodInfo(settings.method).rayCast) {
        // The Monte Carlo reference: its own renderer, not a ray-casting method. Samples in
        // passes, so that a long trace shows its progress.
        PathTraceSettings pt;
        pt.samplesPerPixel = args.getInt("spp", pt.samplesPerPixel, 1, 1 << 20);
        pt.seed = std::uint64_t(args.getInt("seed", 0, 0, 2147483647));
        pt.maxDepth = args.getInt("max-depth", pt.maxDepth, 1, 1 << 20);
        pt.threads = settings.threads;
        pt.clipping = settings.clipping;
        PathTracer tracer(prepared);
        tracer.start(scene.camera, size.x, size.y, pt);
        while (tracer.samplesPerPixel() < pt.samplesPerPixel) {
            const int pass = std::min(std::max(1, tracer.samplesPerPixel()),
                                      pt.samplesPerPixel - tracer.samplesPerPixel());
            tracer.accumulate(pass);
            progress.show("path tracing", double(tracer.samplesPerPixel()) / pt.samplesPerPixel);
        }
        progress.done();
        image = tracer.image();
        const Image se = tracer.standardError();
        double sum = 0.0;
        for (const glm::vec4& e : se.pixels()) sum += (e.r + e.g + e.b) / 3.0;
        meanStandardError = sum / double(image.pixels().size());
    } else {
        image = CpuRayCaster(prepared).render(scene.camera, size.x, size.y, settings);
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    writeToneMapped(*out, image, tone);
    std::fprintf(stderr, "rendered %dx%d with %s in %.0f ms\n", size.x, size.y,
                 std::string(methodName(settings.method)).c_str(), ms);
    if (meanStandardError >= 0.0) {
        std::fprintf(stderr, "mean standard error per pixel (linear RGB): %.3g\n",
                     meanStandardError);
    }
    return 0;
}

}  // namespace diaphane::cli
