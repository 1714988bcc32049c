#pragma once
// The 3D view. It renders with the GPU ray caster (render/) on an OpenGL 4.5 context of its own
// (a native ViewportWindow, see there why not a QOpenGLWidget) when it can, and otherwise shows
// the CPU reference's frames, rendered on a worker thread (CpuRenderService) and painted here
// with the raster engine: methods the GPU does not render (templates), no 4.5 context, or a GPU
// error all fall back to the CPU, and rendererDescription() says which one is drawing and why.
// What a 4.5 context offers is probed once at construction, on an offscreen surface. A software
// rasteriser (Mesa's llvmpipe) counts as no GPU unless the policy says Always: its "GPU" frames
// would be computed on the UI thread, slower than the CPU reference computes them on a worker.
//
// Mouse: left drag orbits, Shift+left or middle pans, right drag or the wheel zooms,
// Ctrl+left sets the light direction (the view as a sphere), and when the crop/clip handles
// are shown a press on a handle drags that face or the plane. While anything is dragged the
// renderer makes previews; after kSettleMs without changes it renders full quality.
//
// GL lifetime: the GPU renderer's objects are freed on QOpenGLContext::aboutToBeDestroyed with
// the context current (makeCurrent / reset / doneCurrent), as Qt's hellogl2 does, and in the
// destructor while the window still exists.

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>
#include <cstdint>
#include <memory>

#include "ui/CropClipInteractor.h"
#include "ui/RenderedFrame.h"
#include "ui/StandardView.h"

namespace diaphane::render {
class GpuRayCaster;
}

namespace diaphane::ui {

class CpuRenderService;
class SceneDocument;
class ViewportWindow;

class ViewportWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int kSettleMs = 150;
    /// Preview frames: this fraction of the full resolution along each axis.
    static constexpr double kPreviewScale = 1.0 / 3.0;
    /// The light volume's resolution (per axis) for previews of camera moves with templates.
    static constexpr int kPreviewLightVolumeDownsample = 4;

    enum class Backend { None, Gpu, Cpu };
    /// Auto: the GPU renderer on a hardware OpenGL 4.5 context; Always: also on a software
    /// rasteriser (--gpu); Never: the CPU reference only (--cpu).
    enum class GpuPolicy { Auto, Always, Never };

    explicit ViewportWidget(SceneDocument* document, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    void setGpuPolicy(GpuPolicy policy);
    /// Whether the probed context is a software rasteriser (llvmpipe, softpipe, SwiftShader).
    bool softwareGl() const { return softwareGl_; }
    /// The most pixels a full-quality CPU frame has; larger views are upscaled.
    void setCpuPixelBudget(int pixels);
    /// Orientation marker, crop box and plane outlines (tests compare images without them).
    void setOverlaysVisible(bool visible);
    void setCropClipHandlesVisible(bool visible);
    bool cropClipHandlesVisible() const { return handlesVisible_; }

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

signals:
    void rendererChanged(const QString& description);
    /// After each frame: "84 ms, 240 x 180, preview".
    void frameShown(const diaphane::ui::RenderedFrame& frame);
    void templatesUpdated(const diaphane::TemplateLibrary::UpdateStats& stats, double ms);

public slots:
    void showStandardView(diaphane::ui::StandardView view);
    void resetView();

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

    enum class Drag { None, Orbit, Pan, Zoom, Light, Handle };

    void sceneChanged();
    void scheduleFrame();
    void refine();
    void requestCpuFrame(bool preview);
    /// Light and materials as in the last full-quality frame: only the camera moved since.
    bool onlyCameraMovedSinceFullFrame() const;
    void rememberFullFrame();
    void cpuFrameReady(const RenderedFrame& frame);
    bool useGpuFor(Method method) const;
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
    std::unique_ptr<CpuRenderService> cpu_;
    std::unique_ptr<render::GpuRayCaster> gpu_;
    bool gpuUsable_ = false;  // a 4.5 context and a working GPU renderer
    QString gpuProblem_;
    QString gpuDescription_;
    GpuPolicy policy_ = GpuPolicy::Auto;
    bool softwareGl_ = false;
    int cpuPixelBudget_ = 420 * 320;
    bool overlays_ = true;
    bool handlesVisible_ = false;

    Backend backend_ = Backend::None;
    QString rendererDescription_;

    // What the GPU renderer is up to date with.
    quint64 gpuVolumeSerial_ = 0;
    quint64 gpuClassificationSerial_ = 0;
    quint64 gpuLightingSerial_ = 0;
    bool gpuPreview_ = false;

    // CPU frames: the latest request and the frame on screen.
    quint64 nextRequestId_ = 1;
    quint64 lastRequestId_ = 0;
    bool lastRequestPreview_ = false;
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
