#include "RealRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "bench/FrameTiming.h"
#include "bench/MachineInfo.h"
#include "bench/ProcessMemory.h"
#include "core/Error.h"
#include "core/ImageMetrics.h"
#include "core/Methods.h"

namespace diaphane::bench {
namespace {

// The light change: the first light turned this far about the camera's up axis.
constexpr double kLightTurnDeg = 30.0;

// Box filter to w x h: source pixel (x, y) goes to (x w / W, y h / H), the mean of each.
Image boxFiltered(const Image& in, int w, int h) {
    if (in.width() == w && in.height() == h) return in;
    Image out(w, h);
    std::vector<float> count(std::size_t(w) * h, 0.0f);
    for (int y = 0; y < in.height(); ++y)
        for (int x = 0; x < in.width(); ++x) {
            const int ox = int(std::int64_t(x) * w / in.width());
            const int oy = int(std::int64_t(y) * h / in.height());
            out.at(ox, oy) += in.at(x, y);
            count[std::size_t(oy) * w + ox] += 1.0f;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float n = count[std::size_t(y) * w + x];
            if (n > 0.0f) out.at(x, y) /= n;
        }
    return out;
}

glm::dvec3 rotated(glm::dvec3 v, glm::dvec3 axis, double deg) {
    const double a = glm::radians(deg);
    const glm::dvec3 k = glm::normalize(axis);
    return v * std::cos(a) + glm::cross(k, v) * std::sin(a) +
           k * glm::dot(k, v) * (1.0 - std::cos(a));
}

std::string sizeText(int size) { return std::to_string(size) + "x" + std::to_string(size); }

}  // namespace

RealRun::RealRun(BenchContext& context, const BenchScene& scene, RealSceneSummary summary,
                 const BenchLog& log)
    : c_(context), bs_(scene), scene_(scene.scene), sum_(std::move(summary)), log_(log) {}

void RealRun::log(const std::string& line) const {
    if (log_) log_(line);
}

ResultRow RealRun::newRow(const std::string& group, const std::string& method, int size) const {
    ResultRow r;
    r.scene = bs_.id;
    r.group = group;
    r.method = method;
    r.settings = "default";
    r.device = "cpu";
    r.threads = c_.threads;
    r.width = size;
    r.height = size;
    r.volume = sum_.volume;
    r.voxels = sum_.voxels;
    r.referenceSize = ref_.image.width();
    if (sum_.loadMs > 0.0) r.msLoad = sum_.loadMs;
    if (sum_.dcmtkRan) r.msDcmtk = sum_.dcmtkMs;
    return r;
}

void RealRun::errors(ResultRow& r, const Image& image) const {
    setErrors(r, boxFiltered(image, ref_.image.width(), ref_.image.height()), ref_.image,
              ref_.rmsStandardError);
}

std::string RealRun::saveImage(const std::string& name, int size, const Image& image) const {
    const std::string rel = "images/" + bs_.id + "/" + name + "-" + std::to_string(size) + ".png";
    writePng((c_.out / rel).string(), image, metricsToneMapping());
    return rel;
}

void RealRun::unlitFrame(int frame, int size) {
    unlitPrepared_.prepare(scene_, unlit_);
    unlitCaster_->render(movedCamera(scene_.camera, frame), size, size, unlit_);
}

Lighting RealRun::movedLighting() const {
    Lighting l = scene_.lighting;
    if (!l.lights.empty()) {
        Light& first = l.lights.front();
        const glm::dvec3 up = scene_.camera.up();
        if (first.type == LightType::Directional) {
            first.direction = rotated(first.direction, up, kLightTurnDeg);
        } else {
            first.position = scene_.camera.target +
                             rotated(first.position - scene_.camera.target, up, kLightTurnDeg);
        }
    }
    return l;
}

std::vector<Material> RealRun::editedMaterials() const {
    std::vector<Material> m = scene_.materials;
    if (!m.empty()) m[std::size_t(bs_.editMaterial)].opacity *= kEditOpacityFactor;
    return m;
}

void RealRun::run() {
    std::filesystem::create_directories(c_.out / "images" / bs_.id);
    log("scene " + bs_.id + " (" + bs_.description + ")");
    const int refSize = c_.plan.realReferenceSize;
    ref_ = c_.cache->get(bs_, refSize, refSize, c_.plan, c_.threads, log_);
    log("  reference " + sizeText(refSize) + ": " + std::to_string(ref_.spp) + " spp, RMS noise " +
        formatNumber(ref_.rmsStandardError, 3) + (ref_.fromCache ? " (cached)" : ""));
    sum_.referenceSize = refSize;
    sum_.referenceSpp = ref_.spp;
    sum_.referenceRmsNoise = ref_.rmsStandardError;
    sum_.referenceMs = ref_.milliseconds;
    sum_.referenceFromCache = ref_.fromCache;
    sum_.referenceImage = "images/" + bs_.id + "/reference-" + std::to_string(refSize) + ".png";
    writePng((c_.out / sum_.referenceImage).string(), ref_.image, metricsToneMapping());

    unlit_.threads = c_.threads;
    unlit_.method = Method::Unlit;
    unlitPrepared_.prepare(scene_, unlit_);
    unlitCaster_ = std::make_unique<CpuRayCaster>(unlitPrepared_);
    warmUp();

    std::vector<Method> ours;
    for (const std::string& name : c_.plan.realMethods) {
        const auto m = methodFromName(name);
        if (!m) throw Error("--methods", "unknown method '" + name + "'");
        const MethodInfo& info = methodInfo(*m);
        if (!info.rayCast || info.projection) {
            throw Error("--methods", "'" + name + "' is not a ray-casting method with lighting");
        }
        ours.push_back(*m);
    }
    for (int size : c_.plan.realImageSizes) {
        c_.report.loadMax = std::max(c_.report.loadMax, loadAverage1());
        for (Method m : ours) {
            try {
                ourMethod(m, size);
            } catch (const std::exception& e) {
                // One method failing (memory, a solver's limit) leaves the others measured.
                c_.report.notes.push_back(bs_.id + " at " + sizeText(size) + ": " +
                                          std::string(methodName(m)) + " failed: " + e.what());
                log("  " + sizeText(size) + " " + std::string(methodName(m)) +
                    " failed: " + e.what());
            }
        }
        if (c_.vtk) {
            for (VtkMapper mapper : {VtkMapper::Cpu, VtkMapper::Gpu}) {
                for (bool shaded : {false, true}) {
                    try {
                        vtkPeer(mapper, shaded, size);
                    } catch (const std::exception& e) {
                        c_.report.notes.push_back(bs_.id + " at " + sizeText(size) + ": VTK " +
                                                  (mapper == VtkMapper::Gpu ? "GPU" : "CPU") +
                                                  " mapper failed: " + e.what());
                    }
                }
            }
        }
        ratiosToVtk(size);
    }
    c_.report.real.push_back(sum_);
}

// The first timed build of a process pays for its thread pool, first-touch page faults and
// the allocator's growth: one untimed build and frame of the first method takes them.
void RealRun::warmUp() {
    if (c_.plan.realMethods.empty()) return;
    const auto m = methodFromName(c_.plan.realMethods.front());
    if (!m) return;
    RenderSettings s = unlit_;
    s.method = *m;
    const int size = c_.plan.realReferenceSize;
    PreparedScene p;
    p.prepare(scene_, s);
    const CpuRayCaster caster(p);
    caster.render(scene_.camera, size, size, s);
    unlitFrame(0, size);
}

void RealRun::ourMethod(Method method, int size) {
    const std::string name(methodName(method));
    ResultRow r = newRow("real", name, size);
    RenderSettings s = unlit_;
    s.method = method;
    Scene state = scene_;
    {
        ProcessMemory::resetPeak();
        const double rssBefore = ProcessMemory::residentBytes();
        PreparedScene p;
        // From the loaded volume to the first frame.
        const auto start = std::chrono::steady_clock::now();
        p.prepare(state, s);
        r.msBuild = msSince(start);
        const CpuRayCaster caster(p);
        const Image image = caster.render(scene_.camera, size, size, s);
        r.msFirstFrame = msSince(start);
        // Camera moves: each frame's prepare() finds nothing to do, as in the app.
        const auto frame = [&](int i) {
            p.prepare(state, s);
            caster.render(movedCamera(scene_.camera, i), size, size, s);
        };
        timeAgainstUnlit(r, c_.plan.frames, method == Method::Unlit, frame,
                         [&](int i) { unlitFrame(i, size); });
        // A light change, then a material edit, each to the full-quality frame.
        state.lighting = movedLighting();
        const auto light = std::chrono::steady_clock::now();
        p.prepare(state, s);
        caster.render(scene_.camera, size, size, s);
        r.msLightFrame = msSince(light);
        state.materials = editedMaterials();
        const auto edit = std::chrono::steady_clock::now();
        p.prepare(state, s);
        caster.render(scene_.camera, size, size, s);
        r.msEditFrame = msSince(edit);
        r.peakRssBytes = ProcessMemory::peakBytes();
        r.rssDeltaBytes = std::max(0.0, r.peakRssBytes - rssBefore);
        const DerivedBytes bytes = p.derivedBytes();
        r.derivedBytes = double(bytes.total());
        r.lightingBytes =
            double(bytes.templates + bytes.majorants + bytes.lightVolume + bytes.fluence);
        errors(r, image);
        r.image = saveImage(name, size, image);
    }
    log("  " + sizeText(size) + " " + name + ": first frame " + formatNumber(r.msFirstFrame, 4) +
        " ms, camera move " + formatNumber(r.msMedian, 4) + " ms (" +
        formatNumber(r.ratioToUnlit, 3) + "x unlit), light " + formatNumber(r.msLightFrame, 4) +
        " ms, edit " + formatNumber(r.msEditFrame, 4) + " ms, +" +
        formatNumber(r.rssDeltaBytes / 1048576.0, 4) + " MiB peak, rmse " +
        formatNumber(r.rmse, 3));
    c_.report.table.add(r);
}

void RealRun::vtkPeer(VtkMapper mapper, bool shaded, int size) {
    const double stepMm = unlit_.stepFactor * scene_.referenceStepMm();
    // The edit's classification, made before the clock starts: it is ours, not VTK's work.
    const Classification edited(scene_.transferFunction, editedMaterials(),
                                scene_.volume->valueRange(), unlitPrepared_.referenceStepMm());
    const Lighting moved = movedLighting();
    ResultRow r;
    {
        ProcessMemory::resetPeak();
        const double rssBefore = ProcessMemory::residentBytes();
        const auto start = std::chrono::steady_clock::now();
        VtkPeer peer(scene_, unlitPrepared_.classification(), size, size, mapper, shaded, stepMm,
                     c_.threads);  // renders its first frame
        r = newRow("peer", peer.name(), size);
        r.msFirstFrame = msSince(start);
        r.device = peer.description();
        const Image image = peer.render(scene_.camera);
        timeAgainstUnlit(
            r, c_.plan.frames, false,
            [&](int i) { peer.renderFrame(movedCamera(scene_.camera, i)); },
            [&](int i) { unlitFrame(i, size); });
        const auto light = std::chrono::steady_clock::now();
        peer.setLighting(moved, scene_.camera.target);
        peer.renderFrame(scene_.camera);
        r.msLightFrame = msSince(light);
        const auto edit = std::chrono::steady_clock::now();
        peer.setClassification(edited, moved);
        peer.renderFrame(scene_.camera);
        r.msEditFrame = msSince(edit);
        r.peakRssBytes = ProcessMemory::peakBytes();
        r.rssDeltaBytes = std::max(0.0, r.peakRssBytes - rssBefore);
        r.derivedBytes = peer.dataBytes();
        errors(r, image);
        r.image = saveImage(peer.name(), size, image);
        if (mapper == VtkMapper::Gpu) c_.report.vtkGpuDescription = r.device;
    }
    log("  " + sizeText(size) + " " + r.method + ": first frame " +
        formatNumber(r.msFirstFrame, 4) + " ms, camera move " + formatNumber(r.msMedian, 4) +
        " ms (" + formatNumber(r.ratioToUnlit, 3) + "x unlit), light " +
        formatNumber(r.msLightFrame, 4) + " ms, edit " + formatNumber(r.msEditFrame, 4) +
        " ms, rmse " + formatNumber(r.rmse, 3));
    c_.report.table.add(r);
}

// Our camera-move times as ratios to VTK's: both were measured against the same unlit frames,
// so each ratio is ours/unlit over theirs/unlit.
void RealRun::ratiosToVtk(int size) {
    auto peerRatio = [&](const std::string& name) {
        for (const ResultRow& r : c_.report.table.rows()) {
            if (r.scene == bs_.id && r.width == size && r.method == name) return r.ratioToUnlit;
        }
        return kNotApplicable;
    };
    const double cpu = peerRatio("vtk-cpu"), cpuShaded = peerRatio("vtk-cpu-shaded");
    const double gpu = peerRatio("vtk-gpu"), gpuShaded = peerRatio("vtk-gpu-shaded");
    for (ResultRow& r : c_.report.table.rows()) {
        if (r.scene != bs_.id || r.width != size) continue;
        r.ratioToVtkCpu = r.ratioToUnlit / cpu;
        r.ratioToVtkCpuShaded = r.ratioToUnlit / cpuShaded;
        r.ratioToVtkGpu = r.ratioToUnlit / gpu;
        r.ratioToVtkGpuShaded = r.ratioToUnlit / gpuShaded;
    }
}

}  // namespace diaphane::bench
