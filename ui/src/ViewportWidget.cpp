#include "ui/ViewportWidget.h"

#include <QApplication>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QOpenGLPaintDevice>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <exception>

#include "core/AutoExposure.h"
#include "core/Error.h"
#include "core/Methods.h"
#include "render/GpuError.h"
#include "render/GpuRayCaster.h"
#include "render/SoftwareRasterizer.h"
#include "ui/CameraController.h"
#include "ui/GpuViewportRenderer.h"
#include "ui/LightSphereMapping.h"
#include "ui/MethodText.h"
#include "ui/OrientationMarker.h"
#include "ui/RenderWorker.h"
#include "ui/SceneDocument.h"
#include "ui/SliceWindow.h"
#include "ui/ViewProjection.h"
#include "ui/ViewportWindow.h"

namespace diaphane::ui {
namespace {

QColor displayColor(glm::vec3 linear) {
    return QColor::fromRgbF(srgbEncode(linear.r), srgbEncode(linear.g), srgbEncode(linear.b));
}

}  // namespace

ViewportWidget::ViewportWidget(SceneDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      surface_(new ViewportWindow(this)),
      worker_(std::make_unique<RenderWorker>()),
      gpu_(std::make_unique<GpuViewportRenderer>(kPreviewScale)) {
    setMinimumSize(160, 120);
    setFocusPolicy(Qt::ClickFocus);  // a click in the view ends editing in a panel's field
    setAttribute(Qt::WA_OpaquePaintEvent);
    container_ = QWidget::createWindowContainer(surface_, this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(container_);
    container_->hide();  // shown while the GPU renders
    settleTimer_.setSingleShot(true);
    settleTimer_.setInterval(kSettleMs);
    connect(&settleTimer_, &QTimer::timeout, this, &ViewportWidget::refine);
    connect(worker_.get(), &RenderWorker::frameReady, this, &ViewportWidget::cpuFrameReady);
    connect(worker_.get(), &RenderWorker::preparedReady, this, &ViewportWidget::gpuPrepared);
    connect(worker_.get(), &RenderWorker::progress, this, &ViewportWidget::workerProgress);
    connect(worker_.get(), &RenderWorker::cancelled, this, &ViewportWidget::workerCancelled);
    for (auto signal : {&SceneDocument::sceneReplaced, &SceneDocument::classificationChanged,
                        &SceneDocument::lightingChanged, &SceneDocument::renderSettingsChanged,
                        &SceneDocument::cameraChanged}) {
        connect(document_, signal, this, &ViewportWidget::sceneChanged);
    }
    connect(document_, &SceneDocument::toneMappingChanged, this,
            &ViewportWidget::toneMappingChanged);
    connect(document_, &SceneDocument::interactionChanged, this, [this](bool on) {
        if (!on) refine();
    });
    // The 3D cursor follows the slice views' crosshairs (an overlay: no new frame).
    connect(document_, &SceneDocument::sliceViewsChanged, this, [this] {
        if (overlays_ && document_->sliceViews().layout != ViewLayout::ThreeD) repaint3d();
    });
    probeGl();
}

ViewportWidget::~ViewportWidget() {
    // The context may already be gone (aboutToBeDestroyed ran releaseGl); otherwise free now,
    // while the surface still exists. The surface, a child, outlives this destructor's body:
    // its context must not call back into a half-destroyed widget when it goes.
    releaseGl();
    if (QOpenGLContext* context = surface_->context()) context->disconnect(this);
}

void ViewportWidget::probeGl() {
    // A context of the default format (4.5 core, set by main) on an offscreen surface: enough to
    // ask what the GPU renderer needs without showing a window.
    QOpenGLContext context;
    context.setFormat(QSurfaceFormat::defaultFormat());
    QOffscreenSurface offscreen;
    if (!context.create()) {
        gpuProblem_ = tr("no OpenGL context could be created");
        return;
    }
    offscreen.setFormat(context.format());
    offscreen.create();
    if (!context.makeCurrent(&offscreen)) {
        gpuProblem_ = tr("no OpenGL context could be made current");
        return;
    }
    QOpenGLFunctions* f = context.functions();
    const auto* renderer = reinterpret_cast<const char*>(f->glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(f->glGetString(GL_VERSION));
    gpuDescription_ = QStringLiteral("%1, OpenGL %2")
                          .arg(QString::fromUtf8(renderer ? renderer : "unknown renderer"),
                               QString::fromUtf8(version ? version : "unknown version"));
    gl_.software = render::isSoftwareRasterizer(renderer ? renderer : "");
    std::string why;
    gl_.usable = render::GpuRayCaster::contextSupported(&why);
    if (!gl_.usable) {
        gpuProblem_ = tr("no OpenGL 4.5 context (%1)").arg(QString::fromStdString(why));
    }
    context.doneCurrent();
}

void ViewportWidget::releaseGl() {
    if (!gpu_->alive()) return;
    surface_->makeCurrent();
    gpu_->release();
    surface_->doneCurrent();
}

void ViewportWidget::repaint3d() {
    if (backend_ == Backend::Gpu) {
        surface_->update();
    } else {
        update();
    }
}

QImage ViewportWidget::grabFramebuffer() {
    const double dpr = devicePixelRatioF();
    const QSize pixels(int(std::lround(width() * dpr)), int(std::lround(height() * dpr)));
    if (backend_ == Backend::Gpu && surface_->isValid()) {
        surface_->makeCurrent();
        QOpenGLFramebufferObject fbo(pixels);
        QImage image;
        if (renderGpu(fbo.handle(), pixels)) {
            if (overlays_) {
                QOpenGLPaintDevice device(pixels);
                device.setDevicePixelRatio(dpr);
                QPainter painter(&device);
                paintOverlays(painter);
            }
            image = fbo.toImage();
        }
        surface_->doneCurrent();
        if (!image.isNull()) return image;
    }
    QImage image(pixels, QImage::Format_RGBA8888);
    image.setDevicePixelRatio(dpr);
    QPainter painter(&image);
    paintCpu(painter);
    return image;
}

void ViewportWidget::setGpuPolicy(GpuPolicy policy) {
    policy_ = policy;
    sceneChanged();
}

void ViewportWidget::setGpuLightingPolicy(GpuPolicy policy) {
    lightingPolicy_ = policy;
    gpuRequest_ = {};  // prepared for the other choice: prepare again
    sceneChanged();
}

bool ViewportWidget::lightingOnGpu() const {
    return lightingPolicy_ == GpuPolicy::Always ||
           (lightingPolicy_ == GpuPolicy::Auto && !gl_.software);
}

int ViewportWidget::gpuLightVolumeBuilds() const { return gpu_->lightVolumeBuilds(); }

void ViewportWidget::setViewScale(double scale) {
    scale = std::clamp(scale, 0.1, 1.0);
    if (scale == viewScale_) return;
    viewScale_ = scale;
    stateDirty_ = true;
    scheduleFrame();
}

void ViewportWidget::setOverlaysVisible(bool visible) {
    overlays_ = visible;
    repaint3d();
}

void ViewportWidget::setCropClipHandlesVisible(bool visible) {
    handlesVisible_ = visible;
    repaint3d();
}

bool ViewportWidget::interacting() const {
    return drag_ != Drag::None || wheeling_ || document_->interacting();
}

QSize ViewportWidget::fullFrameSize() const {
    const double dpr = devicePixelRatioF();
    const FrameSize px{int(std::lround(width() * dpr)), int(std::lround(height() * dpr))};
    const FrameSize f = ui::fullFrameSize(px, viewScale_);
    return {f.width, f.height};
}

QString ViewportWidget::cpuReasonText(CpuReason reason, Method method) const {
    switch (reason) {
        case CpuReason::SwitchedOff:
            return tr("the GPU renderer is switched off (--cpu)");
        case CpuReason::NoGpu:
            return gpuProblem_;
        case CpuReason::SoftwareGl:
            return tr("OpenGL is a software rasteriser (%1), slower than this renderer and it "
                      "would block the window; --gpu uses it anyway")
                .arg(gpuDescription_.section(QLatin1Char(','), 0, 0));
        case CpuReason::MethodCpuOnly:
            return tr("method '%1' is rendered on the CPU").arg(methodLabel(method));
        case CpuReason::None:
            break;
    }
    return {};
}

void ViewportWidget::setBackend(Backend backend, const QString& description) {
    if (backend == backend_ && description == rendererDescription_) return;
    if (backend != backend_) {
        // The GL surface covers the view only while the GPU draws; CPU frames are painted by
        // this widget with the raster engine.
        container_->setVisible(backend == Backend::Gpu);
        update();
    }
    backend_ = backend;
    rendererDescription_ = description;
    emit rendererChanged(description);
}

bool ViewportWidget::upToDate() const {
    if (stateDirty_ || settleTimer_.isActive() || interacting()) return false;
    if (backend_ == Backend::Gpu) {
        // The last frame drew the worker's last step of the latest request, complete.
        return !gpuPreview_ && lastFrame_.error.isEmpty() && !worker_->busy() &&
               gpuPrepared_.requestId == gpuRequest_.id && !gpuPrepared_.refining &&
               lastFrame_.preparedStep == gpuPrepared_.preparedStep && !lastFrame_.preview;
    }
    if (backend_ == Backend::Cpu) {
        return lastFrame_.requestId == lastRequestId_ && !lastFrame_.preview &&
               !lastFrame_.refining && !lastFrame_.cancelled && lastFrame_.error.isEmpty() &&
               !lastFrame_.image.isNull();
    }
    return false;
}

void ViewportWidget::sceneChanged() {
    stateDirty_ = true;
    scheduleFrame();
}

void ViewportWidget::scheduleFrame() {
    if (!isVisible() || !document_->hasVolume()) return;
    const Method method = document_->renderSettings().method;
    // A drag previews; so does a one-off edit (a preset, a typed value) when full frames are
    // slow, so that it shows within a fraction of a second and refines when the settle timer
    // fires (issue 18: a preset on the chest CT showed nothing for 10-15 s).
    const bool preview = interacting() || lastFullFrameMs_ > kEditPreviewAboveMs;
    const BackendChoice choice = chooseBackend(gl_, policy_, method);
    if (choice.backend == Backend::Gpu) {
        setBackend(Backend::Gpu, tr("GPU ray caster (%1)").arg(gpuDescription_));
        gpuPreview_ = preview;
        requestGpuPrepare(preview);
        repaint3d();
    } else {
        setBackend(Backend::Cpu,
                   tr("CPU reference ray caster: %1").arg(cpuReasonText(choice.reason, method)));
        requestCpuFrame(preview);
    }
    if (preview) settleTimer_.start();
}

void ViewportWidget::refine() {
    wheeling_ = false;
    const bool previewShown = backend_ == Backend::Gpu ? gpuPreview_ : lastRequestPreview_;
    if (!stateDirty_ && !previewShown) return;
    // Also when a drag is held still: refinement comes when the view is idle, not on release.
    stateDirty_ = true;
    if (backend_ == Backend::Gpu) {
        gpuPreview_ = false;
        requestGpuPrepare(false);
        repaint3d();
    } else {
        requestCpuFrame(false);
    }
}

bool ViewportWidget::onlyCameraMovedSinceFullFrame() const {
    return haveFullFrame_ && document_->lightingSerial() == fullLightingSerial_ &&
           document_->classificationSerial() == fullClassificationSerial_;
}

void ViewportWidget::rememberFullFrame() {
    fullLightingSerial_ = document_->lightingSerial();
    fullClassificationSerial_ = document_->classificationSerial();
    haveFullFrame_ = true;
}

void ViewportWidget::requestCpuFrame(bool preview) {
    const QSize full = fullFrameSize();
    RenderRequest r;
    r.id = nextRequestId_++;
    r.scene = document_->scene();
    r.tone = document_->toneMapping();
    r.autoExposureKnown = document_->exposureMeasured();
    r.preview = preview;
    if (preview) {
        r.settings = previewSettings(document_->renderSettings(), onlyCameraMovedSinceFullFrame());
        const FrameSize p = previewFrameSize({full.width(), full.height()}, previewScale_);
        r.width = p.width;
        r.height = p.height;
    } else {
        r.settings = document_->renderSettings();
        r.width = full.width();
        r.height = full.height();
        rememberFullFrame();
    }
    lastRequestId_ = r.id;
    lastRequestPreview_ = preview;
    if (!preview) stateDirty_ = false;
    worker_->request(std::move(r));
}

void ViewportWidget::requestGpuPrepare(bool preview) {
    GpuRequest g;
    g.volumeSerial = document_->volumeSerial();
    g.classificationSerial = document_->classificationSerial();
    g.lightingSerial = document_->lightingSerial();
    g.preview = preview;
    if (preview) {
        g.settings = previewSettings(document_->renderSettings(), onlyCameraMovedSinceFullFrame());
    } else {
        g.settings = document_->renderSettings();
        rememberFullFrame();
    }
    // A camera move needs nothing prepared: the GPU draws it from what it has.
    if (gpuRequest_.id != 0 && g.volumeSerial == gpuRequest_.volumeSerial &&
        g.classificationSerial == gpuRequest_.classificationSerial &&
        g.lightingSerial == gpuRequest_.lightingSerial && g.settings == gpuRequest_.settings) {
        gpuRequest_.preview = preview;
        return;
    }
    g.id = nextRequestId_++;
    gpuRequest_ = g;
    RenderRequest r;
    r.id = g.id;
    r.scene = document_->scene();
    r.settings = g.settings;
    r.preview = preview;
    r.prepareOnly = true;
    r.lightingOnGpu = lightingOnGpu();
    worker_->request(std::move(r));
}

QString ViewportWidget::workStage() const {
    return methodInfo(document_->renderSettings().method).needsFluence
               ? tr("solving the fluence")
               : tr("building the light volume");
}

quint64 ViewportWidget::latestRequestId() const {
    return backend_ == Backend::Gpu ? gpuRequest_.id : lastRequestId_;
}

void ViewportWidget::workerProgress(quint64, double fraction) {
    // The worker does one request's work at a time (an edit cancels what it makes stale; a
    // camera move waits for it): whichever it is, it is what the user waits for.
    emit workProgress(fraction);
}

void ViewportWidget::cancelWork() { worker_->cancelWork(); }

void ViewportWidget::workerCancelled(quint64 requestId) {
    // What is on screen stays, marked: nothing more comes until the next edit (the worker
    // dropped the requests queued behind the cancelled one).
    cancelledRequest_ = latestRequestId();
    if (lastFrame_.requestId != requestId) {  // an image of the state before the edit
        lastFrame_.lightVolumeDownsample = 0;
        lastFrame_.fluencePlan.clear();
    }
    lastFrame_.refining = false;
    lastFrame_.cancelled = true;
    emit workEnded(true);
    emit frameShown(lastFrame_);
}

void ViewportWidget::gpuPrepared(const RenderedFrame& frame) {
    if (frame.templatesUpdated) emit templatesUpdated(frame.templateUpdate, frame.classificationMs);
    if (frame.requestId == gpuRequest_.id) gpuPrepared_ = frame;
    if (!frame.refining) emit workEnded(false);
    if (!frame.error.isEmpty() && frame.requestId == gpuRequest_.id) {
        lastFrame_ = frame;
        emit frameShown(frame);
    }
    if (backend_ == Backend::Gpu) repaint3d();
}

void ViewportWidget::cpuFrameReady(const RenderedFrame& frame) {
    if (frame.templatesUpdated) emit templatesUpdated(frame.templateUpdate, frame.classificationMs);
    if (backend_ != Backend::Cpu) return;
    // The next preview's size, from what this one cost (full frames leave it alone).
    if (frame.preview && frame.error.isEmpty() && !frame.image.isNull()) {
        previewScale_ = adaptivePreviewScale(previewScale_, frame.renderMs);
    }
    if (!frame.preview && frame.error.isEmpty()) lastFullFrameMs_ = frame.renderMs;
    lastFrame_ = frame;
    if (!frame.image.isNull()) {
        cpuImage_ = frame.image;
        cpuTone_ = document_->toneMapping();
        cpuTone_.exposure = frame.exposure;
    }
    // A full frame's automatic exposure becomes the document's (it is mapped with it already).
    if (!frame.preview && frame.error.isEmpty()) document_->setMeasuredExposure(frame.exposure);
    repaint3d();
    // Path-tracing passes refine without light-volume work; previews build none.
    if (!frame.preview && (!frame.refining || frame.samplesPerPixel > 0)) emit workEnded(false);
    emit frameShown(frame);
}

void ViewportWidget::toneMappingChanged() {
    if (backend_ == Backend::Gpu) {
        repaint3d();
    } else if (document_->toneMapping() != cpuTone_) {
        sceneChanged();
    }
}

void ViewportWidget::initializeGl() {
    connect(surface_->context(), &QOpenGLContext::aboutToBeDestroyed, this,
            &ViewportWidget::releaseGl, Qt::DirectConnection);
}

void ViewportWidget::resizeGl(int, int) {
    stateDirty_ = true;
    scheduleFrame();
}

void ViewportWidget::resizeEvent(QResizeEvent*) {
    stateDirty_ = true;
    scheduleFrame();
}

void ViewportWidget::showEvent(QShowEvent*) {
    stateDirty_ = true;
    scheduleFrame();
}

bool ViewportWidget::renderGpu(unsigned framebuffer, QSize px) {
    try {
        gpu_->setLightingOnGpu(lightingOnGpu());
        gpu_->ensure();
        // What the worker prepared last, uploaded now unless it is preparing again (then the
        // frame shows what the GPU has, and the next preparedReady brings the rest).
        if (gpuPrepared_.preparedStep != 0 && gpuPrepared_.error.isEmpty() &&
            gpuPrepared_.preparedStep != gpu_->uploadedStep()) {
            gpu_->sync(*worker_, gpuPrepared_.requestId, gpuPrepared_.preparedStep,
                       gpuPrepared_.settings);
        }
        const RenderSettings& settings = gpu_->uploadedSettings();
        if (!gpu_->canRender(settings)) return false;  // the first preparation is on its way
        QElapsedTimer timer;
        timer.start();
        const Scene& scene = document_->scene();
        const bool preview = gpuPreview_ && gpuRequest_.preview;
        gpu_->render(scene.camera, px.width(), px.height(), settings, preview);
        gpu_->present(framebuffer, px.width(), px.height(), document_->toneMapping());
        QOpenGLFunctions* f = surface_->context()->functions();
        f->glFinish();  // so the frame time is the frame's, not its submission's
        // Hand Qt's painter a clean state.
        f->glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        f->glUseProgram(0);
        f->glViewport(0, 0, px.width(), px.height());
        RenderedFrame frame;
        frame.requestId = gpu_->uploadedRequest();
        frame.preview = preview;
        frame.method = settings.method;
        frame.settings = settings;
        frame.camera = scene.camera;
        frame.renderMs = double(timer.nsecsElapsed()) / 1e6;
        frame.size = QSize(gpu_->frameWidth(), gpu_->frameHeight());
        frame.preparedStep = gpu_->uploadedStep();
        const bool latest = frame.preparedStep == gpuPrepared_.preparedStep;
        frame.cancelled = frame.requestId == cancelledRequest_;
        frame.refining = (!latest || gpuPrepared_.refining) && !frame.cancelled;
        frame.lightVolumeDownsample = latest ? gpuPrepared_.lightVolumeDownsample : 0;
        frame.fluencePlan = latest ? gpuPrepared_.fluencePlan : QString();
        if (methodInfo(settings.method).needsLightVolume) {
            frame.gpuLighting = gpu_->lastLightVolumeBuild();
        }
        lastFrame_ = frame;
        if (!preview) lastFullFrameMs_ = frame.renderMs;
        if (!preview && frame.requestId == gpuRequest_.id) stateDirty_ = false;
        emit frameShown(frame);
        // A full frame's automatic exposure, steadied: a new value presents once more.
        if (!preview && document_->toneMapping().autoExposure) {
            const float current =
                document_->exposureMeasured() ? document_->toneMapping().exposure : 0.0f;
            const float next = steadyExposure(current, gpu_->measureExposure());
            if (next != document_->toneMapping().exposure || !document_->exposureMeasured()) {
                QMetaObject::invokeMethod(
                    this, [this, next] { document_->setMeasuredExposure(next); },
                    Qt::QueuedConnection);
            }
        }
        return true;
    } catch (const render::GpuError& e) {
        // The GPU cannot render this scene at all: CPU from now on, saying why.
        gpuProblem_ = QString::fromUtf8(e.what());
    } catch (const std::exception& e) {
        gpuProblem_ = tr("GPU renderer failed: %1").arg(QString::fromUtf8(e.what()));
    }
    gl_.usable = false;
    gpu_->release();
    // Fall back at once; the CPU frame arrives from the worker.
    QMetaObject::invokeMethod(this, &ViewportWidget::sceneChanged, Qt::QueuedConnection);
    return false;
}

void ViewportWidget::paintGl() {
    const double dpr = surface_->devicePixelRatio();
    const QSize px(int(std::lround(surface_->width() * dpr)),
                   int(std::lround(surface_->height() * dpr)));
    QOpenGLFunctions* f = surface_->context()->functions();
    if (backend_ != Backend::Gpu || !renderGpu(surface_->defaultFramebufferObject(), px)) {
        // Covered up by the CPU view in a moment; never show stale GPU pixels.
        const QColor bg = displayColor(document_->toneMapping().background);
        f->glClearColor(float(bg.redF()), float(bg.greenF()), float(bg.blueF()), 1.0f);
        f->glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    if (overlays_) {
        QPainter painter(surface_);
        paintOverlays(painter);
    }
}

void ViewportWidget::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    paintCpu(painter);
}

void ViewportWidget::paintCpu(QPainter& painter) {
    const QRect area(QPoint(0, 0), size());
    painter.fillRect(area, displayColor(document_->toneMapping().background));
    if (!cpuImage_.isNull()) {
        // Previews are a third of the size: smooth upscaling hides their pixels.
        painter.setRenderHint(QPainter::SmoothPixmapTransform,
                              cpuImage_.size() != area.size() * devicePixelRatioF());
        painter.drawImage(area, cpuImage_);
    }
    if (!lastFrame_.error.isEmpty() || !document_->hasVolume()) {
        painter.setPen(QColor(230, 230, 230));
        painter.drawText(area.adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                         document_->hasVolume() ? tr("Cannot render: %1").arg(lastFrame_.error)
                                                : tr("No volume loaded"));
    }
    if (overlays_) paintOverlays(painter);
}

void ViewportWidget::paintOverlays(QPainter& p) {
    if (!document_->hasVolume()) return;
    p.setRenderHint(QPainter::Antialiasing);
    const Scene& scene = document_->scene();
    const ViewProjection view(scene.camera, width(), height());
    const Clipping& clip = document_->renderSettings().clipping;
    glm::dvec3 lo, hi;
    scene.worldBounds(lo, hi);
    const CropClipInteractor interactor(lo, hi);
    if (clip.cropEnabled) {
        glm::dvec3 a, b;
        interactor.effectiveCrop(clip, a, b);
        p.setPen(QPen(QColor(255, 200, 60, 200), 1.2, Qt::DashLine));
        for (int e = 0; e < 12; ++e) {
            const int axis = e / 4, a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            glm::dvec3 p0, p1;
            p0[a1] = p1[a1] = (e & 1) ? b[a1] : a[a1];
            p0[a2] = p1[a2] = (e & 2) ? b[a2] : a[a2];
            p0[axis] = a[axis];
            p1[axis] = b[axis];
            QPointF q0, q1;
            if (view.toView(p0, q0) && view.toView(p1, q1)) p.drawLine(q0, q1);
        }
    }
    if (clip.planeEnabled) {
        const auto outline = interactor.planeOutline(clip);
        QPolygonF poly;
        for (const auto& w : outline) {
            QPointF q;
            if (view.toView(w, q)) poly << q;
        }
        if (poly.size() >= 3) {
            p.setPen(QPen(QColor(90, 200, 255, 220), 1.4));
            p.setBrush(QColor(90, 200, 255, 28));
            p.drawPolygon(poly);
            p.setBrush(Qt::NoBrush);
        }
    }
    if (handlesVisible_) {
        for (const auto& h : interactor.handles(clip, view)) {
            const bool plane = h.id == CropClipInteractor::kPlaneHandle;
            p.setPen(QPen(Qt::black, 1.0));
            p.setBrush(plane ? QColor(90, 200, 255) : QColor(255, 200, 60));
            p.drawEllipse(h.pixel, 5.5, 5.5);
        }
        p.setBrush(Qt::NoBrush);
    }
    // The 3D cursor: where the slice views' crosshairs meet, while the slices are shown.
    QPointF cursor;
    if (document_->sliceViews().layout != ViewLayout::ThreeD &&
        view.toView(sliceCursor(*document_), cursor)) {
        p.setPen(QPen(QColor(255, 220, 120, 230), 1.5));
        p.drawLine(cursor - QPointF(7, 0), cursor - QPointF(2, 0));
        p.drawLine(cursor + QPointF(2, 0), cursor + QPointF(7, 0));
        p.drawLine(cursor - QPointF(0, 7), cursor - QPointF(0, 2));
        p.drawLine(cursor + QPointF(0, 2), cursor + QPointF(0, 7));
    }
    if (scissorsShape_.size() >= 2) {
        p.setPen(QPen(QColor(255, 90, 90, 230), 1.6, Qt::DashLine));
        p.setBrush(QColor(255, 90, 90, 40));
        p.drawPolygon(scissorsShape_);
        p.setBrush(Qt::NoBrush);
    }
    const double side = std::clamp(0.18 * std::min(width(), height()), 56.0, 110.0);
    OrientationMarker::paint(p, QRectF(8, height() - side - 8, side, side), scene.camera);
}

void ViewportWidget::setScissorsMode(bool on) {
    scissorsMode_ = on;
    setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

void ViewportWidget::showStandardView(StandardView v) {
    document_->setCamera(CameraController::standardView(document_->scene().camera, v));
}

void ViewportWidget::resetView() {
    document_->setCamera(CameraController::reset(document_->scene()));
}

void ViewportWidget::setLightFromView(QPointF pos) {
    const double r = 0.5 * std::min(width(), height());
    const QPointF disk((pos.x() - 0.5 * width()) / r, -(pos.y() - 0.5 * height()) / r);
    Lighting lighting = document_->scene().lighting;
    if (lighting.lights.empty()) lighting.lights.push_back(defaultLight());
    Light& light = lighting.lights.front();
    light.type = LightType::Directional;
    light.direction = LightSphereMapping::worldDirection(
        document_->scene().camera, disk, QApplication::keyboardModifiers() & Qt::AltModifier);
    document_->setLighting(lighting, tr("Move light"), gestureSerial_);
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    if (drag_ != Drag::None || !document_->hasVolume()) return;
    const QPointF pos = event->position();
    const Qt::KeyboardModifiers mods = event->modifiers();
    const Clipping& clip = document_->renderSettings().clipping;
    glm::dvec3 lo, hi;
    document_->scene().worldBounds(lo, hi);
    const CropClipInteractor interactor(lo, hi);
    const ViewProjection view(document_->scene().camera, width(), height());
    const int handle = handlesVisible_ && event->button() == Qt::LeftButton
                           ? interactor.handleAt(clip, view, pos)
                           : -1;
    if (handle >= 0) {
        drag_ = Drag::Handle;
        dragHandle_ = handle;
        dragStartClipping_ = clip;
    } else if (event->button() == Qt::LeftButton && scissorsMode_) {
        drag_ = Drag::Scissors;
        scissorsShape_ = QPolygonF({pos});
    } else if (event->button() == Qt::LeftButton && (mods & Qt::ControlModifier)) {
        drag_ = Drag::Light;  // the light moves once the mouse does: a click picks
    } else if (event->button() == Qt::MiddleButton ||
               (event->button() == Qt::LeftButton && (mods & Qt::ShiftModifier))) {
        drag_ = Drag::Pan;
    } else if (event->button() == Qt::LeftButton) {
        drag_ = Drag::Orbit;
    } else if (event->button() == Qt::RightButton) {
        drag_ = Drag::Zoom;
    } else {
        return;
    }
    dragStart_ = dragLast_ = pos;
    dragMoved_ = false;
    gestureSerial_ = document_->beginGesture();
    event->accept();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    if (drag_ == Drag::None) return;
    const QPointF pos = event->position();
    const QPointF d = pos - dragLast_;
    const Camera& cam = document_->scene().camera;
    if ((pos - dragStart_).manhattanLength() > 3.0) dragMoved_ = true;
    switch (drag_) {
        case Drag::Orbit:
            document_->setCamera(CameraController::orbit(cam, d.x(), d.y()));
            break;
        case Drag::Pan:
            document_->setCamera(CameraController::pan(cam, d.x(), d.y(), height()));
            break;
        case Drag::Zoom:
            document_->setCamera(CameraController::zoom(cam, -d.y() / 40.0));
            break;
        case Drag::Light:
            if (dragMoved_) setLightFromView(pos);
            break;
        case Drag::Scissors:
            scissorsShape_ << pos;
            repaint3d();
            break;
        case Drag::Handle: {
            glm::dvec3 lo, hi;
            document_->scene().worldBounds(lo, hi);
            const CropClipInteractor interactor(lo, hi);
            const ViewProjection view(cam, width(), height());
            const Clipping next =
                interactor.drag(dragStartClipping_, view, dragHandle_, dragStart_, pos);
            document_->setClipping(next,
                                   dragHandle_ == CropClipInteractor::kPlaneHandle
                                       ? tr("Move clipping plane")
                                       : tr("Move crop box face"),
                                   gestureSerial_);
            break;
        }
        case Drag::None:
            break;
    }
    dragLast_ = pos;
    event->accept();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (drag_ == Drag::None) return;
    const Drag ended = drag_;
    drag_ = Drag::None;
    dragHandle_ = -1;
    document_->endGesture();
    event->accept();
    if (ended == Drag::Light && !dragMoved_) emit pickRequested(event->position());
    if (ended == Drag::Scissors) {
        const QPolygonF shape = scissorsShape_;
        scissorsShape_.clear();
        repaint3d();
        if (shape.size() >= 3) emit scissorsDrawn(shape);
    }
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    if (!document_->hasVolume()) return;
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0) return;
    // A wheel turn is a short interaction: previews while it turns, full quality once it stops.
    wheeling_ = true;
    document_->setCamera(CameraController::zoom(document_->scene().camera, notches));
    event->accept();
}

}  // namespace diaphane::ui
