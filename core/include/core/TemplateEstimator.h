#pragma once
// The scatterer-template estimate of in-scattered light at a ray sample (METHOD.md §4-§5), for
// the CPU ray caster; resources/shaders mirror it function by function.
//
// The template of the sample's material is placed at the sample with its entry axis (+z) turned
// toward the light (by reciprocity, where light that reaches the sample was absorbed on its
// way). Each photon on the light's side contributes its energy times
//   v = exp(-sum_{j=1..K} sigma_t(p + j d) |d|)      (occlusion; K > 1 is the thin-part test)
// times the scattering albedo at its position (colour bleeding), and the estimate is
//   S_c = sum e v c / sum e   over the photons read,
// which is the albedo at the sample when nothing occludes. Photons in another material have their
// offset scaled by n_here / n_there and energy by alpha_there / alpha_here, or are mirrored at the
// boundary under total internal reflection.

#include <cstdint>
#include <glm/glm.hpp>

#include "core/Classification.h"
#include "core/Light.h"
#include "core/RenderSettings.h"
#include "core/TemplateLibrary.h"
#include "core/TransmittanceGrid.h"
#include "core/VolumeSampler.h"

namespace diaphane {

struct TemplateStats {
    std::uint64_t photonsRead = 0;
    std::uint64_t boundaryPhotons = 0;   ///< photons moved into another material
    std::uint64_t reflectedPhotons = 0;  ///< total internal reflection

    TemplateStats& operator+=(const TemplateStats& o) {
        photonsRead += o.photonsRead;
        boundaryPhotons += o.boundaryPhotons;
        reflectedPhotons += o.reflectedPhotons;
        return *this;
    }
};

class TemplateEstimator {
public:
    /// voxelFromWorld: the volume's transform. referenceStepMm: ds_ref.
    TemplateEstimator(const VolumeSampler& sampler, const Classification& classification,
                      const TemplateSet& templates, const glm::dmat4& voxelFromWorld,
                      double referenceStepMm, const RenderSettings& settings);

    /// S_c for one light at a sample: voxel and world position, dominant material, the
    /// scattering albedo there (data colour included) and the ray's transmittance so far.
    /// Samples whose material has no templates get albedo (unoccluded). With a transmittance
    /// grid (global shadowing) each photon is weighted by the transmittance to the light at its
    /// position instead of the local occlusion and thin-part test.
    glm::vec3 scatter(glm::vec3 voxel, glm::dvec3 world, int material, glm::vec3 albedo,
                      const Light& light, float rayTransmittance, TemplateStats& stats,
                      const TransmittanceGrid* shadow = nullptr) const;

    /// Template and rotation chosen for a voxel: a hash, so neighbours differ without pattern.
    static std::uint32_t voxelChoice(glm::vec3 voxel);

    /// Mean free path of a material's templates, mm, capped so a template reaches at most
    /// kMaxReachSteps reference steps.
    float templateScaleMm(int material) const;

private:
    struct Lookup {
        float sigmaT;
        int material;
        bool inside;
    };
    /// The template's frame at one sample.
    struct Frame {
        glm::dvec3 voxel, world;
        int material;
        glm::vec3 albedo;
        const Light* light;
        double lightDistance;
        double scale;                     ///< mm per mean free path
        glm::dvec3 t, b, l;               ///< world axes of the template (l toward the light)
        glm::dvec3 tv, bv, lv;            ///< the same, times scale, in voxel units
        const TransmittanceGrid* shadow;  ///< global shadowing, or null
    };
    /// One template's S_c; false when no photon on the light's side was read.
    bool estimateOne(const ScatterTemplate& tmpl, const PackedTemplate& packed, const Frame& f,
                     float rayT, TemplateStats& stats, glm::dvec3& estimate) const;
    /// Moves a photon that lies in another material (METHOD.md §5); d in voxel units.
    bool crossBoundary(glm::dvec3 voxel, const Material& here, const Material& there, glm::dvec3& d,
                       double& lengthMm, double& energy, TemplateStats& stats) const;
    Lookup lookup(glm::vec3 voxel) const;
    glm::vec3 albedoAt(glm::vec3 voxel) const;

    const VolumeSampler& sampler_;
    const Classification& classification_;
    const TemplateSet& templates_;
    glm::dmat3 voxelFromWorldLinear_;
    glm::dmat3 worldFromVoxelLinear_;
    double referenceStep_;
    RenderSettings settings_;
    std::vector<float> scaleMm_;  ///< per material
    glm::vec2 rotations_[templates::kRotations];
};

}  // namespace diaphane
