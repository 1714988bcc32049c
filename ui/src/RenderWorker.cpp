#include "ui/RenderWorker.h"

#include <QMetaObject>
#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif
#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>

#include "core/AutoExposure.h"
#include "core/CpuRayCaster.h"
#include "core/PathTracer.h"
#include "core/PreparedScene.h"

namespace diaphane::ui {
namespace {

// The render threads' nice value (0 is the UI thread's, 19 the lowest priority).
constexpr int kRenderNice = 10;
// After announcing a prepared scene the worker waits at most this long for the GPU upload
// before it refines (and so changes) the scene further.
constexpr auto kUploadWait = std::chrono::milliseconds(250);
// Progress signals at most this often.
constexpr double kProgressIntervalMs = 100.0;

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// The exposure a frame is shown with: a preview keeps the current one (a camera drag must not
// pump); a full frame with automatic exposure measures its own, steadied against the current.
ToneMapping frameToneMapping(const RenderRequest& req, const Image& image) {
    ToneMapping tone = req.tone;
    if (tone.autoExposure && !req.preview) {
        tone.exposure =
            steadyExposure(req.autoExposureKnown ? tone.exposure : 0.0f, autoExposure(image));
    }
    return tone;
}

QImage toQImage(const Image& image, const ToneMapping& tone) {
    const std::vector<std::uint8_t> rgba = image.toSrgb8(tone);
    QImage out(image.width(), image.height(), QImage::Format_RGBA8888);
    for (int y = 0; y < image.height(); ++y) {
        std::memcpy(out.scanLine(y), rgba.data() + std::size_t(y) * image.width() * 4,
                    std::size_t(image.width()) * 4);
    }
    return out;
}

// Whether `next` changes what the light volume of `current` is being built for: then the
// build in progress is of no use.
bool invalidatesLighting(const RenderRequest& current, const RenderRequest& next) {
    return next.scene.volume != current.scene.volume ||
           !(next.scene.lighting == current.scene.lighting) ||
           !(next.scene.transferFunction == current.scene.transferFunction) ||
           !(next.scene.materials == current.scene.materials) ||
           !(next.settings.lightVolume == current.settings.lightVolume);
}

}  // namespace

// The worker thread's renderers: the prepared scene and what renders from it.
struct RenderWorker::State {
    PreparedScene prepared;
    CpuRayCaster caster{prepared};
    std::unique_ptr<PathTracer> tracer;
    int passSamples = 1;
};

RenderWorker::RenderWorker(QObject* parent) : QObject(parent), state_(std::make_unique<State>()) {
    qRegisterMetaType<RenderedFrame>();
    qRegisterMetaType<TemplateLibrary::UpdateStats>();
    thread_ = std::thread([this] { run(); });
}

RenderWorker::~RenderWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        pending_.reset();
    }
    cancel_ = true;
    wake_.notify_all();
    thread_.join();
}

void RenderWorker::request(RenderRequest request) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (inWork_ && invalidatesLighting(*inWork_, request)) cancel_ = true;
        pending_ = std::move(request);
    }
    wake_.notify_all();
}

void RenderWorker::cancelWork() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!inWork_) return;
    userCancel_ = true;
    cancel_ = true;
    // A request queued behind it (the full frame after a preview) would start the same work.
    pending_.reset();
}

bool RenderWorker::busy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return working_ || pending_.has_value();
}

const PreparedScene* RenderWorker::lockForUpload() {
    if (!sceneMutex_.try_lock()) return nullptr;
    return &state_->prepared;
}

void RenderWorker::unlockAfterUpload(quint64 preparedStep) {
    sceneMutex_.unlock();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        uploadedStep_ = std::max(uploadedStep_, preparedStep);
    }
    wake_.notify_all();
}

