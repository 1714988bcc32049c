#include "bench/Benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "BenchContext.h"
#include "RealRun.h"
#include "SceneRun.h"
#include "bench/BenchPlan.h"
#include "bench/DcmtkDecode.h"
#include "bench/FrameTiming.h"
#include "bench/GpuBench.h"
#include "bench/MachineInfo.h"
#include "bench/ParetoPlot.h"
#include "bench/ProcessMemory.h"
#include "bench/RealPlots.h"
#include "bench/RealReport.h"
#include "bench/RealScenes.h"
#include "bench/ReferenceCache.h"
#include "bench/ReportWriter.h"
#include "bench/VtkPeer.h"
#include "core/CpuRayCaster.h"
#include "core/Error.h"
#include "core/ImageMetrics.h"
#include "core/Parallel.h"
#include "core/PreparedScene.h"
#include "core/TemplateGenerator.h"
#include "core/TemplateLibrary.h"

namespace diaphane::bench {
namespace {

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

}  // namespace

Benchmark::Benchmark(BenchOptions options, std::function<void(const std::string&)> log)
    : options_(std::move(options)), log_(std::move(log)) {}

void Benchmark::log(const std::string& line) const {
    if (log_) log_(line);
}

BenchReport Benchmark::run() {
    const auto start = std::chrono::steady_clock::now();
    BenchContext c;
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

    const bool real = options_.mode == BenchMode::Real;
    c.gpu = std::make_unique<GpuBench>(options_.gpu && !real);
    r.gpuDescription = c.gpu->description();
    r.gpuReason =
        real ? "not part of --real (our GPU renderer is timed by gpubench)" : c.gpu->reason();
    if (!c.gpu->available()) log("GPU rows skipped: " + r.gpuReason);
    std::string why;
    if (!options_.vtk) {
        r.vtkReason = "VTK rows not requested (--no-vtk)";
    } else if (!VtkPeer::available(&why)) {
        r.vtkReason = why;
    }
    c.vtk = r.vtkReason.empty();
    if (!c.vtk) log("VTK rows skipped: " + r.vtkReason);

    if (options_.mode == BenchMode::Real) {
        runReal(c);
    } else {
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
            SceneRun(c, scenes[i], i == 0, log_).run();
        }
        r.loadMax = std::max(r.loadMax, loadAverage1());
        if (!scenes.empty()) runRegeneration(c, scenes.front());
        r.loadMax = std::max(r.loadMax, loadAverage1());
        runScaling(c);
    }
    r.loadAfter = loadAverage1();
    r.loadMax = std::max(r.loadMax, r.loadAfter);
    r.wallSeconds = msSince(start) / 1000.0;
    r.table.writeCsv((c.out / "results.csv").string());

    if (options_.mode == BenchMode::Real) {
        const std::vector<std::string> plots = RealPlots::write(c.out, r);
        RealReport::write((c.out / "results.md").string(), r, plots);
    } else {
        writePareto(c);
        ReportWriter::write((c.out / "results.md").string(), r);
    }
    log("wrote " + (c.out / "results.md").string() + " in " + formatNumber(r.wallSeconds, 4) +
        " s");
    return r;
}

void Benchmark::writePareto(BenchContext& c) const {
    ParetoPlot plot("ms per frame (median, log)", "RMSE vs reference (linear RGB, log)");
    for (const SceneSummary& s : c.report.scenes) {
        PlotPanel panel;
        panel.title = s.id + " (" + std::to_string(c.plan.imageSize) + "x" +
                      std::to_string(c.plan.imageSize) + ", reference noise " +
                      formatNumber(s.referenceRmsNoise, 2) + ")";
        for (const ResultRow& row : c.report.table.rows()) {
            if (row.scene != s.id || std::isnan(row.rmse) || std::isnan(row.msMedian)) continue;
            panel.points.push_back({row.msMedian, row.rmse, plotLabel(row), plotFamily(row)});
        }
        plot.add(std::move(panel));
    }
    plot.write(
        (c.out / "pareto.png").string(),
        "diaphane-cli bench --" + c.plan.modeName + ", " + c.report.startedUtc + ", " +
            c.report.machine.cpuModel + " (" + std::to_string(c.report.machine.cores) + " cores, " +
            std::to_string(c.threads) + " threads); GPU and VTK-GPU rows on " +
            (c.report.gpuDescription.empty() ? std::string("(none)") : c.report.gpuDescription));
}

