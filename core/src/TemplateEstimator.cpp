#include "core/TemplateEstimator.h"

#include <algorithm>
#include <cmath>

#include "core/Chandrasekhar.h"
#include "core/Hashing.h"
#include "core/LabelOptics.h"
#include "core/OrthonormalBasis.h"

namespace diaphane {
TemplateEstimator::TemplateEstimator(const VolumeSampler& sampler,
                                     const Classification& classification,
                                     const TemplateSet& templates, const glm::dmat4& voxelFromWorld,
                                     double referenceStepMm, const RenderSettings& settings)
    : sampler_(sampler),
      classification_(classification),
      templates_(templates),
      voxelFromWorldLinear_(glm::dmat3(voxelFromWorld)),
      worldFromVoxelLinear_(glm::inverse(glm::dmat3(voxelFromWorld))),
      referenceStep_(referenceStepMm),
      settings_(settings) {
    const auto& materials = classification.materials();
    scaleMm_.resize(materials.size(), 0.0f);
    for (std::size_t m = 0; m < materials.size(); ++m) {
        const MaterialTemplates* t = templates.forMaterial(int(m));
        if (!t) continue;
        const float sigma =
            Classification::sigmaTFromOpacity(materials[m].opacity, referenceStepMm);
        float lambda = sigma > 0.0f ? 1.0f / sigma : 1e30f;
        const float reach = templates::kMaxReachSteps * float(referenceStepMm);
        if (t->largestExtent > 0.0f) lambda = std::min(lambda, reach / t->largestExtent);
        scaleMm_[m] = lambda;
    }
    for (int k = 0; k < templates::kRotations; ++k) {
        const double angle = 2.0 * 3.14159265358979323846 * k / templates::kRotations;
        rotations_[k] = glm::vec2(float(std::cos(angle)), float(std::sin(angle)));
    }
}

float TemplateEstimator::templateScaleMm(int material) const {
    return material >= 0 && material < int(scaleMm_.size()) ? scaleMm_[std::size_t(material)]
                                                            : 0.0f;
}

std::uint32_t TemplateEstimator::voxelChoice(glm::vec3 voxel) {
    const auto i = std::uint32_t(std::int32_t(std::floor(voxel.x)));
    const auto j = std::uint32_t(std::int32_t(std::floor(voxel.y)));
    const auto k = std::uint32_t(std::int32_t(std::floor(voxel.z)));
    return hashCell(i, j, k);
}

TemplateEstimator::Lookup TemplateEstimator::lookup(glm::vec3 v) const {
    const glm::vec3 hi = glm::vec3(sampler_.dims()) - 0.5f;
    if (v.x < -0.5f || v.y < -0.5f || v.z < -0.5f || v.x > hi.x || v.y > hi.y || v.z > hi.z) {
        return {0.0f, -1, false};  // outside the volume: empty, not the clamped edge voxel
    }
    const Optics o = opticsAt(sampler_, classification_, v);
    return {o.sigmaT, o.material, true};
}

glm::vec3 TemplateEstimator::albedoAt(glm::vec3 v) const {
    glm::vec3 c = opticsAt(sampler_, classification_, v).color;
    if (sampler_.hasColor()) c *= sampler_.color(v);
    return c;
}

glm::vec3 TemplateEstimator::scatter(glm::vec3 voxel, glm::dvec3 world, int material,
                                     glm::vec3 albedo, const Light& light, float rayT,
                                     TemplateStats& stats, const TransmittanceGrid* shadow) const {
    const MaterialTemplates* mt = templates_.forMaterial(material);
    if (!mt || mt->templates.empty()) return albedo;
    // The choice cell is a quarter voxel: consecutive samples of a ray (half a voxel apart) use
    // different templates, so compositing averages them instead of showing voxel-sized blotches.
    const std::uint32_t choice = voxelChoice(voxel * float(templates::kChoiceCellsPerVoxel));
    const glm::vec2 rot = rotations_[(choice >> 8) % templates::kRotations];
    const double scale = scaleMm_[std::size_t(material)];

    // Template frame in world space: +z toward the light, rotated about it per choice cell.
    Frame f;
    f.voxel = glm::dvec3(voxel);
    f.world = world;
    f.material = material;
    f.albedo = albedo;
    f.light = &light;
    f.shadow = shadow;
    f.lightDistance = light.distanceFrom(world);
    f.scale = scale;
    f.l = light.toLight(world);
    glm::dvec3 t0, b0;
    orthonormalBasis(f.l, t0, b0);
    f.t = double(rot.x) * t0 + double(rot.y) * b0;
    f.b = -double(rot.y) * t0 + double(rot.x) * b0;
    f.tv = voxelFromWorldLinear_ * (scale * f.t);
    f.bv = voxelFromWorldLinear_ * (scale * f.b);
    f.lv = voxelFromWorldLinear_ * (scale * f.l);

    // Blend consecutive templates of the material (the paper's remedy for template noise).
    const std::size_t count = mt->templates.size();
    const int blend = std::clamp(settings_.templatesPerSample, 1, int(count));
    glm::dvec3 sum(0.0);
    int used = 0;
    for (int k = 0; k < blend; ++k) {
        const std::size_t index = (choice + std::size_t(k)) % count;
        glm::dvec3 estimate;
        if (estimateOne(mt->templates[index], mt->packed[index], f, rayT, stats, estimate)) {
            sum += estimate;
            ++used;
        }
    }
    glm::vec3 sc = used > 0 ? glm::vec3(sum / double(used)) : albedo;
    if (settings_.multipleScattering) {
        // The photons give where light reaches the sample; a lit half-space of this albedo
        // scatters H(mu) H(mu0) times the single-scattered light (Chandrasekhar), here averaged
        // over directions, per channel.
        for (int c = 0; c < 3; ++c) sc[c] *= multipleScatteringGain(albedo[c]);
    }
    return sc;
}

bool TemplateEstimator::estimateOne(const ScatterTemplate& tmpl, const PackedTemplate& packed,
                                    const Frame& f, float rayT, TemplateStats& stats,
                                    glm::dvec3& estimate) const {
    const auto& materials = classification_.materials();
    const Material& here = materials[std::size_t(f.material)];
    const int steps = std::max(1, int(std::lround(settings_.thinPartMultiple)));
    glm::dvec3 num(0.0);
    double den = 0.0;
    std::size_t read = 0;
    for (std::size_t i = 0; i < tmpl.photons.size(); ++i) {
        const Photon ph = settings_.packedTemplates ? packed.photon(i) : tmpl.photons[i];
        // Early photon termination: photons are sorted, so all later ones matter less still.
        if (settings_.earlyPhotonThreshold > 0.0f && den > 0.0 &&
            ph.energy * rayT < settings_.earlyPhotonThreshold) {
            break;
        }
        ++read;
        // Only photons closer to the light than the sample count.
        if (f.light->type == LightType::Directional) {
            if (ph.offset.z <= 0.0f) continue;
        } else {
            const glm::dvec3 q =
                f.world + f.scale * (double(ph.offset.x) * f.t + double(ph.offset.y) * f.b +
                                     double(ph.offset.z) * f.l);
            if (!(f.light->distanceFrom(q) < f.lightDistance)) continue;
        }
        glm::dvec3 d =
            double(ph.offset.x) * f.tv + double(ph.offset.y) * f.bv + double(ph.offset.z) * f.lv;
        double lengthMm = f.scale * glm::length(glm::dvec3(ph.offset));
        double energy = ph.energy;
        Lookup at = lookup(glm::vec3(f.voxel + d));
        if (settings_.templateBoundaries && at.material >= 0 && at.material != f.material) {
            const Material& there = materials[std::size_t(at.material)];
            if (crossBoundary(f.voxel, here, there, d, lengthMm, energy, stats)) {
                at = lookup(glm::vec3(f.voxel + d));
            }
        }
        double v;
        if (f.shadow) {
            v = f.shadow->sample(glm::vec3(f.voxel + d));  // global: transmittance to the light
        } else {
            // Occlusion at the photon and, for the thin-part test, further along the same line.
            double tau = double(at.sigmaT) * lengthMm;
            for (int j = 2; j <= steps && tau < templates::kTemplateMaxOpticalDepth; ++j) {
                tau += double(lookup(glm::vec3(f.voxel + double(j) * d)).sigmaT) * lengthMm;
            }
            v = std::exp(-tau);
        }
        const glm::vec3 c = at.sigmaT > 0.0f ? albedoAt(glm::vec3(f.voxel + d)) : f.albedo;
        num += (energy * v) * glm::dvec3(c);
        den += energy;
    }
    stats.photonsRead += read;
    if (!(den > 0.0)) return false;
    estimate = num / den;
    return true;
}

bool TemplateEstimator::crossBoundary(glm::dvec3 voxel, const Material& here, const Material& there,
                                      glm::dvec3& d, double& lengthMm, double& energy,
                                      TemplateStats& stats) const {
    const double n1 = here.refractiveIndex, n2 = there.refractiveIndex;
    if (n1 > n2) {
        // Total internal reflection past the critical angle: mirror at the boundary.
        const glm::vec3 qv = glm::vec3(voxel + d);
        glm::dvec3 g =
            worldFromVoxelLinear_ * (glm::dvec3(shadingGradient(sampler_, classification_, qv)) /
                                     glm::dvec3(sampler_.spacing()));
        const glm::dvec3 dw = worldFromVoxelLinear_ * d;
        const double gl = glm::length(g), dl = glm::length(dw);
        if (gl > 0.0 && dl > 0.0) {
            g /= gl;
            const double cosIn = std::abs(glm::dot(dw / dl, g));
            const double sinOut = n1 / n2 * std::sqrt(std::max(0.0, 1.0 - cosIn * cosIn));
            if (sinOut > 1.0) {
                d = voxelFromWorldLinear_ * (dw - 2.0 * glm::dot(dw, g) * g);
                ++stats.reflectedPhotons;
                return true;
            }
        }
    }
    // Light slows by n1/n2 entering the other material, and its opacity sets the energy there.
    // Equal indices leave the offset exactly as it was.
    if (n1 != n2) {
        d *= n1 / n2;
        lengthMm *= n1 / n2;
    }
    if (here.opacity > 0.0f) energy *= double(there.opacity) / double(here.opacity);
    ++stats.boundaryPhotons;
    return true;
}

}  // namespace diaphane
