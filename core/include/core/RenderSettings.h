#pragma once

#include <algorithm>
#include <cmath>

#include "core/Clipping.h"
#include "core/FluenceSettings.h"
#include "core/Methods.h"
#include "core/SharedConstants.h"

namespace diaphane {

/// The ray casters' constants that the shaders share (core/SharedConstants.h).
namespace raycast {
using shared::kGradientHigh;
using shared::kGradientLow;
using shared::kPhongDiffuse;
using shared::kPhongShininess;
using shared::kPhongSpecular;
using shared::kShadowMaxOpticalDepth;
using shared::kTerminationTransmittance;
/// Method fluence: the parts a ray segment of this optical depth is split into, each sampled
/// at its own midpoint (kFluenceSegmentOpticalDepth at most, kFluenceMaxParts parts).
inline int fluenceParts(double opticalDepth) {
    const double parts = std::ceil(opticalDepth / double(shared::kFluenceSegmentOpticalDepth));
    return parts > 1.0 ? int(std::min(parts, double(shared::kFluenceMaxParts))) : 1;
}
}  // namespace raycast

/// Shared constants of the CPU and GPU template estimators (METHOD.md §4).
namespace templates {
/// Thin-part test: occluders are looked for out to this multiple of each photon's distance.
inline constexpr float kThinPartMultiple = 4.0f;
/// Early photon termination: stop at the first photon whose energy x ray transmittance is below.
inline constexpr float kEarlyPhotonThreshold = 0.02f;
/// A template reaches at most this many reference steps from its sample (lambda -> infinity).
inline constexpr float kMaxReachSteps = 16.0f;
using shared::kChoiceCellsPerVoxel;
using shared::kRotations;
using shared::kTemplateMaxOpticalDepth;
/// Templates blended per sample.
inline constexpr int kTemplatesPerSample = 2;
}  // namespace templates

/// The light volume of method templates-cached.
struct LightVolumeOptions {
    int downsample = 1;  ///< 1, 2 or 4 voxels per cell along each axis
    /// Photons weighted by a transmittance-to-light grid instead of the local thin-part test;
    /// the benchmark measures it closer to the path-traced reference, so it is the default.
    bool globalShadow = true;
    int templatesPerCell = 2;  ///< templates blended per cell (paid once, not per frame)
    bool operator==(const LightVolumeOptions&) const = default;
};

struct RenderSettings {
    Method method = Method::Phong;
    /// Ray step as a fraction of the reference step (the smallest voxel spacing).
    double stepFactor = 0.5;
    /// Offsets each ray's first sample by a per-pixel hash (no wood-grain artefacts).
    bool jitter = true;
    bool emptySpaceSkipping = true;
    bool earlyRayTermination = true;
    /// Worker threads, 0 = all cores. Does not change the image.
    int threads = 0;
    /// Shadow rays: step as a fraction of the reference step.
    double shadowStepFactor = 1.0;
    /// Templates: multiple of the photon distance the thin-part test reaches (1 = off).
    float thinPartMultiple = templates::kThinPartMultiple;
    /// Templates: early photon termination threshold (0 = read every photon).
    float earlyPhotonThreshold = templates::kEarlyPhotonThreshold;
    /// Templates: how many of the material's templates each sample blends.
    int templatesPerSample = templates::kTemplatesPerSample;
    /// Templates: read the 32-bit packed photons instead of floats.
    bool packedTemplates = false;
    /// Templates: move and reweight photons that lie in another material (METHOD.md §5).
    bool templateBoundaries = true;
    /// Templates: scale the estimate by the half-space multiple-scattering gain <H>^2 of the
    /// sample's albedo (off: the estimate is a visibility average, like single scattering).
    bool multipleScattering = true;
    /// templates-cached: resolution and global shadowing of the light volume.
    LightVolumeOptions lightVolume;
    /// fluence: the solved light's grid and its coarse first level.
    FluenceSettings fluence;
    /// Crop box and clipping plane applied to the primary rays.
    Clipping clipping;
    bool operator==(const RenderSettings&) const = default;
};

}  // namespace diaphane
