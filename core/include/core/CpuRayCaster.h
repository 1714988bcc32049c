#pragma once
// The CPU reference ray caster: front-to-back compositing with opacity correction, early ray
// termination and empty-space skipping (METHOD.md §7), multithreaded over tiles. The image does
// not depend on the thread count.

#include <atomic>
#include <cstdint>
#include <memory>

#include "core/BlockGrid.h"
#include "core/Camera.h"
#include "core/Classification.h"
#include "core/Image.h"
#include "core/Light.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"
#include "core/TemplateEstimator.h"
#include "core/TemplateLibrary.h"
#include "core/VolumeSampler.h"

namespace diaphane {

struct RayCastStats {
    std::uint64_t samples = 0;        ///< samples classified
    std::uint64_t skippedBlocks = 0;  ///< empty blocks jumped over
    TemplateStats templates;          ///< photons read (method templates)
};

class CpuRayCaster {
public:
    /// Prepares the volume for sampling (once) and the scene's classification and lighting.
    explicit CpuRayCaster(const Scene& scene);

    /// Rebuilds the classification table and block visibility and brings the templates up to
    /// date (only changed materials regenerate); the volume is not touched.
    void setClassification(const TransferFunction& tf, const std::vector<Material>& materials);
    const TemplateLibrary& templateLibrary() const { return templates_; }
    /// What the last setClassification did to the templates.
    const TemplateLibrary::UpdateStats& lastTemplateUpdate() const { return templateUpdate_; }
    const Histogram& histogram() const { return histogram_; }
    void setLighting(const Lighting& lighting) { lighting_ = lighting; }

    /// Renders; thread-safe (const). stats, when given, receives counts of this render.
    Image render(const Camera& camera, int width, int height, const RenderSettings& settings,
                 RayCastStats* stats = nullptr) const;

    const Classification& classification() const { return classification_; }
    const VolumeSampler& sampler() const { return sampler_; }
    const Volume& volume() const { return *volume_; }

    /// Transmittance from a world point toward a light, ray-marched with step ds (mm): the
    /// `shadow` method's S. Exposed for tests against Beer-Lambert.
    float transmittanceToLight(glm::dvec3 world, const Light& light, double dsMm) const;

private:
    struct RayResult {
        glm::vec4 rgba;
        RayCastStats stats;
    };
    RayResult castRay(const Ray& worldRay, float jitter, const RenderSettings& s,
                      const TemplateEstimator* templates) const;
    /// Radiance scattered toward the eye per unit albedo-weighted opacity: albedo x ambient plus,
    /// per light, radiance x S x albedo (or the template estimate, which colours by itself).
    glm::vec3 shade(Method method, glm::vec3 voxel, glm::dvec3 world, glm::dvec3 toEye,
                    glm::vec3 albedo, int material, double rayT, const RenderSettings& s,
                    const TemplateEstimator* templates, TemplateStats& stats) const;
    float phong(glm::vec3 voxel, glm::dvec3 toLight, glm::dvec3 toEye) const;
    /// Ray [tNear, tFar] (mm along the normalized world ray) inside the voxel box.
    bool clip(glm::dvec3 originVoxel, glm::dvec3 dirVoxel, double& tNear, double& tFar) const;

    std::shared_ptr<const Volume> volume_;
    VolumeSampler sampler_;
    BlockGrid blocks_;
    std::vector<std::uint8_t> blockVisible_;
    Classification classification_;
    Histogram histogram_;
    TemplateLibrary templates_;
    TemplateLibrary::UpdateStats templateUpdate_;
    Lighting lighting_;
    double referenceStep_ = 1.0;
    glm::dmat4 voxelFromWorld_{1.0};
    glm::dmat3 worldFromVoxelLinear_{1.0};
};

}  // namespace diaphane
