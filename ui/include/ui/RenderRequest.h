#pragma once
// One frame the viewport asks the render worker for: a copy of everything the frame depends on.
// The worker's PreparedScene finds out by itself what changed since the last request.

#include <QtGlobal>

#include "core/Image.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"

namespace diaphane::ui {

struct RenderRequest {
    quint64 id = 0;  ///< increasing per request
    Scene scene;     ///< volume (shared), classification, lighting, camera
    RenderSettings settings;
    ToneMapping tone;
    /// tone.exposure is an automatic exposure already measured on this scene (else a full
    /// frame takes its own outright).
    bool autoExposureKnown = false;
    int width = 0;  ///< pixels to render (a preview is smaller than the view)
    int height = 0;
    bool preview = false;
    /// Prepare the scene only (the GPU renders it): no CPU frame.
    bool prepareOnly = false;
    /// The GPU builds the light volume itself (render::GpuRayCasterOptions::lightingOnGpu): a
    /// method with a light volume is prepared for its templates only.
    bool lightingOnGpu = false;
};

}  // namespace diaphane::ui
