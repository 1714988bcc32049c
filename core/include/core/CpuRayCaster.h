#pragma once
// The CPU reference ray caster: front-to-back compositing with opacity correction, early ray
// termination and empty-space skipping (METHOD.md §7), multithreaded over tiles. The image does
// not depend on the thread count. It renders from a PreparedScene and holds nothing of its own,
// or from a StreamedFrame (a volume larger than memory, StreamedVolume) through the same ray loop.

#include <cstdint>

#include "core/Camera.h"
#include "core/Image.h"
#include "core/Light.h"
#include "core/PreparedScene.h"
#include "core/RenderSettings.h"
#include "core/StreamedFrame.h"
#include "core/TemplateEstimator.h"

namespace diaphane {

struct RayCastStats {
    std::uint64_t samples = 0;        ///< samples classified
    std::uint64_t skippedBlocks = 0;  ///< empty blocks jumped over
    TemplateStats templates;          ///< photons read (method templates)
};

class CpuRayCaster {
public:
    /// Renders from `prepared`, which must outlive the caster and be prepared for the settings
    /// of each render() (PreparedScene::prepare).
    explicit CpuRayCaster(const PreparedScene& prepared) : p_(&prepared) {}
    /// Renders a streamed volume's frame (methods unlit and phong), which must outlive the caster.
    explicit CpuRayCaster(const StreamedFrame& frame) : streamed_(&frame) {}

    /// Renders; thread-safe (const). stats, when given, receives counts of this render. Throws
    /// Error for a method the ray caster does not render (pathtrace).
    Image render(const Camera& camera, int width, int height, const RenderSettings& settings,
                 RayCastStats* stats = nullptr) const;

    /// Transmittance from a world point toward a light, ray-marched with step ds (mm): the
    /// `shadow` method's S. Exposed for tests against Beer-Lambert.
    float transmittanceToLight(glm::dvec3 world, const Light& light, double dsMm) const;

private:
    struct RayResult {
        glm::vec4 rgba;
        RayCastStats stats;
    };
    /// What every ray of one render() reads, gathered once per frame (CpuRayCaster.cpp).
    struct Frame;
    RayResult castRay(const Ray& worldRay, float jitter, const Frame& frame) const;
    /// The volume a ray reads: the prepared scene's sampler, or a streamed frame's.
    template <typename Sampler>
    struct View;
    template <typename Sampler>
    Image renderView(const View<Sampler>& view, Frame& frame, const Camera& camera, int width,
                     int height, RayCastStats* stats) const;
    template <typename Sampler>
    RayResult castRay(const Ray& worldRay, float jitter, const Frame& frame,
                      const View<Sampler>& view) const;
    /// Methods mip and minip (IntensityProjection.h).
    RayResult castProjectionRay(const Ray& worldRay, float jitter, const RenderSettings& s) const;
    /// Radiance scattered toward the eye per unit albedo-weighted opacity: albedo x ambient plus,
    /// per light, radiance x S x albedo (or the template estimate, which colours by itself).
    template <typename Sampler>
    glm::vec3 shade(const Frame& frame, const View<Sampler>& view, glm::vec3 voxel,
                    glm::dvec3 world, glm::vec3 toEye, glm::vec3 albedo, int material, double rayT,
                    TemplateStats& stats) const;
    template <typename Sampler>
    float phong(const Frame& frame, const View<Sampler>& view, glm::vec3 voxel, glm::vec3 toLight,
                glm::vec3 toEye) const;
    /// The shading gradient at a sample in world space (scalar units per mm): the prepared
    /// gradient volume where there is one (phong on scalar data in memory), else from samples.
    template <typename Sampler>
    glm::vec3 worldGradient(const Frame& frame, const View<Sampler>& view, glm::vec3 voxel) const;

    const PreparedScene* p_ = nullptr;
    const StreamedFrame* streamed_ = nullptr;
};

}  // namespace diaphane
