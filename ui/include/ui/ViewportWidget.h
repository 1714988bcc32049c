#pragma once
// The 3D view: events and painting. What it decides (which renderer draws and why, preview or
// full frame, which method stands in while dragging, frame sizes) is ViewportPolicy's; the
// render worker (RenderWorker) prepares every frame's scene (templates, classification, light
// volume) off the UI thread and renders the CPU backend's frames; the GPU backend
// (GpuViewportRenderer, on an OpenGL 4.5 context of a native ViewportWindow, see there why not
// a QOpenGLWidget) uploads what the worker prepared and draws on the UI thread. No 4.5 context,
// a method the GPU does not render, or a GPU error fall back to the CPU, and
// rendererDescription() says which one is drawing and why. What a 4.5 context offers is probed
// once at construction, on an offscreen surface.
//
// Mouse: left drag orbits, Shift+left or middle pans, right drag or the wheel zooms,
// Ctrl+left drag sets the light direction (the view as a sphere), a Ctrl+left click without a
// drag asks to pick the surface under it (pickRequested), in scissors mode a left drag draws a
// closed shape (scissorsDrawn) to cut away what lies behind it, and when the crop/clip handles
// are shown a press on a handle drags that face or the plane. While anything is dragged the
// renderer makes previews; after kSettleMs without changes it renders full quality.
//
// GL lifetime: the GPU renderer's objects are freed on QOpenGLContext::aboutToBeDestroyed with
// the context current (makeCurrent / reset / doneCurrent), as Qt's hellogl2 does, and in the
// destructor while the window still exists.

#include <QElapsedTimer>
#include <QImage>
#include <QPolygonF>
#include <QTimer>
#include <QWidget>
#include <cstdint>
#include <memory>

#include "core/Image.h"
#include "ui/CropClipInteractor.h"
#include "ui/RenderedFrame.h"
#include "ui/StandardView.h"
#include "ui/ViewportPolicy.h"

namespace diaphane::ui {

class GpuViewportRenderer;
class RenderWorker;
class SceneDocument;
class ViewportWindow;

class ViewportWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int kSettleMs = 150;
    /// Preview frames start at this fraction of the full resolution along each axis, then
    /// follow adaptivePreviewScale() so that dragging holds about 15 frames per second.
    static constexpr double kPreviewScale = 1.0 / 3.0;
    /// An edit made while full frames take longer than this shows a preview first.
    static constexpr double kEditPreviewAboveMs = 250.0;

    using Backend = ui::Backend;
    using GpuPolicy = ui::GpuPolicy;

