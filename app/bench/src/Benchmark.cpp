#include "bench/Benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "bench/BenchPlan.h"
#include "bench/Canvas.h"
#include "bench/FrameTiming.h"
#include "bench/GpuBench.h"
#include "bench/MachineInfo.h"
#include "bench/ParetoPlot.h"
#include "bench/ReferenceCache.h"
#include "bench/ReportWriter.h"
#include "bench/VtkPeer.h"
#include "core/CpuRayCaster.h"
#include "core/Error.h"
#include "core/ImageMetrics.h"
#include "core/Parallel.h"
#include "core/PathTracer.h"
#include "core/TemplateGenerator.h"
#include "core/TemplateLibrary.h"

namespace diaphane::bench {

struct Benchmark::Context {
    BenchReport report;
    BenchPlan plan;
    std::unique_ptr<ReferenceCache> cache;
    std::unique_ptr<GpuBench> gpu;
    bool vtk = false;
    int threads = 1;
    std::filesystem::path out;
};

namespace {

// The light-volume edit: the edited material's opacity times this.
constexpr float kEditOpacityFactor = 0.8f;
// Seeds of the equal-time path tracer, far from the reference's 0 and 1.
constexpr std::uint64_t kEqualTimeSeed = 1000;

std::string dimsText(glm::ivec3 d) {
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

void setErrors(ResultRow& r, const Image& image, const Image& reference, double noise) {
    const ImageComparison c = compareImages(image, reference);
    r.rmse = c.raw.rmse;
    r.rmseFit = c.fitted.rmse;
    r.rmseNoiseCorrected = std::sqrt(std::max(0.0, c.raw.rmse * c.raw.rmse - noise * noise));
    r.relMse = c.raw.relativeMse;
    r.psnr = c.raw.psnr;
    r.ssim = c.raw.ssim;
    r.ssimFit = c.fitted.ssim;
    r.exposureFit = c.exposureFit;
}

std::size_t floatBytesOf(const TemplateSet& set) {
    std::size_t n = 0;
    for (const auto& m : set.perMaterial) n += m ? m->floatBytes() : 0;
    return n;
}

double generationMsOf(const TemplateSet& set) {
    double ms = 0.0;
    for (const auto& m : set.perMaterial) ms += m ? m->generationMs : 0.0;
    return ms;
}

// File-name safe: letters, digits, '-', '.', others to '_'.
std::string slug(const std::string& s) {
    std::string out;
    for (char ch : s) {
        const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                        (ch >= '0' && ch <= '9') || ch == '-' || ch == '.';
        out += ok ? ch : '_';
    }
    return out;
}

std::string resolutionName(int downsample) {
    return downsample == 1 ? "full" : downsample == 2 ? "half" : "quarter";
}

// The label a point gets in pareto.png.
std::string plotLabel(const ResultRow& r) {
    if (r.group == "peer") return r.method;
    if (r.group == "gpu") return "gpu " + r.method;
    if (r.method == "pathtrace") return "pt " + formatNumber(r.spp, 5) + " spp";
    if (r.method == "templates-cached") {
        std::string s = r.settings;
        std::string res = s.find("res=full") != std::string::npos   ? "full"
                          : s.find("res=half") != std::string::npos ? "1/2"
                                                                    : "1/4";
        return "cached " + res + (s.find("global-shadow=on") != std::string::npos ? " +gs" : "");
    }
    if (r.method == "templates" && r.settings != "default") return "tmpl " + r.settings;
    return r.method;
}

std::string plotFamily(const ResultRow& r) {
    if (r.group == "peer") return "vtk";
    if (r.group == "gpu") return "gpu";
    return r.method;
}

// Reference and methods side by side, labelled: for a reader who wants to look.
void writeSheet(const std::string& path, const std::vector<std::pair<std::string, Image>>& tiles,
                const ToneMapping& tone) {
    if (tiles.empty()) return;
    const int tw = tiles.front().second.width(), th = tiles.front().second.height();
    const int labelH = 18, cols = std::min<int>(int(tiles.size()), 6);
    const int rows = int((tiles.size() + cols - 1) / cols);
    Canvas c(cols * (tw + 4) + 4, rows * (th + labelH + 4) + 4, glm::vec3(1.0f));
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const int x0 = 4 + int(i % cols) * (tw + 4), y0 = 4 + int(i / cols) * (th + labelH + 4);
        const Image& img = tiles[i].second;
        if (img.width() != tw || img.height() != th) continue;
        const std::vector<std::uint8_t> px = img.toSrgb8(tone);
        for (int y = 0; y < th; ++y)
            for (int x = 0; x < tw; ++x) {
                const std::uint8_t* p = &px[4 * (std::size_t(y) * tw + x)];
                c.rectangle({x0 + x, y0 + y}, {x0 + x + 1, y0 + y + 1},
                            glm::vec3(p[0], p[1], p[2]) / 255.0f);
            }
        c.text({x0 + tw / 2.0, double(y0 + th + 2)}, tiles[i].first, 11, glm::vec3(0.0f),
               Canvas::Align::Centre);
    }
    writePng(path, c.toRgba8());
}

}  // namespace

Benchmark::Benchmark(BenchOptions options, std::function<void(const std::string&)> log)
    : options_(std::move(options)), log_(std::move(log)) {}

void Benchmark::log(const std::string& line) const {
    if (log_) log_(line);
}

BenchReport Benchmark::run() {
    const auto start = std::chrono::steady_clock::now();
    Context c;
    c.plan = BenchPlan::forOptions(options_);
    c.out = options_.outDir;
    c.threads = resolveThreadCount(options_.threads);
    std::filesystem::create_directories(c.out / "images");
    c.cache = std::make_unique<ReferenceCache>(
        options_.cacheDir.empty() ? (c.out / "cache").string() : options_.cacheDir);
    BenchReport& r = c.report;
    r.options = options_;
    r.plan = c.plan;
    r.machine = MachineInfo::detect();
    r.startedUtc = utcNow();
    r.loadBefore = loadAverage1();
    r.loadMax = r.loadBefore;
    r.threads = c.threads;
    log("bench " + c.plan.modeName + ": " + r.machine.cpuModel + ", " +
        std::to_string(r.machine.cores) + " cores, load " + formatNumber(r.loadBefore, 3) +
        ", output " + c.out.string());

    c.gpu = std::make_unique<GpuBench>(options_.gpu);
    r.gpuDescription = c.gpu->description();
    r.gpuReason = c.gpu->reason();
    if (!c.gpu->available()) log("GPU rows skipped: " + r.gpuReason);
    std::string why;
    if (!options_.vtk) {
        r.vtkReason = "VTK rows not requested (--no-vtk)";
    } else if (!VtkPeer::available(&why)) {
        r.vtkReason = why;
    }
    c.vtk = r.vtkReason.empty();
    if (!c.vtk) log("VTK rows skipped: " + r.vtkReason);

    std::vector<BenchScene> scenes = makeBenchScenes(c.plan, options_, r.notes);
    if (!options_.scenes.empty()) {
        std::erase_if(scenes, [&](const BenchScene& s) {
            return std::find(options_.scenes.begin(), options_.scenes.end(), s.id) ==
                   options_.scenes.end();
        });
        r.notes.push_back("Scenes limited by --scenes; the regeneration rows use the first.");
    }
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        r.loadMax = std::max(r.loadMax, loadAverage1());
        runScene(c, scenes[i], i == 0);
    }
    r.loadMax = std::max(r.loadMax, loadAverage1());
    if (!scenes.empty()) runRegeneration(c, scenes.front());
    r.loadMax = std::max(r.loadMax, loadAverage1());
    runScaling(c);

