#pragma once
// The optics of a sample, the one entry every CPU renderer classifies through (METHOD.md §7).
//
// Scalar data: Classification::lookup of the trilinear scalar. Label maps (Volume::labelMap)
// never interpolate the label numbers (between labels 1 and 3 that passes 2): the labels of the
// 8 voxels around the sample each get an indicator I_L (1 where the voxel holds L) interpolated
// trilinearly, and the optics are their indicator-weighted blend,
//   σ_t = Σ I_L σ_L,   colour = Σ I_L σ_L c_L / σ_t,   material = the L with the largest I_L σ_L,
// so only labels present around a sample can show and an edge is as smooth as the trilinear
// indicator. Shading takes the gradient of the chosen label's indicator (a surface normal, scaled
// by kLabelGradientScale so a sharp edge shades in full). label.glsl is the GPU twin.

#include <cmath>

#include <glm/glm.hpp>

#include "core/Classification.h"
#include "core/VolumeSampler.h"

namespace diaphane {

/// The trilinear indicator of one label at a sample.
float labelIndicator(const VolumeSampler& s, glm::vec3 v, float label);

/// For a label map: the blended optics at a sample and the label whose material it names (the
/// 8 voxels in the order of VolumeSampler::Weights, so every renderer breaks ties alike).
struct LabelChoice {
    Optics optics;
    float label = 0.0f;
};
LabelChoice labelOpticsAt(const VolumeSampler& s, const Classification& c, glm::vec3 v);

/// For a label map: the scaled gradient of the chosen label's indicator (below).
glm::vec3 labelShadingGradient(const VolumeSampler& s, const Classification& c, glm::vec3 v);

/// Optics at a continuous voxel coordinate, for scalar data and label maps alike. The scalar
/// path stays inline in the renderers' loops; the label path is out of line.
inline Optics opticsAt(const VolumeSampler& s, const Classification& c, glm::vec3 v) {
    if (!s.isLabelMap()) return c.lookup(s.scalar(v));
    return labelOpticsAt(s, c, v).optics;
}

/// opticsAt with the opacity of one tabulated step (Classification::lookupStep); a label map's
/// blended optics get theirs computed for the same step.
inline StepOptics stepOpticsAt(const VolumeSampler& s, const Classification& c, glm::vec3 v) {
    if (!s.isLabelMap()) return c.lookupStep(s.scalar(v));
    const Optics o = labelOpticsAt(s, c, v).optics;
    const float alpha = -std::expm1(-o.sigmaT * float(c.tabulatedStepMm()));
    return StepOptics{o.sigmaT, alpha, o.color, o.material};
}

/// The gradient shading reads, per mm along the voxel axes: the scalar gradient, or for a label
/// map the scaled gradient of the chosen label's indicator (central differences one voxel apart).
inline glm::vec3 shadingGradient(const VolumeSampler& s, const Classification& c, glm::vec3 v) {
    if (!s.isLabelMap()) return s.gradient(v);
    return labelShadingGradient(s, c, v);
}

}  // namespace diaphane