    explicit ViewportWidget(SceneDocument* document, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    void setGpuPolicy(GpuPolicy policy);
    /// Where the GPU backend's light volume is built: Auto on the GPU unless the context is a
    /// software rasteriser (there the CPU is faster), Always on the GPU, Never (the CPU's,
    /// uploaded).
    void setGpuLightingPolicy(GpuPolicy policy);
    /// Whether GPU frames of methods with a light volume build it on the GPU now.
    bool lightingOnGpu() const;
    /// Light volumes the GPU renderer built so far (lightingOnGpu).
    int gpuLightVolumeBuilds() const;
    /// Whether the probed context is a software rasteriser (llvmpipe, softpipe, SwiftShader).
    bool softwareGl() const { return gl_.software; }
    /// The full-quality frame's resolution as a fraction of the device pixels per axis
    /// (1, the default: sharp).
    void setViewScale(double scale);
    double viewScale() const { return viewScale_; }
    /// The scale of the next CPU preview (adapted to the last preview's time).
    double previewScale() const { return previewScale_; }
    /// Orientation marker, crop box and plane outlines (tests compare images without them).
    void setOverlaysVisible(bool visible);
    void setCropClipHandlesVisible(bool visible);
    bool cropClipHandlesVisible() const { return handlesVisible_; }
    /// Scissors mode: a left drag draws the shape of a cut instead of orbiting.
    void setScissorsMode(bool on);
    bool scissorsMode() const { return scissorsMode_; }

    Backend backend() const { return backend_; }
    /// "GPU ray caster (llvmpipe ..., 4.5)" or "CPU reference ray caster: <why>".
    QString rendererDescription() const { return rendererDescription_; }
    /// Whether the image on screen is a full-quality frame of the document as it is now.
    bool upToDate() const;
    /// The last frame shown (for the CPU backend the worker's frame; for the GPU one its image
    /// size, timing and method).
    const RenderedFrame& lastFrame() const { return lastFrame_; }
    /// Full-quality frame size for the current widget size.
    QSize fullFrameSize() const;
    /// What the view shows now, painted into an image by the same code that paints the screen
    /// (overlays included when shown).
    QImage grabFramebuffer();
    /// The native surface (tests send mouse events to it, as the window system does).
    ViewportWindow* surface() const { return surface_; }
    /// What the long work of the latest request is called ("building the light volume",
    /// "solving the fluence": the CLI's words on stderr).
    QString workStage() const;

signals:
    void rendererChanged(const QString& description);
    /// After each frame: "84 ms, 240 x 180, preview".
    void frameShown(const diaphane::ui::RenderedFrame& frame);
    void templatesUpdated(const diaphane::TemplateLibrary::UpdateStats& stats, double ms);
    /// A Ctrl+left click (no drag) at pos, widget pixels.
    void pickRequested(QPointF pos);
    /// A closed shape drawn in scissors mode, widget pixels, at least three points.
    void scissorsDrawn(const QPolygonF& shape);
    /// Light-volume or fluence progress of the worker, 0 to 1 (workStage() says which).
    void workProgress(double fraction);
    /// The long work ended: a full frame with nothing more to come, or cancelled by
    /// cancelWork().
    void workEnded(bool cancelled);

public slots:
    void showStandardView(diaphane::ui::StandardView view);
    void resetView();
    /// Stops the light-volume or fluence work in progress: the view keeps what it shows
    /// (lastFrame().cancelled), and the next edit starts the work again.
    void cancelWork();

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    friend class ViewportWindow;
    void initializeGl();
    void paintGl();
    void resizeGl(int w, int h);
    void repaint3d();
    void probeGl();
    /// A CPU frame, error text or placeholder, then the overlays.
    void paintCpu(QPainter& painter);

    enum class Drag { None, Orbit, Pan, Zoom, Light, Handle, Scissors };

    void sceneChanged();
    /// The exposure or curve changed: the GPU presents again, the CPU maps a new frame.
    void toneMappingChanged();
    void scheduleFrame();
    void refine();
    void requestCpuFrame(bool preview);
    /// Light and materials as in the last full-quality frame: only the camera moved since.
    bool onlyCameraMovedSinceFullFrame() const;
    void rememberFullFrame();
    void cpuFrameReady(const RenderedFrame& frame);
    void gpuPrepared(const RenderedFrame& frame);
    /// The id of the latest request to the worker (CPU frame or GPU preparation).
    quint64 latestRequestId() const;
    void workerProgress(quint64 requestId, double fraction);
    void workerCancelled(quint64 requestId);
    /// The render worker prepares the scene of the GPU's next frame (a preview or full).
    void requestGpuPrepare(bool preview);
    QString cpuReasonText(CpuReason reason, Method method) const;
    void setBackend(Backend backend, const QString& description);
    /// Renders a GPU frame and presents it into `framebuffer` (pixels); false, with the GPU
    /// marked unusable and the reason kept, on failure.
    bool renderGpu(unsigned framebuffer, QSize pixels);
    void paintOverlays(QPainter& painter);
    void releaseGl();
    void setLightFromView(QPointF pos);
    bool interacting() const;

    SceneDocument* document_;
    ViewportWindow* surface_;
    QWidget* container_;
    std::unique_ptr<RenderWorker> worker_;
    std::unique_ptr<GpuViewportRenderer> gpu_;
    GlCapabilities gl_;  // what the probe found (usable turns false when the GPU fails)
    QString gpuProblem_;
    QString gpuDescription_;
    GpuPolicy policy_ = GpuPolicy::Auto;
    GpuPolicy lightingPolicy_ = GpuPolicy::Auto;
    double viewScale_ = 1.0;
    double previewScale_ = kPreviewScale;
    double lastFullFrameMs_ = 0.0;  ///< render time of the last full-quality frame
    bool overlays_ = true;
    bool handlesVisible_ = false;
    bool scissorsMode_ = false;
    QPolygonF scissorsShape_;  // the shape being drawn
    bool dragMoved_ = false;

    Backend backend_ = Backend::None;
    QString rendererDescription_;

    // GPU frames: the latest prepare request, what the worker last prepared, and whether the
    // next frame is a preview.
    struct GpuRequest {
        quint64 id = 0;
        quint64 volumeSerial = 0, classificationSerial = 0, lightingSerial = 0;
        RenderSettings settings;
        bool preview = false;
    };
    GpuRequest gpuRequest_;
    RenderedFrame gpuPrepared_;  // the worker's last preparedReady (no image)
    bool gpuPreview_ = false;
    quint64 cancelledRequest_ = 0;  ///< the request whose work the user cancelled last

    // CPU frames: the latest request and the frame on screen.
    quint64 nextRequestId_ = 1;
    quint64 lastRequestId_ = 0;
    bool lastRequestPreview_ = false;
    /// The tone mapping the CPU image on screen was made with (its exposure the frame's).
    ToneMapping cpuTone_;
    // The light and classification of the last full-quality frame: previews of camera moves
    // under them read templates-cached's light volume, built once, instead of per-sample
    // templates (issue 10: a camera move never recomputes lighting).
    std::uint64_t fullLightingSerial_ = 0;
    std::uint64_t fullClassificationSerial_ = 0;
    bool haveFullFrame_ = false;
    QImage cpuImage_;
    RenderedFrame lastFrame_;
    bool stateDirty_ = true;  // the document changed since the last full frame was requested

    QTimer settleTimer_;
    Drag drag_ = Drag::None;
    bool wheeling_ = false;
    QPointF dragLast_;
    QPointF dragStart_;
    int dragHandle_ = -1;
    quint64 gestureSerial_ = 0;
    Clipping dragStartClipping_;
};

}  // namespace diaphane::ui