    r.loadAfter = loadAverage1();
    r.loadMax = std::max(r.loadMax, r.loadAfter);
    r.wallSeconds = msSince(start) / 1000.0;
    r.table.writeCsv((c.out / "results.csv").string());

    ParetoPlot plot("ms per frame (median, log)", "RMSE vs reference (linear RGB, log)");
    for (const SceneSummary& s : r.scenes) {
        PlotPanel panel;
        panel.title = s.id + " (" + std::to_string(c.plan.imageSize) + "x" +
                      std::to_string(c.plan.imageSize) + ", reference noise " +
                      formatNumber(s.referenceRmsNoise, 2) + ")";
        for (const ResultRow& row : r.table.rows()) {
            if (row.scene != s.id || std::isnan(row.rmse) || std::isnan(row.msMedian)) continue;
            panel.points.push_back({row.msMedian, row.rmse, plotLabel(row), plotFamily(row)});
        }
        plot.add(std::move(panel));
    }
    plot.write((c.out / "pareto.png").string(),
               "diaphane-cli bench --" + c.plan.modeName + ", " + r.startedUtc + ", " +
                   r.machine.cpuModel + " (" + std::to_string(r.machine.cores) + " cores, " +
                   std::to_string(c.threads) + " threads); GPU and VTK-GPU rows on " +
                   (r.gpuDescription.empty() ? std::string("(none)") : r.gpuDescription));
    ReportWriter::write((c.out / "results.md").string(), r);
    log("wrote " + (c.out / "results.md").string() + " in " + formatNumber(r.wallSeconds, 4) +
        " s");
    return r;
}

