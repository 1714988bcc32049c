#pragma once
// The GPU renderer behind the viewport and its lifetime: made on the viewport's context when the
// GPU first draws, fed from the render worker's prepared scene (uploads only, on the UI thread:
// the worker did the computing), freed with its context current when that context goes. Every
// call needs the viewport's context current.

#include <QString>
#include <QtGlobal>
#include <memory>

#include "core/Camera.h"
#include "core/Image.h"
#include "core/RenderSettings.h"
#include "render/ProgressiveRefinement.h"

namespace diaphane::render {
class GpuRayCaster;
}

namespace diaphane::ui {

class RenderWorker;

class GpuViewportRenderer {
public:
    explicit GpuViewportRenderer(double previewScale);
    /// Whether the GPU builds the light volume itself (render::GpuRayCasterOptions::
    /// lightingOnGpu); a change makes a new renderer on the next ensure() (which has the
    /// context current).
    void setLightingOnGpu(bool on);
    bool lightingOnGpu() const { return lightingOnGpu_; }
    /// Light volumes the GPU built so far, and what the last one took ("" before any).
    int lightVolumeBuilds() const;
    QString lastLightVolumeBuild() const;
    ~GpuViewportRenderer();

    /// Makes the GPU renderer when there is none. Throws GpuError when it cannot be made.
    void ensure();
    /// Uploads what the worker prepared in its step `preparedStep` (for request `requestId`,
    /// with `settings`), unless that is uploaded already; false when the worker is preparing
    /// right now (nothing was read).
    bool sync(RenderWorker& worker, quint64 requestId, quint64 preparedStep,
              const RenderSettings& settings);
    /// The request and the worker's step whose preparation is on the GPU (0: none).
    quint64 uploadedRequest() const { return uploadedRequest_; }
    quint64 uploadedStep() const { return uploadedStep_; }
    /// Whether what is on the GPU suffices to render these settings (the uploaded ones).
    bool canRender(const RenderSettings& settings) const;
    const RenderSettings& uploadedSettings() const { return uploadedSettings_; }

    /// Renders and presents into `framebuffer`; returns the size rendered.
    void render(const Camera& camera, int width, int height, const RenderSettings& settings,
                bool preview);
    void present(unsigned framebuffer, int width, int height, const ToneMapping& tone);
    int frameWidth() const;
    int frameHeight() const;
    /// The automatic exposure of the last frame (its linear radiance read back; core/
    /// AutoExposure.h), for full frames only: a read-back per preview would stall drags.
    float measureExposure() const;

    bool alive() const { return bool(gpu_); }
    /// Frees the GL objects (the context must be current).
    void release();

private:
    double previewScale_;
    bool lightingOnGpu_ = false;
    std::unique_ptr<render::GpuRayCaster> gpu_;
    quint64 uploadedRequest_ = 0;
    quint64 uploadedStep_ = 0;
    RenderSettings uploadedSettings_;
};

}  // namespace diaphane::ui
