#include "core/LabelOptics.h"

#include <algorithm>

#include "core/SharedConstants.h"

namespace diaphane {

float labelIndicator(const VolumeSampler& s, glm::vec3 v, float label) {
    const VolumeSampler::Weights w = s.weights(v);
    float r = 0.0f;
    for (int n = 0; n < 8; ++n) {
        if (s.scalarAtIndex(w.idx[n]) == label) r += w.w[n];
    }
    return r;
}

LabelChoice labelOpticsAt(const VolumeSampler& s, const Classification& c, glm::vec3 v) {
    const VolumeSampler::Weights w = s.weights(v);
    float label[8];
    Optics o[8];
    LabelChoice r;
    // Σ_L I_L σ_L = Σ_n w_n σ(label_n): the corners' optics, interpolated.
    for (int n = 0; n < 8; ++n) {
        label[n] = s.scalarAtIndex(w.idx[n]);
        o[n] = c.lookup(label[n]);
        const float e = w.w[n] * o[n].sigmaT;
        r.optics.sigmaT += e;
        r.optics.color += e * o[n].color;
    }
    // The material: the label with the largest I_L σ_L, the first corner's on a tie.
    float best = -1.0f;
    glm::vec3 bestColor(0.0f);
    for (int n = 0; n < 8; ++n) {
        float indicator = 0.0f;
        for (int m = 0; m < 8; ++m) {
            if (label[m] == label[n]) indicator += w.w[m];
        }
        const float e = indicator * o[n].sigmaT;
        if (e > best) {
            best = e;
            r.label = label[n];
            r.optics.material = o[n].material;
            bestColor = o[n].color;
        }
    }
    r.optics.color = r.optics.sigmaT > 0.0f ? r.optics.color * (1.0f / r.optics.sigmaT) : bestColor;
    return r;
}

glm::vec3 labelShadingGradient(const VolumeSampler& s, const Classification& c, glm::vec3 v) {
    const float label = labelOpticsAt(s, c, v).label;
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
