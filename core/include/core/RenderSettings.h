#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace diaphane {

/// What a renderer estimates for S in L = ambient + light radiance x S (METHOD.md §7).
enum class Method {
    Unlit,      ///< S = 1
    Phong,      ///< gradient Blinn-Phong
    Shadow,     ///< transmittance to the light along a shadow ray: exact single scattering
    Templates,  ///< scatterer templates per sample (METHOD.md §4-§5)
    PathTrace,  ///< Monte Carlo reference (METHOD.md §7); not a ray-casting method
};

std::string_view methodName(Method m);
std::optional<Method> methodFromName(std::string_view name);

/// Shared constants of the CPU and GPU ray casters.
namespace raycast {
/// A ray stops when its transmittance falls below this (early ray termination).
inline constexpr float kTerminationTransmittance = 1e-3f;
/// Blinn-Phong: diffuse and specular weights and exponent.
inline constexpr float kPhongDiffuse = 1.0f;
inline constexpr float kPhongSpecular = 0.25f;
inline constexpr float kPhongShininess = 32.0f;
/// Gradients (scalar units per mm) below kGradientLow give S = 1, above kGradientHigh full
/// Phong; in between the two blend, so homogeneous interiors do not shade by noise.
inline constexpr float kGradientLow = 2.0f;
inline constexpr float kGradientHigh = 20.0f;
}  // namespace raycast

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
};

}  // namespace diaphane
