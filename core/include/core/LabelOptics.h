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

#include <algorithm>
#include <glm/glm.hpp>

#include "core/Classification.h"
#include "core/SharedConstants.h"
#include "core/VolumeSampler.h"

namespace diaphane {

/// The distinct labels of the 8 voxels around a sample and their interpolated indicators (in
/// the order of VolumeSampler::Weights, so every renderer breaks ties alike).
struct LabelMix {
    int count = 0;
    float label[8];
    float weight[8];
};

inline LabelMix labelMix(const VolumeSampler& s, glm::vec3 v) {
    const VolumeSampler::Weights w = s.weights(v);
    LabelMix m;
    for (int n = 0; n < 8; ++n) {
        const float l = s.scalarAtIndex(w.idx[n]);
        int k = 0;
        while (k < m.count && m.label[k] != l) ++k;
        if (k == m.count) {
            m.label[k] = l;
            m.weight[k] = 0.0f;
            ++m.count;
        }
        m.weight[k] += w.w[n];
    }
    return m;
}

/// The trilinear indicator of one label at a sample.
inline float labelIndicator(const VolumeSampler& s, glm::vec3 v, float label) {
    const VolumeSampler::Weights w = s.weights(v);
    float r = 0.0f;
    for (int n = 0; n < 8; ++n) {
        if (s.scalarAtIndex(w.idx[n]) == label) r += w.w[n];
    }
    return r;
}

/// The blended optics of a mix and the label whose material it names.
struct LabelChoice {
    Optics optics;
    float label = 0.0f;
};

inline LabelChoice labelOptics(const Classification& c, const LabelMix& m) {
    LabelChoice r;
    float best = -1.0f;
    glm::vec3 bestColor(0.0f);
    for (int k = 0; k < m.count; ++k) {
        const Optics o = c.lookup(m.label[k]);
        const float e = m.weight[k] * o.sigmaT;
        r.optics.sigmaT += e;
        r.optics.color += e * o.color;
        if (e > best) {
            best = e;
            r.label = m.label[k];
            r.optics.material = o.material;
            bestColor = o.color;
        }
    }
    r.optics.color = r.optics.sigmaT > 0.0f ? r.optics.color * (1.0f / r.optics.sigmaT) : bestColor;
    return r;
}

/// Optics at a continuous voxel coordinate, for scalar data and label maps alike.
inline Optics opticsAt(const VolumeSampler& s, const Classification& c, glm::vec3 v) {
    if (!s.isLabelMap()) return c.lookup(s.scalar(v));
    return labelOptics(c, labelMix(s, v)).optics;
}

/// The gradient shading reads, per mm along the voxel axes: the scalar gradient, or for a label
/// map the scaled gradient of the chosen label's indicator (central differences one voxel apart).
inline glm::vec3 shadingGradient(const VolumeSampler& s, const Classification& c, glm::vec3 v) {
    if (!s.isLabelMap()) return s.gradient(v);
    const float label = labelOptics(c, labelMix(s, v)).label;
    const glm::dvec3 sp = s.spacing();
    const float scale = shared::kLabelGradientScale * float(std::max({sp.x, sp.y, sp.z}));
    glm::vec3 g(0.0f);
    for (int a = 0; a < 3; ++a) {
        if (s.dims()[a] < 2) continue;
        glm::vec3 lo = v, hi = v;
        lo[a] -= 1.0f;
        hi[a] += 1.0f;
        g[a] = (labelIndicator(s, hi, label) - labelIndicator(s, lo, label)) *
               (scale * float(0.5 / sp[a]));
    }
    return g;
}

}  // namespace diaphane