void Benchmark::runScene(Context& c, const BenchScene& bs, bool first) {
    const Scene& scene = bs.scene;
    const int w = c.plan.imageSize, h = c.plan.imageSize;
    const int frames = c.plan.frames;
    const Camera& cam = scene.camera;
    const ToneMapping tone;
    const std::string volumeText = dimsText(scene.volume->dims());
    std::filesystem::create_directories(c.out / "images" / bs.id);
    SceneSummary sum;
    sum.id = bs.id;
    sum.description = bs.description;
    sum.volume = volumeText;

    log("scene " + bs.id + " (" + bs.description + ")");
    const Reference ref = c.cache->get(bs, w, h, c.plan, c.threads, log_);
    log("  reference: " + std::to_string(ref.spp) + " spp, RMS noise " +
        formatNumber(ref.rmsStandardError, 3) + (ref.fromCache ? " (cached)" : ""));
    sum.referenceSpp = ref.spp;
    sum.referenceRmsNoise = ref.rmsStandardError;
    sum.referenceMeanNoise = ref.meanStandardError;
    sum.referenceHalvesRmse = ref.halvesRmse;
    sum.referenceHalvesSsim = ref.halvesSsim;
    sum.referenceMs = ref.milliseconds;
    sum.referenceFromCache = ref.fromCache;
    std::vector<std::pair<std::string, Image>> tiles = {{"reference", ref.image}};

    auto imagePath = [&](const std::string& name) {
        return "images/" + bs.id + "/" + slug(name) + ".png";
    };
    auto saveImage = [&](const std::string& name, const Image& img) {
        const std::string rel = imagePath(name);
        writePng((c.out / rel).string(), img, tone);
        return rel;
    };
    sum.referenceImage = saveImage("reference", ref.image);

    const auto setupStart = std::chrono::steady_clock::now();
    CpuRayCaster caster(scene);
    sum.casterSetupMs = msSince(setupStart);

    RenderSettings base;
    base.threads = c.threads;
    RenderSettings unlit = base;
    unlit.method = Method::Unlit;
    const double stepMm = base.stepFactor * scene.referenceStepMm();
    auto frameOf = [&](const RenderSettings& s) {
        return std::function<void(int)>(
            [&caster, &cam, s, w, h](int i) { caster.render(movedCamera(cam, i), w, h, s); });
    };
    const std::function<void(int)> unlitFrame = frameOf(unlit);
    auto newRow = [&](const std::string& group, const std::string& method,
                      const std::string& settings) {
        ResultRow r;
        r.scene = bs.id;
        r.group = group;
        r.method = method;
        r.settings = settings;
        r.device = "cpu";
        r.threads = c.threads;
        r.width = w;
        r.height = h;
        r.volume = volumeText;
        return r;
    };
    // A CPU ray-casting row: the image at the benchmark camera (also the warm-up), then frames
    // of a camera move interleaved with unlit's.
    auto measureCpu = [&](const std::string& group, const std::string& settingsText,
                          const RenderSettings& s, Image& image) {
        const std::string method(methodName(s.method));
        ResultRow r = newRow(group, method, settingsText);
        RayCastStats st;
        image = caster.render(cam, w, h, s, &st);
        if (s.method == Method::Unlit) {
            const Timing t = timeFrames(frames, unlitFrame);
            r.msMedian = t.median();
            r.msMin = t.min();
            r.msMax = t.max();
            r.ratioToUnlit = 1.0;
        } else {
            const PairedTiming p = timeInterleaved(frames, frameOf(s), unlitFrame);
            r.msMedian = p.subject.median();
            r.msMin = p.subject.min();
            r.msMax = p.subject.max();
            r.ratioToUnlit = p.ratio();
        }
        r.frames = frames;
        setErrors(r, image, ref.image, ref.rmsStandardError);
        if (s.method == Method::Templates && st.samples > 0) {
            r.photonsPerSample = double(st.templates.photonsRead) / double(st.samples);
        }
        r.lightingBytes = 0.0;
        r.image = saveImage(method + (settingsText == "default" ? "" : "-" + settingsText), image);
        log("  " + method + " " + settingsText + ": " + formatNumber(r.msMedian, 4) + " ms (" +
            formatNumber(r.ratioToUnlit, 3) + "x unlit), rmse " + formatNumber(r.rmse, 3) +
            ", ssim " + formatNumber(r.ssim, 3));
        return r;
    };
    ResultTable& table = c.report.table;

    // The plain methods.
    Image image;
    for (Method m : {Method::Unlit, Method::Phong, Method::Shadow}) {
        RenderSettings s = base;
        s.method = m;
        table.add(measureCpu("main", "default", s, image));
        tiles.push_back({std::string(methodName(m)), image});
    }

    // Per-sample templates at the defaults, then one factor at a time.
    RenderSettings tmpl = base;
    tmpl.method = Method::Templates;
    Image templatesImage;
    {
        ResultRow r = measureCpu("main", "default", tmpl, templatesImage);
        const auto set = caster.templateLibrary().current();
        r.lightingBytes = double(floatBytesOf(*set));
        r.msBuild = generationMsOf(*set);
        table.add(r);
        tiles.push_back({"templates", templatesImage});
    }
    const double templatesMs = table.rows().back().msMedian;
    if (first || c.plan.sweepEveryScene) {
        struct Variant {
            std::string label;
            std::function<void(RenderSettings&, std::vector<Material>&)> apply;
        };
        const std::vector<Variant> variants = {
            {"count=1",
             [](RenderSettings&, std::vector<Material>& m) {
                 for (Material& x : m) x.templates.count = 1;
             }},
            {"count=4",
             [](RenderSettings&, std::vector<Material>& m) {
                 for (Material& x : m) x.templates.count = 4;
             }},
            {"lights=1",
             [](RenderSettings&, std::vector<Material>& m) {
                 for (Material& x : m) x.templates.initialLights = 1;
             }},
            {"threshold=0.02",
             [](RenderSettings&, std::vector<Material>& m) {
                 for (Material& x : m) x.templates.threshold = 0.02f;
             }},
            {"threshold=0.005",
             [](RenderSettings&, std::vector<Material>& m) {
                 for (Material& x : m) x.templates.threshold = 0.005f;
             }},
            {"early-photon=off",
             [](RenderSettings& s, std::vector<Material>&) { s.earlyPhotonThreshold = 0.0f; }},
            {"packed", [](RenderSettings& s, std::vector<Material>&) { s.packedTemplates = true; }},
            {"multiple-scattering=off",
             [](RenderSettings& s, std::vector<Material>&) { s.multipleScattering = false; }},
        };
        for (const Variant& v : variants) {
            RenderSettings s = tmpl;
            std::vector<Material> materials = scene.materials;
            v.apply(s, materials);
            const bool regenerate = materials != scene.materials;
            if (regenerate) caster.setClassification(scene.transferFunction, materials);
            Image img;
            ResultRow r = measureCpu("templates-sweep", v.label, s, img);
            const auto set = caster.templateLibrary().current();
            r.lightingBytes = double(s.packedTemplates ? set->packedBytes() : floatBytesOf(*set));
            // Only variants that change the templates generate any.
            r.msBuild = regenerate ? caster.lastTemplateUpdate().milliseconds : kNotApplicable;
            table.add(r);
            if (regenerate) caster.setClassification(scene.transferFunction, scene.materials);
        }
    } else {
        c.report.notes.push_back(bs.id +
                                 ": the one-factor template sweep ran on the first scene "
                                 "only (--full runs it on every scene).");
    }

    // templates-cached: each resolution with and without global shadowing.
    std::vector<int> resolutions = {2, 4};
    if (first || c.plan.fullLightVolumeEveryScene) {
        resolutions.insert(resolutions.begin(), 1);
    } else {
        c.report.notes.push_back(bs.id +
                                 ": templates-cached at full resolution ran on the first "
                                 "scene only (--full runs it on every scene).");
    }
    for (int ds : resolutions) {
        for (bool gs : {false, true}) {
            RenderSettings s = base;
            s.method = Method::TemplatesCached;
            s.lightVolume.downsample = ds;
            s.lightVolume.globalShadow = gs;
            const std::string label =
                "res=" + resolutionName(ds) + ";global-shadow=" + (gs ? "on" : "off");
            log("  templates-cached " + label + ": building the light volume");
            const LightVolumeStats built = caster.updateLightVolume(s);
            // render() brings the light volume up to date every frame; with nothing changed
            // that is pure overhead, timed here on its own.
            Timing check;
            for (int i = 0; i < 3; ++i)
                check.ms.push_back(caster.updateLightVolume(s).milliseconds);
            const std::uint64_t before = caster.lightVolumeEvaluations();
            Image img;
            ResultRow r = measureCpu("templates-cached", label, s, img);
            sum.cellsRecomputedByCameraMoves += caster.lightVolumeEvaluations() - before;
            r.msBuild = built.milliseconds;
            r.msCheck = check.median();
            r.lightingBytes = double(caster.lightVolumeBytes());
            const ImageComparison vs = compareImages(img, templatesImage);
            r.rmseVsTemplates = vs.raw.rmse;
            r.ssimVsTemplates = vs.raw.ssim;
            // A material edit: only the cells it reaches re-evaluate.
            std::vector<Material> edited = scene.materials;
            if (!edited.empty()) {
                Material& m = edited[std::size_t(bs.editMaterial)];
                m.opacity *= kEditOpacityFactor;
                const auto editStart = std::chrono::steady_clock::now();
                caster.setClassification(scene.transferFunction, edited);
                const LightVolumeStats e = caster.updateLightVolume(s);
                r.msEdit = msSince(editStart);
                r.editCellsFraction =
                    built.evaluated > 0 ? double(e.evaluated) / double(built.evaluated) : 0.0;
                caster.setClassification(scene.transferFunction, scene.materials);
            }
            log("    build " + formatNumber(built.milliseconds, 4) + " ms, edit " +
                formatNumber(r.msEdit, 4) + " ms (" + formatNumber(100 * r.editCellsFraction, 3) +
                "% of the cells)");
            table.add(r);
            // The sheet shows the finest light volume with global shadowing (the default).
            if (gs && ds == resolutions.front()) {
                tiles.push_back({"cached " + resolutionName(ds) + " +gs", img});
            }
        }
    }

    // The path tracer at 1 spp and at the spp that takes as long as per-sample templates.
    {
        PathTracer tracer(scene);
        auto ptSettings = [&](int spp, std::uint64_t seed) {
            PathTraceSettings p;
            p.samplesPerPixel = spp;
            p.seed = seed;
            p.threads = c.threads;
            return p;
        };
        double oneSppMs = 0.0;
        for (int pass = 0; pass < 2; ++pass) {
            int spp = 1;
            if (pass == 1) {
                spp = int(std::lround(templatesMs / std::max(oneSppMs, 1e-3)));
                spp = std::clamp(spp, 2, 4096);
            }
            const Image img = tracer.render(cam, w, h, ptSettings(spp, kEqualTimeSeed - 1));
            const PairedTiming p = timeInterleaved(
                frames,
                [&](int i) {
                    tracer.render(movedCamera(cam, i), w, h,
                                  ptSettings(spp, kEqualTimeSeed + std::uint64_t(i)));
                },
                unlitFrame);
            ResultRow r = newRow("equal-time", "pathtrace", "spp=" + std::to_string(spp));
            r.frames = frames;
            r.msMedian = p.subject.median();
            r.msMin = p.subject.min();
            r.msMax = p.subject.max();
            r.ratioToUnlit = p.ratio();
            r.spp = spp;
            r.lightingBytes = 0.0;
            setErrors(r, img, ref.image, ref.rmsStandardError);
            r.image = saveImage("pathtrace-spp" + std::to_string(spp), img);
            if (pass == 0) oneSppMs = r.msMedian;
            if (pass == 1) tiles.push_back({"pathtrace " + std::to_string(spp) + " spp", img});
            log("  pathtrace " + std::to_string(spp) + " spp: " + formatNumber(r.msMedian, 4) +
                " ms, rmse " + formatNumber(r.rmse, 3));
            table.add(r);
        }
    }

    // Our GPU renderer, for the methods it renders.
    if (c.gpu->available()) {
        std::vector<RenderSettings> methods;
        for (Method m : {Method::Unlit, Method::Phong, Method::Shadow, Method::Templates,
                         Method::TemplatesCached}) {
            RenderSettings s = base;
            s.method = m;
            methods.push_back(s);
        }
        std::vector<std::string> gpuNotes;
        const std::vector<GpuMethodResult> results =
            c.gpu->run(scene, w, h, methods, frames, gpuNotes);
        if (first) {
            for (const std::string& n : gpuNotes) c.report.notes.push_back(n);
        }
        double unlitMs = 0.0;
        for (const GpuMethodResult& g : results) {
            const std::string method(methodName(g.method));
            ResultRow r = newRow("gpu", method, "default");
            r.device = "gpu: " + c.gpu->description();
            r.frames = g.frames;
            r.msMedian = g.msMedian;
            r.msMin = g.msMin;
            r.msMax = g.msMax;
            r.msGpu = g.gpuMsMedian;
            if (g.method == Method::Unlit) unlitMs = g.msMedian;
            r.ratioToUnlit = unlitMs > 0.0 ? g.msMedian / unlitMs : kNotApplicable;
            // The GPU reads the same templates (or light volume) as the CPU rows.
            const ResultRow* cpu = table.find(bs.id, method);
            r.lightingBytes = cpu ? cpu->lightingBytes : 0.0;
            setErrors(r, g.image, ref.image, ref.rmsStandardError);
            r.image = saveImage("gpu-" + method, g.image);
            if (g.method == Method::Phong) tiles.push_back({"gpu phong", g.image});
            log("  gpu " + method + ": " + formatNumber(r.msMedian, 4) + " ms, rmse " +
                formatNumber(r.rmse, 3));
            table.add(r);
        }
    }

    // VTK's mappers, interleaved with our unlit frames so the ratios are side by side.
    if (c.vtk) {
        for (VtkMapper mapper : {VtkMapper::Gpu, VtkMapper::Cpu}) {
            for (bool shaded : {false, true}) {
                try {
                    VtkPeer peer(scene, caster.classification(), w, h, mapper, shaded, stepMm,
                                 c.threads);
                    const Image img = peer.render(cam);
                    const PairedTiming p = timeInterleaved(
                        frames, [&](int i) { peer.renderFrame(movedCamera(cam, i)); }, unlitFrame);
                    ResultRow r = newRow("peer", peer.name(), "default");
                    r.device = peer.description();
                    if (mapper == VtkMapper::Gpu) c.report.vtkGpuDescription = r.device;
                    r.frames = frames;
                    r.msMedian = p.subject.median();
                    r.msMin = p.subject.min();
                    r.msMax = p.subject.max();
                    r.ratioToUnlit = p.ratio();
                    setErrors(r, img, ref.image, ref.rmsStandardError);
                    r.image = saveImage(peer.name(), img);
                    if (shaded) tiles.push_back({peer.name(), img});
                    log("  " + peer.name() + ": " + formatNumber(r.msMedian, 4) + " ms (" +
                        formatNumber(r.ratioToUnlit, 3) + "x unlit), rmse " +
                        formatNumber(r.rmse, 3));
                    table.add(r);
                } catch (const std::exception& e) {
                    c.report.notes.push_back(bs.id + ": VTK " +
                                             (mapper == VtkMapper::Gpu ? "GPU" : "CPU") +
                                             " mapper failed: " + e.what());
                }
            }
        }
        // Our times as ratios to theirs: both measured against the same unlit frames.
        const ResultRow* vcs = table.find(bs.id, "vtk-cpu-shaded");
        const ResultRow* vgs = table.find(bs.id, "vtk-gpu-shaded");
        const double vcsRatio = vcs ? vcs->ratioToUnlit : kNotApplicable;
        const double vgsRatio = vgs ? vgs->ratioToUnlit : kNotApplicable;
        const double vcsMs = vcs ? vcs->msMedian : kNotApplicable;
        const double vgsMs = vgs ? vgs->msMedian : kNotApplicable;
        for (ResultRow& r : table.rows()) {
            if (r.scene != bs.id) continue;
            if (r.group == "gpu") {
                r.ratioToVtkCpuShaded = r.msMedian / vcsMs;
                r.ratioToVtkGpuShaded = r.msMedian / vgsMs;
            } else {
                r.ratioToVtkCpuShaded = r.ratioToUnlit / vcsRatio;
                r.ratioToVtkGpuShaded = r.ratioToUnlit / vgsRatio;
            }
        }
    }

    sum.sheetImage = "images/" + bs.id + "/sheet.png";
    writeSheet((c.out / sum.sheetImage).string(), tiles, tone);
    c.report.scenes.push_back(sum);
}