std::optional<RenderedFrame> RenderWorker::step(const RenderRequest& req, bool continuing,
                                                bool* more) {
    State& st = *state_;
    RenderedFrame frame;
    frame.requestId = req.id;
    frame.preview = req.preview;
    frame.method = req.settings.method;
    frame.settings = req.settings;
    frame.camera = req.scene.camera;
    *more = false;
    const MethodInfo& method = methodInfo(req.settings.method);
    std::unique_lock<std::mutex> sceneLock(sceneMutex_);
    PrepareOptions options;
    // A full frame after an edit shows the coarse light volume first; previews never build one
    // beyond what their own settings ask for.
    options.coarseFirst = !req.preview;
    options.cancel = &cancel_;
    auto lastProgress = std::chrono::steady_clock::now();
    options.progress = [&](double f) {
        if (millisecondsSince(lastProgress) < kProgressIntervalMs) return;
        lastProgress = std::chrono::steady_clock::now();
        const quint64 id = req.id;
        QMetaObject::invokeMethod(
            this, [this, id, f] { emit progress(id, f); }, Qt::QueuedConnection);
    };
    const auto start = std::chrono::steady_clock::now();
    // With the lighting on the GPU the CPU prepares what it reads: templates, no light volume.
    RenderSettings prepareFor = req.settings;
    if (req.lightingOnGpu && method.needsLightVolume) prepareFor.method = Method::Templates;
    const PrepareResult prep = st.prepared.prepare(req.scene, prepareFor, options);
    frame.preparedStep = ++steps_;
    frame.classificationMs = millisecondsSince(start);
    frame.templatesUpdated = prep.templatesUpdated;
    frame.templateUpdate = prep.templateUpdate;
    frame.lightVolumeDownsample = prep.lightVolumeDownsample;
    if (const FluenceSolver* f = st.prepared.fluence(req.settings)) {
        frame.fluencePlan = QString::fromStdString((prep.fluenceLevel == 1 ? "coarse " : "") +
                                                   f->plan().describe());
    }
    if (prep.cancelled) return std::nullopt;  // a newer request made it stale; it runs next
    if (req.prepareOnly) {
        frame.refining = !prep.complete;
        *more = !prep.complete;
        return frame;
    }
    const auto renderStart = std::chrono::steady_clock::now();
    if (!method.rayCast) {
        if (!continuing || !st.tracer) {
            st.tracer = std::make_unique<PathTracer>(st.prepared);
            PathTraceSettings pts;
            pts.clipping = req.settings.clipping;
            pts.threads = req.settings.threads;
            st.tracer->start(req.scene.camera, req.width, req.height, pts);
            st.passSamples = 1;
        }
        st.tracer->accumulate(st.passSamples);
        frame.renderMs = millisecondsSince(renderStart);
        frame.samplesPerPixel = st.tracer->samplesPerPixel();
        const ToneMapping tone = frameToneMapping(req, st.tracer->image());
        frame.exposure = tone.exposure;
        frame.image = toQImage(st.tracer->image(), tone);
        // Previews take one pass; full images double their passes up to 8 samples.
        frame.refining = !req.preview && frame.samplesPerPixel < kPathTraceSamples;
        if (frame.refining) {
            st.passSamples =
                std::min({2 * st.passSamples, 8, kPathTraceSamples - frame.samplesPerPixel});
        }
    } else {
        const Image image = st.caster.render(req.scene.camera, req.width, req.height, req.settings);
        frame.renderMs = millisecondsSince(renderStart);
        const ToneMapping tone = frameToneMapping(req, image);
        frame.exposure = tone.exposure;
        frame.image = toQImage(image, tone);
        frame.refining = !prep.complete;
    }
    frame.size = frame.image.size();
    *more = frame.refining;
    return frame;
}

void RenderWorker::run() {
#ifdef __linux__
    // Below the UI thread: on a machine with few cores the render threads (which inherit this
    // nice value) must not take the time the event loop needs to answer the mouse.
    setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), kRenderNice);
#endif
    std::optional<RenderRequest> refining;
    for (;;) {
        RenderRequest req;
        bool continuing = false;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            working_ = refining.has_value();
            wake_.wait(lock, [&] { return stop_ || pending_.has_value() || refining; });
            if (stop_) return;
            if (pending_) {
                req = std::move(*pending_);
                pending_.reset();
                refining.reset();
            } else {
                req = *refining;
                continuing = true;
            }
            working_ = true;
            inWork_ = req;
            cancel_ = false;
            userCancel_ = false;
        }
        std::optional<RenderedFrame> result;
        bool more = false;
        try {
            result = step(req, continuing, &more);
        } catch (const std::exception& e) {
            result = RenderedFrame{};
            result->requestId = req.id;
            result->preview = req.preview;
            result->method = req.settings.method;
            result->settings = req.settings;
            result->error = QString::fromUtf8(e.what());
            more = false;
        }
        // A finished request stops here: refining it again would redraw the same frame forever
        // (the idle application burning both cores).
        if (more) {
            refining = req;
        } else {
            refining.reset();
        }
        bool byUser = false;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            inWork_.reset();
            byUser = userCancel_;
            userCancel_ = false;
        }
        if (byUser) {  // the user stopped it (maybe just as a step ended): no further steps
            refining.reset();
            more = false;
        }
        if (result) {
            const RenderedFrame frame = std::move(*result);
            const bool prepareOnly = req.prepareOnly;
            // Queued to the worker object's thread; dropped if it is gone.
            QMetaObject::invokeMethod(
                this,
                [this, frame, prepareOnly] {
                    if (prepareOnly) {
                        emit preparedReady(frame);
                    } else {
                        emit frameReady(frame);
                    }
                },
                Qt::QueuedConnection);
        }
        if (byUser) {  // after the step's frame, if any
            const quint64 id = req.id;
            QMetaObject::invokeMethod(
                this, [this, id] { emit cancelled(id); }, Qt::QueuedConnection);
        }
        if (!result) continue;  // cancelled: nothing more to do
        const quint64 lastStep = steps_;
        const bool prepareOnly = req.prepareOnly;
        if (prepareOnly && more) {
            // Give the UI thread the chance to upload this step before the next changes it.
            std::unique_lock<std::mutex> lock(mutex_);
            const quint64 step = lastStep;
            wake_.wait_for(lock, kUploadWait,
                           [&] { return stop_ || pending_.has_value() || uploadedStep_ >= step; });
        }
    }
}

}  // namespace diaphane::ui
