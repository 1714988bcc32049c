#pragma once
// The template estimate cached per cell of a light volume (full, 1/2 or 1/4 resolution per axis),
// so a ray sample reads it with one filtered fetch instead of running the template loop. The
// estimate depends on the light and the materials, not on the camera: a camera move never
// touches it. Stored per light as a factor F per channel with S_c = albedo x F, so colour
// bleeding survives interpolation across material boundaries.
//
// Only cells that hold visible material are evaluated; interpolation weighs evaluated cells
// alone. After a classification edit, update() re-evaluates only the cells whose classification
// (or whose material's templates) changed and those within template reach of them; the result is
// identical to a full build.
//
// With globalShadow, a transmittance-to-light grid (a sweep along a directional light, shadow
// rays toward a point light) weighs every photon, so the head shadows the ear although it lies
// beyond the ear's templates.

#include <atomic>
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/Classification.h"
#include "core/Light.h"
#include "core/RenderSettings.h"
#include "core/TemplateLibrary.h"
#include "core/TransmittanceGrid.h"
#include "core/VolumeSampler.h"

namespace diaphane {

struct LightVolumeStats {
    std::uint64_t evaluated = 0;  ///< cells whose estimate was computed
    std::uint64_t cells = 0;      ///< cells in the grid
    double milliseconds = 0.0;
    bool cancelled = false;  ///< abandoned on request: the volume is then not valid()
};

/// Cancel and progress of a build or update.
struct LightVolumeControl {
    /// Set by another thread to abandon the work.
    const std::atomic<bool>* cancel = nullptr;
    /// Fraction done, 0 to 1, called on the thread that called build() or update().
    std::function<void(double)> progress;
    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
};

class LightVolume {
public:
    LightVolume(const VolumeSampler& sampler, const glm::dmat4& voxelFromWorld,
                double referenceStepMm, LightVolumeOptions options);

    /// Evaluates every cell for these lights, classification and templates.
    LightVolumeStats build(const Classification& classification,
                           std::shared_ptr<const TemplateSet> templates, const Lighting& lighting,
                           const RenderSettings& settings, int threads = 0,
                           const LightVolumeControl& control = {});
    /// After a classification or template change with the same lights: only what it reaches.
    LightVolumeStats update(const Classification& before, const Classification& after,
                            std::shared_ptr<const TemplateSet> templates, const Lighting& lighting,
                            const RenderSettings& settings, int threads = 0,
                            const LightVolumeControl& control = {});

    /// F at a full-resolution voxel coordinate for light `light` (1 where nothing was evaluated).
    glm::vec3 factor(glm::vec3 voxel, int light) const;
    /// Light `light`'s cells (x fastest, then y, z) for a filtering texture unit: rgb = F x v,
    /// a = v, with v = 1 for a cell that holds material and 0 otherwise. A trilinear fetch at
    /// cell coordinates followed by rgb / a (1 where a = 0) is factor(): the weights of the
    /// evaluated cells alone, renormalized.
    std::vector<glm::vec4> premultipliedFactors(int light) const;
    /// Lights the estimate holds (0 before build()).
    int lightCount() const { return lights_; }
    /// The global-shadow transmittance grid of a light (null without globalShadow).
    const TransmittanceGrid* transmittance(int light) const;

    glm::ivec3 dims() const { return dims_; }
    const LightVolumeOptions& options() const { return options_; }
    /// Whether the cells hold the estimate these settings ask for at this resolution: the same
    /// options and every render setting the template estimate reads (not the camera's).
    bool matches(const RenderSettings& settings, int downsample) const;
    /// Whether two settings agree on every render setting the template estimate reads besides
    /// the light-volume options (the GPU's light volume is rebuilt by this rule too).
    static bool sameEstimateSettings(const RenderSettings& a, const RenderSettings& b);
    /// Memory of the cached estimate (and transmittance grids), bytes.
    std::size_t bytes() const;
    bool valid() const { return built_; }
    /// Counts the changes of the estimate: build() and every update() that re-evaluated cells
    /// add one (a renderer re-uploads a copy only when it moved).
    std::uint64_t generation() const { return generation_; }

private:
    glm::vec3 cellCentre(glm::ivec3 c) const;
    std::size_t cellIndex(glm::ivec3 c) const {
        return (std::size_t(c.z) * dims_.y + c.y) * dims_.x + c.x;
    }
    /// False when cancelled.
    bool buildTransmittance(const Classification& classification, const Lighting& lighting,
                            const LightVolumeControl& control);
    /// Evaluates the cells flagged in `which` (all when empty); returns how many were evaluated.
    /// Stops early when cancelled (control.cancelled() then tells).
    std::uint64_t evaluate(const Classification& classification, const TemplateSet& templates,
                           const Lighting& lighting, const RenderSettings& settings,
                           const std::vector<std::uint8_t>& which, int threads,
                           const LightVolumeControl& control);
    /// Template reach in cells per material: how far from a change the estimate of a cell of
    /// that material can be influenced (its templates' extent, refraction, the thin-part line).
    std::vector<int> reachCells(const Classification& classification, const TemplateSet& templates,
                                const RenderSettings& settings) const;

    const VolumeSampler& sampler_;
    glm::dmat4 voxelFromWorld_;
    glm::dmat4 worldFromVoxel_;
    double referenceStep_;
    LightVolumeOptions options_;
    RenderSettings builtWith_;  ///< the settings of the last build()
    glm::ivec3 dims_{0};
    int lights_ = 0;
    bool built_ = false;
    std::uint64_t generation_ = 0;
    std::vector<glm::vec3> factor_;       ///< light-major, then cell
    std::vector<std::uint8_t> valid_;     ///< cell holds visible material
    std::vector<std::int16_t> material_;  ///< the material a cell was evaluated as (-1: none)
    std::vector<TransmittanceGrid> transmittance_;
    std::shared_ptr<const TemplateSet> templates_;
};

}  // namespace diaphane