void Benchmark::runRegeneration(Context& c, const BenchScene& bs) {
    const Scene& scene = bs.scene;
    log("template regeneration on " + bs.id);
    const Histogram histogram = scene.volume->histogram(Classification::kTableSize);
    TemplateLibrary library;
    library.update(scene.materials, histogram, scene.transferFunction);
    RegenerationSummary s;
    s.scene = bs.id;
    s.runs = c.plan.regenerationRuns;
    Timing update;
    for (int run = 0; run < s.runs; ++run) {
        // A new opacity for every material each run, so every template set regenerates.
        std::vector<Material> materials = scene.materials;
        for (Material& m : materials) m.opacity *= 1.0f - 1e-4f * float(run + 1);
        const TemplateLibrary::UpdateStats st =
            library.update(materials, histogram, scene.transferFunction);
        update.ms.push_back(st.milliseconds);
        s.materials = int(st.regenerated.size());
    }
    s.msMedian = update.median();
    s.msMin = update.min();
    s.msMax = update.max();
    const auto set = library.current();
    s.packedBytes = set->packedBytes();
    s.floatBytes = floatBytesOf(*set);
    s.photonsMin = 1 << 30;
    int templates = 0;
    for (const auto& m : set->perMaterial) {
        if (!m) continue;
        s.templatesPerMaterial = int(m->templates.size());
        for (const ScatterTemplate& t : m->templates) {
            const int n = int(t.photons.size());
            s.photonsMin = std::min(s.photonsMin, n);
            s.photonsMax = std::max(s.photonsMax, n);
            s.photonsMean += n;
            ++templates;
        }
    }
    if (templates > 0) s.photonsMean /= templates;
    if (templates == 0) s.photonsMin = 0;

    // The same edit through the ray caster: classification table, block visibility, templates.
    CpuRayCaster caster(scene);
    Timing edit;
    const int editRuns = std::max(3, s.runs / 4);
    for (int run = 0; run < editRuns; ++run) {
        std::vector<Material> materials = scene.materials;
        for (Material& m : materials) m.opacity *= 1.0f - 1e-4f * float(run + 1);
        const auto start = std::chrono::steady_clock::now();
        caster.setClassification(scene.transferFunction, materials);
        edit.ms.push_back(msSince(start));
    }
    s.editMsMedian = edit.median();
    c.report.regeneration.push_back(s);
    log("  " + std::to_string(s.materials) + " materials x " +
        std::to_string(s.templatesPerMaterial) + " templates: " + formatNumber(s.msMedian, 3) +
        " ms (median of " + std::to_string(s.runs) + "), " + std::to_string(s.packedBytes) +
        " bytes packed");

    // The paper's setting (METHOD.md §6), as `diaphane-cli templates` prints it.
    TemplateParams p;
    p.initialLights = 1;
    const ScatterTemplate one = generateTemplate(p);
    p.initialLights = 4;
    const ScatterTemplate four = generateTemplate(p);
    PaperComparison& paper = c.report.paper;
    paper.photonsOneLight = int(one.photons.size());
    paper.photonsFourLights = int(four.photons.size());
    paper.shareOneLight = one.largestShare();
    paper.shareFourLights = four.largestShare();
    paper.bytesPerTemplate = packTemplate(four).bytes();
    paper.bytesFourByEight = 4 * 8 * paper.bytesPerTemplate;
}

