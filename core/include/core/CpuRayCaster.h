#pragma once
// The CPU reference ray caster: front-to-back compositing with opacity correction, early ray
// termination and empty-space skipping (METHOD.md §7), multithreaded over tiles. The image does
// not depend on the thread count.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>

#include "core/BlockGrid.h"
#include "core/Camera.h"
#include "core/Classification.h"
#include "core/Image.h"
#include "core/Light.h"
#include "core/LightVolume.h"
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
    /// A change of lights invalidates the light volume (templates-cached).
    void setLighting(const Lighting& lighting);

    /// templates-cached: brings the light volume up to date for these settings and returns what
    /// that took (nothing when it was current). A camera move never needs it; a light change
    /// rebuilds; a classification edit re-evaluates only the cells it reaches. render() calls it.
    LightVolumeStats updateLightVolume(const RenderSettings& settings) const;
    /// Progressive refinement after a light change: builds a coarse (1/4) light volume first,
    /// then the requested one; render() uses the finest that is current. Returns true when the
    /// requested resolution is current.
    bool refineLightVolume(const RenderSettings& settings) const;
    /// Cells evaluated by all light-volume work so far (for tests: "what was recomputed").
    std::uint64_t lightVolumeEvaluations() const;
    /// Memory of the current light volume, bytes (0 when none).
    std::size_t lightVolumeBytes() const;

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
                      const TemplateEstimator* templates, const LightVolume* lightVolume) const;
    /// Radiance scattered toward the eye per unit albedo-weighted opacity: albedo x ambient plus,
    /// per light, radiance x S x albedo (or the template estimate, which colours by itself).
    glm::vec3 shade(Method method, glm::vec3 voxel, glm::dvec3 world, glm::dvec3 toEye,
                    glm::vec3 albedo, int material, double rayT, const RenderSettings& s,
                    const TemplateEstimator* templates, const LightVolume* lightVolume,
                    TemplateStats& stats) const;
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

    // The light volume and what it was computed for; guarded by lightMutex_ (render is const).
    struct LightCache {
        std::unique_ptr<LightVolume> volume;
        Classification classification;  ///< what volume's estimate was computed with
        bool lightingCurrent = false;
        /// classificationSerial_ when the estimate was last brought up to date.
        std::uint64_t classificationSerial = ~std::uint64_t(0);
    };
    bool cacheMatches(const LightCache& c, const RenderSettings& s, int downsample) const;
    LightVolumeStats bringUpToDate(LightCache& c, const RenderSettings& s, int downsample) const;
    mutable std::mutex lightMutex_;
    mutable LightCache fine_, coarse_;
    mutable std::uint64_t lightEvaluations_ = 0;
    /// Counts setClassification calls: an unchanged serial means nothing to re-evaluate, so a
    /// frame of templates-cached costs no scan of the volume.
    std::uint64_t classificationSerial_ = 0;
    glm::dmat4 voxelFromWorld_{1.0};
    glm::dmat3 worldFromVoxelLinear_{1.0};
};

}  // namespace diaphane
