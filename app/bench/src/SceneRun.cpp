#include "SceneRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bench/Canvas.h"
#include "bench/FrameTiming.h"
#include "bench/VtkPeer.h"
#include "core/Error.h"
#include "core/ImageMetrics.h"
#include "core/PathTracer.h"

namespace diaphane::bench {
namespace {

// Seeds of the equal-time path tracer, far from the reference's 0 and 1.
constexpr std::uint64_t kEqualTimeSeed = 1000;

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

SceneRun::SceneRun(BenchContext& context, const BenchScene& benchScene, bool firstScene,
                   const BenchLog& log)
    : c_(context),
      bs_(benchScene),
      scene_(benchScene.scene),
      w_(context.plan.imageSize),
      h_(context.plan.imageSize),
      frames_(context.plan.frames),
      cam_(benchScene.scene.camera),
      volumeText_(dimsText(benchScene.scene.volume->dims())),
      first_(firstScene),
      log_(log) {}

void SceneRun::log(const std::string& line) const {
    if (log_) log_(line);
}

std::string SceneRun::saveImage(const std::string& name, const Image& img) const {
    const std::string rel = "images/" + bs_.id + "/" + slug(name) + ".png";
    writePng((c_.out / rel).string(), img, tone_);
    return rel;
}

std::function<void(int)> SceneRun::frameOf(const RenderSettings& s) const {
    return [this, s](int i) { caster_->render(movedCamera(cam_, i), w_, h_, s); };
}

ResultRow SceneRun::newRow(const std::string& group, const std::string& method,
                           const std::string& settings) const {
    ResultRow r;
    r.scene = bs_.id;
    r.group = group;
    r.method = method;
    r.settings = settings;
    r.device = "cpu";
    r.threads = c_.threads;
    r.width = w_;
    r.height = h_;
    r.volume = volumeText_;
    return r;
}

RenderSettings SceneRun::templatesSettings() const {
    RenderSettings s = base_;
    s.method = Method::Templates;
    return s;
}

void SceneRun::run() {
    std::filesystem::create_directories(c_.out / "images" / bs_.id);
    sum_.id = bs_.id;
    sum_.description = bs_.description;
    sum_.volume = volumeText_;

    log("scene " + bs_.id + " (" + bs_.description + ")");
    ref_ = c_.cache->get(bs_, w_, h_, c_.plan, c_.threads, log_);
    log("  reference: " + std::to_string(ref_.spp) + " spp, RMS noise " +
        formatNumber(ref_.rmsStandardError, 3) + (ref_.fromCache ? " (cached)" : ""));
    sum_.referenceSpp = ref_.spp;
    sum_.referenceRmsNoise = ref_.rmsStandardError;
    sum_.referenceMeanNoise = ref_.meanStandardError;
    sum_.referenceHalvesRmse = ref_.halvesRmse;
    sum_.referenceHalvesSsim = ref_.halvesSsim;
    sum_.referenceMs = ref_.milliseconds;
    sum_.referenceFromCache = ref_.fromCache;
    tiles_ = {{"reference", ref_.image}};
    sum_.referenceImage = saveImage("reference", ref_.image);

    base_.threads = c_.threads;
    RenderSettings unlit = base_;
    unlit.method = Method::Unlit;
    state_ = scene_;
    const auto setupStart = std::chrono::steady_clock::now();
    prepared_.prepare(state_, unlit);
    caster_ = std::make_unique<CpuRayCaster>(prepared_);
    sum_.casterSetupMs = msSince(setupStart);
    unlitFrame_ = frameOf(unlit);

    plainMethods();
    perSampleTemplates();
    templateSweep();
    templatesCached();
    equalTimePathTracer();
    gpuRows();
    vtkRows();

    sum_.sheetImage = "images/" + bs_.id + "/sheet.png";
    writeSheet((c_.out / sum_.sheetImage).string(), tiles_, tone_);
    c_.report.scenes.push_back(sum_);
}

// A CPU ray-casting row: the image at the benchmark camera (also the warm-up), then frames of a
// camera move interleaved with unlit's.
PrepareResult SceneRun::prepare(const RenderSettings& s) { return prepared_.prepare(state_, s); }

ResultRow SceneRun::measureCpu(const std::string& group, const std::string& settingsText,
                               const RenderSettings& s, Image& image) {
    const std::string method(methodName(s.method));
    ResultRow r = newRow(group, method, settingsText);
    // The light volume of s (templates-cached), already built by the caller, stays current:
    // unlit frames read nothing of it.
    prepare(s);
    RayCastStats st;
    image = caster().render(cam_, w_, h_, s, &st);
    timeAgainstUnlit(r, frames_, s.method == Method::Unlit, frameOf(s), unlitFrame_);
    setErrors(r, image, ref_.image, ref_.rmsStandardError);
    if (s.method == Method::Templates && st.samples > 0) {
        r.photonsPerSample = double(st.templates.photonsRead) / double(st.samples);
    }
    r.lightingBytes = 0.0;
    r.image = saveImage(method + (settingsText == "default" ? "" : "-" + settingsText), image);
    log("  " + method + " " + settingsText + ": " + formatNumber(r.msMedian, 4) + " ms (" +
        formatNumber(r.ratioToUnlit, 3) + "x unlit), rmse " + formatNumber(r.rmse, 3) + ", ssim " +
        formatNumber(r.ssim, 3));
    return r;
}

void SceneRun::plainMethods() {
    // The plain methods: ray casting that reads no templates or light volume, so it has no sweep
    // of its own below.
    Image image;
    for (const MethodInfo& info : methods()) {
        // Intensity projections have no lighting error to measure against the reference.
        if (!info.rayCast || info.needsTemplates || info.needsLightVolume || info.projection) {
            continue;
        }
        const Method m = info.method;
        RenderSettings s = base_;
        s.method = m;
        // The solved fluence is built by this prepare, so its build time is this one's.
        const PrepareResult prep = prepare(s);
        ResultRow r = measureCpu("main", "default", s, image);
        if (prep.fluenceBuilt) {
            r.msBuild = prep.fluence.msTotal;
            log("  " + std::string(info.name) + ": " + prep.fluence.plan.describe());
        }
        table().add(r);
        tiles_.push_back({std::string(methodName(m)), image});
    }
}

// Per-sample templates at the defaults.
void SceneRun::perSampleTemplates() {
    const RenderSettings tmpl = templatesSettings();
    {
        ResultRow r = measureCpu("main", "default", tmpl, templatesImage_);
        const auto set = prepared_.templates();
        r.lightingBytes = double(floatBytesOf(*set));
        r.msBuild = generationMsOf(*set);
        table().add(r);
        tiles_.push_back({"templates", templatesImage_});
    }
    templatesMs_ = table().rows().back().msMedian;
}

// Per-sample templates, one factor at a time.
void SceneRun::templateSweep() {
    if (first_ || c_.plan.sweepEveryScene) {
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
            RenderSettings s = templatesSettings();
            std::vector<Material> materials = scene_.materials;
            v.apply(s, materials);
            const bool regenerate = materials != scene_.materials;
            setMaterials(materials);
            const PrepareResult prep = prepare(s);
            Image img;
            ResultRow r = measureCpu("templates-sweep", v.label, s, img);
            const auto set = prepared_.templates();
            r.lightingBytes = double(s.packedTemplates ? set->packedBytes() : floatBytesOf(*set));
            // Only variants that change the templates generate any.
            r.msBuild = regenerate ? prep.templateUpdate.milliseconds : kNotApplicable;
            table().add(r);
            setMaterials(scene_.materials);
        }
    } else {
        c_.report.notes.push_back(bs_.id +
                                  ": the one-factor template sweep ran on the first scene "
                                  "only (--full runs it on every scene).");
    }
}

void SceneRun::templatesCached() {
    // templates-cached: each resolution with and without global shadowing.
    std::vector<int> resolutions = {2, 4};
    if (first_ || c_.plan.fullLightVolumeEveryScene) {
        resolutions.insert(resolutions.begin(), 1);
    } else {
        c_.report.notes.push_back(bs_.id +
                                  ": templates-cached at full resolution ran on the first "
                                  "scene only (--full runs it on every scene).");
    }
    for (int ds : resolutions) {
        for (bool gs : {false, true}) {
            RenderSettings s = base_;
            s.method = Method::TemplatesCached;
            s.lightVolume.downsample = ds;
            s.lightVolume.globalShadow = gs;
            const std::string label =
                "res=" + resolutionName(ds) + ";global-shadow=" + (gs ? "on" : "off");
            log("  templates-cached " + label + ": building the light volume");
            const LightVolumeStats built = prepare(s).lightVolume;
            // Every frame's prepare() finds nothing to do after a camera move; that check is
            // pure overhead, timed here on its own.
            Timing check;
            for (int i = 0; i < 3; ++i) {
                const auto checkStart = std::chrono::steady_clock::now();
                prepare(s);
                check.ms.push_back(msSince(checkStart));
            }
            const std::uint64_t before = prepared_.lightVolumeEvaluations();
            Image img;
            ResultRow r = measureCpu("templates-cached", label, s, img);
            sum_.cellsRecomputedByCameraMoves += prepared_.lightVolumeEvaluations() - before;
            r.msBuild = built.milliseconds;
            r.msCheck = check.median();
            r.lightingBytes = double(prepared_.lightVolumeBytes());
            const ImageComparison vs = compareImages(img, templatesImage_);
            r.rmseVsTemplates = vs.raw.rmse;
            r.ssimVsTemplates = vs.raw.ssim;
            // A material edit: only the cells it reaches re-evaluate.
            std::vector<Material> edited = scene_.materials;
            if (!edited.empty()) {
                Material& m = edited[std::size_t(bs_.editMaterial)];
                m.opacity *= kEditOpacityFactor;
                const auto editStart = std::chrono::steady_clock::now();
                setMaterials(edited);
                const LightVolumeStats e = prepare(s).lightVolume;
                r.msEdit = msSince(editStart);
                r.editCellsFraction =
                    built.evaluated > 0 ? double(e.evaluated) / double(built.evaluated) : 0.0;
                setMaterials(scene_.materials);
            }
            log("    build " + formatNumber(built.milliseconds, 4) + " ms, edit " +
                formatNumber(r.msEdit, 4) + " ms (" + formatNumber(100 * r.editCellsFraction, 3) +
                "% of the cells)");
            table().add(r);
            // The sheet shows the finest light volume with global shadowing (the default).
            if (gs && ds == resolutions.front()) {
                tiles_.push_back({"cached " + resolutionName(ds) + " +gs", img});
            }
        }
    }
}

void SceneRun::equalTimePathTracer() {
    // The path tracer at 1 spp and at the spp that takes as long as per-sample templates.
    {
        RenderSettings pathTrace = base_;
        pathTrace.method = Method::PathTrace;
        setMaterials(scene_.materials);
        prepare(pathTrace);  // the majorants
        PathTracer tracer(prepared_);
        auto ptSettings = [&](int spp, std::uint64_t seed) {
            PathTraceSettings p;
            p.samplesPerPixel = spp;
            p.seed = seed;
            p.threads = c_.threads;
            return p;
        };
        double oneSppMs = 0.0;
        for (int pass = 0; pass < 2; ++pass) {
            int spp = 1;
            if (pass == 1) {
                spp = int(std::lround(templatesMs_ / std::max(oneSppMs, 1e-3)));
                spp = std::clamp(spp, 2, 4096);
            }
            const Image img = tracer.render(cam_, w_, h_, ptSettings(spp, kEqualTimeSeed - 1));
            ResultRow r = newRow("equal-time", "pathtrace", "spp=" + std::to_string(spp));
            timeAgainstUnlit(
                r, frames_, false,
                [&](int i) {
                    tracer.render(movedCamera(cam_, i), w_, h_,
                                  ptSettings(spp, kEqualTimeSeed + std::uint64_t(i)));
                },
                unlitFrame_);
            r.spp = spp;
            r.lightingBytes = 0.0;
            setErrors(r, img, ref_.image, ref_.rmsStandardError);
            r.image = saveImage("pathtrace-spp" + std::to_string(spp), img);
            if (pass == 0) oneSppMs = r.msMedian;
            if (pass == 1) tiles_.push_back({"pathtrace " + std::to_string(spp) + " spp", img});
            log("  pathtrace " + std::to_string(spp) + " spp: " + formatNumber(r.msMedian, 4) +
                " ms, rmse " + formatNumber(r.rmse, 3));
            table().add(r);
        }
    }
}

void SceneRun::gpuRows() {
    // Our GPU renderer, for the methods it renders.
    if (c_.gpu->available()) {
        std::vector<RenderSettings> gpuMethods;
        for (const MethodInfo& info : methods()) {
            if (!info.gpu || info.projection) continue;
            RenderSettings s = base_;
            s.method = info.method;
            gpuMethods.push_back(s);
        }
        std::vector<std::string> gpuNotes;
        const std::vector<GpuMethodResult> results =
            c_.gpu->run(scene_, w_, h_, gpuMethods, frames_, gpuNotes);
        if (first_) {
            for (const std::string& n : gpuNotes) c_.report.notes.push_back(n);
        }
        double unlitMs = 0.0;
        for (const GpuMethodResult& g : results) {
            const std::string method(methodName(g.method));
            ResultRow r = newRow("gpu", method, "default");
            r.device = "gpu: " + c_.gpu->description();
            r.frames = g.frames;
            r.msMedian = g.msMedian;
            r.msMin = g.msMin;
            r.msMax = g.msMax;
            r.msGpu = g.gpuMsMedian;
            if (g.method == Method::Unlit) unlitMs = g.msMedian;
            r.ratioToUnlit = unlitMs > 0.0 ? g.msMedian / unlitMs : kNotApplicable;
            // The GPU reads the same templates (or light volume) as the CPU rows.
            const ResultRow* cpu = table().find(bs_.id, method);
            r.lightingBytes = cpu ? cpu->lightingBytes : 0.0;
            setErrors(r, g.image, ref_.image, ref_.rmsStandardError);
            r.image = saveImage("gpu-" + method, g.image);
            if (g.method == Method::Phong) tiles_.push_back({"gpu phong", g.image});
            log("  gpu " + method + ": " + formatNumber(r.msMedian, 4) + " ms, rmse " +
                formatNumber(r.rmse, 3));
            table().add(r);
        }
    }
}

void SceneRun::vtkRows() {
    const double stepMm = base_.stepFactor * scene_.referenceStepMm();
    // VTK's mappers, interleaved with our unlit frames so the ratios are side by side.
    if (c_.vtk) {
        for (VtkMapper mapper : {VtkMapper::Gpu, VtkMapper::Cpu}) {
            for (bool shaded : {false, true}) {
                try {
                    VtkPeer peer(scene_, prepared_.classification(), w_, h_, mapper, shaded, stepMm,
                                 c_.threads);
                    const Image img = peer.render(cam_);
                    ResultRow r = newRow("peer", peer.name(), "default");
                    timeAgainstUnlit(
                        r, frames_, false, [&](int i) { peer.renderFrame(movedCamera(cam_, i)); },
                        unlitFrame_);
                    r.device = peer.description();
                    if (mapper == VtkMapper::Gpu) c_.report.vtkGpuDescription = r.device;
                    setErrors(r, img, ref_.image, ref_.rmsStandardError);
                    r.image = saveImage(peer.name(), img);
                    if (shaded) tiles_.push_back({peer.name(), img});
                    log("  " + peer.name() + ": " + formatNumber(r.msMedian, 4) + " ms (" +
                        formatNumber(r.ratioToUnlit, 3) + "x unlit), rmse " +
                        formatNumber(r.rmse, 3));
                    table().add(r);
                } catch (const std::exception& e) {
                    c_.report.notes.push_back(bs_.id + ": VTK " +
                                              (mapper == VtkMapper::Gpu ? "GPU" : "CPU") +
                                              " mapper failed: " + e.what());
                }
            }
        }
        // Our times as ratios to theirs: both measured against the same unlit frames.
        const ResultRow* vcs = table().find(bs_.id, "vtk-cpu-shaded");
        const ResultRow* vgs = table().find(bs_.id, "vtk-gpu-shaded");
        const double vcsRatio = vcs ? vcs->ratioToUnlit : kNotApplicable;
        const double vgsRatio = vgs ? vgs->ratioToUnlit : kNotApplicable;
        const double vcsMs = vcs ? vcs->msMedian : kNotApplicable;
        const double vgsMs = vgs ? vgs->msMedian : kNotApplicable;
        for (ResultRow& r : table().rows()) {
            if (r.scene != bs_.id) continue;
            if (r.group == "gpu") {
                r.ratioToVtkCpuShaded = r.msMedian / vcsMs;
                r.ratioToVtkGpuShaded = r.msMedian / vgsMs;
            } else {
                r.ratioToVtkCpuShaded = r.ratioToUnlit / vcsRatio;
                r.ratioToVtkGpuShaded = r.ratioToUnlit / vgsRatio;
            }
        }
    }
}

}  // namespace diaphane::bench
