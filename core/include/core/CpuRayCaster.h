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
#include "core/VolumeSampler.h"

namespace diaphane {

struct RayCastStats {
    std::uint64_t samples = 0;        ///< samples classified
    std::uint64_t skippedBlocks = 0;  ///< empty blocks jumped over
};

class CpuRayCaster {
public:
    /// Prepares the volume for sampling (once) and the scene's classification and lighting.
    explicit CpuRayCaster(const Scene& scene);

    /// Rebuilds the classification table and block visibility; the volume is not touched.
    void setClassification(const TransferFunction& tf, const std::vector<Material>& materials);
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
        std::uint64_t samples;
        std::uint64_t skipped;
    };
    RayResult castRay(const Ray& worldRay, float jitter, const RenderSettings& s) const;
    glm::vec3 shade(Method method, glm::vec3 voxel, glm::dvec3 world, glm::dvec3 toEye,
                    const RenderSettings& s) const;
    float phong(glm::vec3 voxel, glm::dvec3 toLight, glm::dvec3 toEye) const;
    /// Ray [tNear, tFar] (mm along the normalized world ray) inside the voxel box.
    bool clip(glm::dvec3 originVoxel, glm::dvec3 dirVoxel, double& tNear, double& tFar) const;

    std::shared_ptr<const Volume> volume_;
    VolumeSampler sampler_;
    BlockGrid blocks_;
    std::vector<std::uint8_t> blockVisible_;
    Classification classification_;
    Lighting lighting_;
    double referenceStep_ = 1.0;
    glm::dmat4 voxelFromWorld_{1.0};
    glm::dmat3 worldFromVoxelLinear_{1.0};
};

}  // namespace diaphane