void Benchmark::runReal(BenchContext& c) {
    BenchReport& r = c.report;
    const BenchPlan& plan = c.plan;
    r.peakResetWorks = ProcessMemory::resetPeak();
    // --scenes names ids: "lidc-chest" the scene as loaded, "lidc-chest@512" its resampled one.
    const std::string suffix = "@" + std::to_string(plan.realResample);
    auto wanted = [&](const std::string& id) {
        return options_.scenes.empty() || std::find(options_.scenes.begin(), options_.scenes.end(),
                                                    id) != options_.scenes.end();
    };
    RealSceneOptions ro;
    ro.dataRoot = options_.dataRoot;
    ro.workDir = c.cache->directory();
    ro.threads = c.threads;
    for (const std::string& id : options_.scenes) {
        ro.only.push_back(id.substr(0, id.find('@')));
    }
    if (!options_.scenes.empty()) r.notes.push_back("Scenes limited by --scenes.");
    log("loading the real scenes from " + (ro.dataRoot.empty() ? "(none)" : ro.dataRoot));
    std::vector<RealScene> scenes = makeRealScenes(ro, r.notes);
    if (scenes.empty()) r.notes.push_back("No real scene could be loaded: nothing was timed.");
    for (RealScene& rs : scenes) {
        const BenchScene& bs = rs.bench;
        RealSceneSummary base;
        base.id = bs.id;
        base.description = bs.description;
        base.format = rs.format;
        base.source = rs.source;
        const glm::ivec3 d = bs.scene.volume->dims();
        base.volume = dimsText(d);
        base.voxels = double(d.x) * d.y * d.z;
        base.sourceBytes = rs.sourceBytes;
        base.files = int(rs.dicomFiles.empty() ? 0 : rs.dicomFiles.size());
        // Ours and DCMTK's decode alternated, after the first load (cold caches) in
        // makeRealScenes.
        Timing ours, dcmtk;
        if (rs.dicomFiles.empty()) base.dcmtkNote = "not DICOM: no DCMTK decode to compare";
        for (int run = 0; run < plan.loadRuns && rs.reload; ++run) {
            auto decode = [&] {
                if (rs.dicomFiles.empty()) return;
                const DcmtkDecodeResult d = DcmtkDecode::run(rs.dicomFiles, c.threads);
                if (d.ran) {
                    dcmtk.ms.push_back(d.ms);
                    base.dcmtkFiles = d.files;
                    base.dcmtkPixelBytes = d.pixelBytes;
                } else {
                    base.dcmtkNote = d.error;
                }
            };
            if (run % 2) decode();
            ours.ms.push_back(rs.reload());
            if (run % 2 == 0) decode();
        }
        base.loadRuns = int(ours.ms.size());
        base.loadMs = ours.ms.empty() ? rs.loadMs : ours.median();
        base.loadMsMin = ours.ms.empty() ? rs.loadMs : ours.min();
        base.dcmtkRan = !dcmtk.ms.empty();
        if (base.dcmtkRan) {
            base.dcmtkMs = dcmtk.median();
            base.dcmtkNote = rs.dicomNote;
        }
        if (base.files == 0) base.files = base.dcmtkFiles;
        log("  " + bs.id + ": load " + formatNumber(base.loadMs, 4) + " ms" +
            (base.dcmtkRan ? ", DCMTK decode " + formatNumber(base.dcmtkMs, 4) + " ms (" +
                                 formatNumber(base.dcmtkPixelBytes / 1e6, 4) + " MB of pixels)"
                           : " (" + base.dcmtkNote + ")"));
        if (wanted(bs.id)) {
            RealRun(c, bs, base, log_).run();
        } else {
            r.real.push_back(base);  // its load is measured; only its resampled one renders
        }
        if (plan.realResample > 0 && wanted(bs.id + suffix)) {
            const auto start = std::chrono::steady_clock::now();
            const BenchScene big = resampledTo(bs, plan.realResample);
            RealSceneSummary resampled;
            resampled.id = big.id;
            resampled.description = big.description;
            resampled.format = rs.format + ", resampled";
            resampled.source = rs.source;
            resampled.resampleMs = msSince(start);
            const glm::ivec3 n = big.scene.volume->dims();
            resampled.volume = dimsText(n);
            resampled.voxels = double(n.x) * n.y * n.z;
            resampled.dcmtkNote = "resampled: not loaded from files";
            RealRun(c, big, resampled, log_).run();
        }
        r.loadMax = std::max(r.loadMax, loadAverage1());
    }
}

void Benchmark::runRegeneration(BenchContext& c, const BenchScene& bs) {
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

    // The same edit through the prepared scene: classification table, block visibility,
    // templates.
    RenderSettings templatesSettings;
    templatesSettings.method = Method::Templates;
    PreparedScene prepared(scene, templatesSettings);
    Timing edit;
    const int editRuns = std::max(3, s.runs / 4);
    for (int run = 0; run < editRuns; ++run) {
        Scene edited = scene;
        for (Material& m : edited.materials) m.opacity *= 1.0f - 1e-4f * float(run + 1);
        const auto start = std::chrono::steady_clock::now();
        prepared.prepare(edited, templatesSettings);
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

void Benchmark::runScaling(BenchContext& c) {
    const int frames = c.plan.frames;
    const int cachedDownsample = c.plan.scalingCachedDownsample;
    auto measure = [&](const BenchScene& bs, const std::string& group, const std::string& sceneId,
                       int w, int h) {
        const Scene& scene = bs.scene;
        PreparedScene prepared;
        const CpuRayCaster caster(prepared);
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
            const PrepareResult prep = prepared.prepare(scene, s);
            if (m == Method::TemplatesCached) r.msBuild = prep.lightVolume.milliseconds;
            if (m == Method::Templates) r.msBuild = generationMsOf(*prepared.templates());
            caster.render(cam, w, h, s);  // warm-up
            timeAgainstUnlit(r, frames, m == Method::Unlit, frameOf(s), unlitFrame);
            r.lightingBytes = m == Method::TemplatesCached ? double(prepared.lightVolumeBytes())
                              : m == Method::Templates ? double(floatBytesOf(*prepared.templates()))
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
