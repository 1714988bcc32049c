#include "ui/CpuRenderService.h"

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

#include "core/CpuRayCaster.h"
#include "core/PathTracer.h"

namespace diaphane::ui {
namespace {

// The render threads' nice value (0 is the UI thread's, 19 the lowest priority).
constexpr int kRenderNice = 10;

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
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

}  // namespace

CpuRenderService::CpuRenderService(QObject* parent) : QObject(parent) {
    qRegisterMetaType<RenderedFrame>();
    qRegisterMetaType<TemplateLibrary::UpdateStats>();
    thread_ = std::thread([this] { run(); });
}

CpuRenderService::~CpuRenderService() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        pending_.reset();
    }
    wake_.notify_all();
    thread_.join();
}

void CpuRenderService::request(RenderRequest request) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_ = std::move(request);
    }
    wake_.notify_one();
}

bool CpuRenderService::busy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return working_ || pending_.has_value();
}

void CpuRenderService::run() {
#ifdef __linux__
    // Below the UI thread: on a machine with few cores the render threads (which inherit this
    // nice value) must not take the time the event loop needs to answer the mouse.
    setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), kRenderNice);
#endif
    // Worker-thread state: the renderers and the serials each is up to date with.
    std::unique_ptr<CpuRayCaster> caster;
    quint64 volumeSerial = 0, classificationSerial = 0, lightingSerial = 0;
    std::unique_ptr<PathTracer> tracer;
    quint64 ptVolumeSerial = 0, ptClassificationSerial = 0, ptLightingSerial = 0;
    // A progressive path-traced image in progress: its request and the next pass size.
    std::optional<RenderRequest> refining;
    int passSamples = 1;

    auto emitFrame = [this](RenderedFrame frame) {
        // Queued to the service's thread; dropped if the service is gone.
        QMetaObject::invokeMethod(
            this, [this, frame] { emit frameReady(frame); }, Qt::QueuedConnection);
    };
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
        }
        RenderedFrame frame;
        frame.requestId = req.id;
        frame.preview = req.preview;
        frame.method = req.settings.method;
        frame.camera = req.scene.camera;
        try {
            const auto start = std::chrono::steady_clock::now();
            if (req.settings.method == Method::PathTrace) {
                if (!continuing) {
                    if (!tracer || req.volumeSerial != ptVolumeSerial) {
                        tracer.reset();
                        tracer = std::make_unique<PathTracer>(req.scene);
                    } else {
                        if (req.classificationSerial != ptClassificationSerial) {
                            tracer->setClassification(req.scene.transferFunction,
                                                      req.scene.materials);
                        }
                        if (req.lightingSerial != ptLightingSerial) {
                            tracer->setLighting(req.scene.lighting);
                        }
                    }
                    ptVolumeSerial = req.volumeSerial;
                    ptClassificationSerial = req.classificationSerial;
                    ptLightingSerial = req.lightingSerial;
                    PathTraceSettings pts;
                    pts.clipping = req.settings.clipping;
                    pts.threads = req.settings.threads;
                    tracer->start(req.scene.camera, req.width, req.height, pts);
                    passSamples = 1;
                }
                frame.classificationMs = millisecondsSince(start);
                const auto renderStart = std::chrono::steady_clock::now();
                tracer->accumulate(passSamples);
                frame.renderMs = millisecondsSince(renderStart);
                frame.samplesPerPixel = tracer->samplesPerPixel();
                frame.image = toQImage(tracer->image(), req.tone);
                // Previews take one pass; full images double their passes up to 8 samples.
                frame.refining = !req.preview && frame.samplesPerPixel < kPathTraceSamples;
                if (frame.refining) {
                    refining = req;
                    passSamples =
                        std::min({2 * passSamples, 8, kPathTraceSamples - frame.samplesPerPixel});
                }
            } else {
                if (!caster || req.volumeSerial != volumeSerial) {
                    caster.reset();  // free the old volume's sampler first
                    caster = std::make_unique<CpuRayCaster>(req.scene);
                    frame.templatesUpdated = true;
                    frame.templateUpdate = caster->lastTemplateUpdate();
                } else if (req.classificationSerial != classificationSerial) {
                    caster->setClassification(req.scene.transferFunction, req.scene.materials);
                    frame.templatesUpdated = true;
                    frame.templateUpdate = caster->lastTemplateUpdate();
                }
                if (req.lightingSerial != lightingSerial) caster->setLighting(req.scene.lighting);
                volumeSerial = req.volumeSerial;
                classificationSerial = req.classificationSerial;
                lightingSerial = req.lightingSerial;
                frame.classificationMs = millisecondsSince(start);

                // templates-cached after a light change: a frame from the coarse light volume
                // first (a fraction of a second), then one from the requested resolution.
                bool lightVolumeDone = true;
                if (req.settings.method == Method::TemplatesCached && !req.preview) {
                    lightVolumeDone = caster->refineLightVolume(req.settings);
                }
                const auto renderStart = std::chrono::steady_clock::now();
                const Image image =
                    caster->render(req.scene.camera, req.width, req.height, req.settings);
                frame.renderMs = millisecondsSince(renderStart);
                frame.image = toQImage(image, req.tone);
                frame.refining = !lightVolumeDone;
                if (frame.refining) refining = req;
            }
            frame.size = frame.image.size();
        } catch (const std::exception& e) {
            frame.error = QString::fromUtf8(e.what());
            refining.reset();
        }
        emitFrame(std::move(frame));
    }
}

}  // namespace diaphane::ui
