#include "ui/GpuViewportRenderer.h"

#include "core/AutoExposure.h"
#include "core/PreparedScene.h"
#include "render/GpuRayCaster.h"
#include "ui/RenderWorker.h"

namespace diaphane::ui {

GpuViewportRenderer::GpuViewportRenderer(double previewScale) : previewScale_(previewScale) {}

GpuViewportRenderer::~GpuViewportRenderer() = default;

void GpuViewportRenderer::ensure() {
    // A renderer made with the other lighting choice goes (the context is current here).
    if (gpu_ && gpu_->options().lightingOnGpu != lightingOnGpu_) release();
    if (gpu_) return;
    render::GpuRayCasterOptions options;
    options.previewScale = float(previewScale_);
    options.lightingOnGpu = lightingOnGpu_;
    gpu_ = std::make_unique<render::GpuRayCaster>(options);
    gpu_->setTimedLighting(true);
    uploadedRequest_ = 0;
    uploadedStep_ = 0;
}

void GpuViewportRenderer::setLightingOnGpu(bool on) { lightingOnGpu_ = on; }

int GpuViewportRenderer::lightVolumeBuilds() const { return gpu_ ? gpu_->lightVolumeBuilds() : 0; }

QString GpuViewportRenderer::lastLightVolumeBuild() const {
    if (!gpu_ || gpu_->lightVolumeBuilds() == 0) return {};
    const render::GpuLightVolumeBuildStats& s = gpu_->lastLightVolumeBuild();
    return QStringLiteral("light volume built on the GPU: sweep %1 ms, estimate %2 ms")
        .arg(s.sweepMilliseconds, 0, 'f', 1)
        .arg(s.estimateMilliseconds, 0, 'f', 1);
}

bool GpuViewportRenderer::sync(RenderWorker& worker, quint64 requestId, quint64 preparedStep,
                               const RenderSettings& settings) {
    ensure();
    if (preparedStep == uploadedStep_) return true;
    const PreparedScene* prepared = worker.lockForUpload();
    if (!prepared) return false;
    try {
        if (!prepared->empty()) gpu_->upload(*prepared, settings);
    } catch (...) {
        worker.unlockAfterUpload(preparedStep);
        throw;
    }
    worker.unlockAfterUpload(preparedStep);
    uploadedRequest_ = requestId;
    uploadedStep_ = preparedStep;
    uploadedSettings_ = settings;
    return true;
}

bool GpuViewportRenderer::canRender(const RenderSettings& settings) const {
    return gpu_ && uploadedRequest_ != 0 && gpu_->canRender(settings);
}

void GpuViewportRenderer::render(const Camera& camera, int width, int height,
                                 const RenderSettings& settings, bool preview) {
    gpu_->render(camera, width, height, settings,
                 preview ? render::RenderQuality::Preview : render::RenderQuality::Full);
}

void GpuViewportRenderer::present(unsigned framebuffer, int width, int height,
                                  const ToneMapping& tone) {
    gpu_->present(framebuffer, 0, 0, width, height, tone);
}

int GpuViewportRenderer::frameWidth() const { return gpu_ ? gpu_->frameWidth() : 0; }

int GpuViewportRenderer::frameHeight() const { return gpu_ ? gpu_->frameHeight() : 0; }

float GpuViewportRenderer::measureExposure() const {
    return gpu_ ? autoExposure(gpu_->readImage()) : 1.0f;
}

void GpuViewportRenderer::release() {
    gpu_.reset();
    uploadedRequest_ = 0;
    uploadedStep_ = 0;
}

}  // namespace diaphane::ui