void Benchmark::runScaling(Context& c) {
    const int frames = c.plan.frames;
    const int cachedDownsample = c.plan.scalingCachedDownsample;
    auto measure = [&](const BenchScene& bs, const std::string& group, const std::string& sceneId,
                       int w, int h) {
        const Scene& scene = bs.scene;
        CpuRayCaster caster(scene);
        const Camera& cam = scene.camera;
        RenderSettings unlit;
        unlit.threads = c.threads;
        unlit.method = Method::Unlit;
        auto frameOf = [&](const RenderSettings& s) {
            return std::function<void(int)>(
                [&caster, &cam, s, w, h](int i) { caster.render(movedCamera(cam, i), w, h, s); });
        };
        const auto unlitFrame = frameOf(unlit);
        for (Method m : {Method::Unlit, Method::Templates, Method::TemplatesCached}) {
            RenderSettings s = unlit;
            s.method = m;
            s.lightVolume.downsample = cachedDownsample;
            ResultRow r;
            r.scene = sceneId;
            r.group = group;
            r.method = std::string(methodName(m));
            r.settings = m == Method::TemplatesCached
                             ? "res=" + resolutionName(cachedDownsample) + ";global-shadow=off"
                             : "default";
            r.device = "cpu";
            r.threads = c.threads;
            r.width = w;
            r.height = h;
            r.volume = dimsText(scene.volume->dims());
            r.frames = frames;
            if (m == Method::TemplatesCached) r.msBuild = caster.updateLightVolume(s).milliseconds;
            if (m == Method::Templates)
                r.msBuild = generationMsOf(*caster.templateLibrary().current());
            caster.render(cam, w, h, s);  // warm-up
            if (m == Method::Unlit) {
                const Timing t = timeFrames(frames, unlitFrame);
                r.msMedian = t.median();
                r.msMin = t.min();
                r.msMax = t.max();
                r.ratioToUnlit = 1.0;
            } else {
                const PairedTiming p = timeInterleaved(frames, frameOf(s), unlitFrame);
                r.msMedian = p.subject.median();
                r.msMin = p.subject.min();
                r.msMax = p.subject.max();
                r.ratioToUnlit = p.ratio();
            }
            r.lightingBytes = m == Method::TemplatesCached ? double(caster.lightVolumeBytes())
                              : m == Method::Templates
                                  ? double(floatBytesOf(*caster.templateLibrary().current()))
                                  : 0.0;
            log("  " + group + " " + r.volume + " " + std::to_string(w) + "x" + std::to_string(h) +
                " " + r.method + ": " + formatNumber(r.msMedian, 4) + " ms (" +
                formatNumber(r.ratioToUnlit, 3) + "x unlit)");
            c.report.table.add(r);
        }
    };
    if (!c.plan.scalingVolumeSizes.empty()) log("scaling with volume size");
    for (int n : c.plan.scalingVolumeSizes) {
        const BenchScene bs = benchPhantom("head", false, n);
        measure(bs, "scaling-volume", "head@" + std::to_string(n), c.plan.imageSize,
                c.plan.imageSize);
    }
    if (c.plan.scalingImageSizes.empty()) return;
    log("scaling with image size");
    const BenchScene bs = benchPhantom("head", false, c.plan.phantomSize);
    for (int size : c.plan.scalingImageSizes) {
        measure(bs, "scaling-image", "head@" + std::to_string(c.plan.phantomSize), size, size);
    }
}

}  // namespace diaphane::bench
