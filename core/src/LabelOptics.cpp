#include "core/LabelOptics.h"

#include <algorithm>

#include "core/SharedConstants.h"

namespace diaphane {

LabelMix labelMix(const VolumeSampler& s, glm::vec3 v) {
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

float labelIndicator(const VolumeSampler& s, glm::vec3 v, float label) {
    const VolumeSampler::Weights w = s.weights(v);
    float r = 0.0f;
    for (int n = 0; n < 8; ++n) {
        if (s.scalarAtIndex(w.idx[n]) == label) r += w.w[n];
    }
    return r;
}

LabelChoice labelOptics(const Classification& c, const LabelMix& m) {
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

glm::vec3 labelShadingGradient(const VolumeSampler& s, const Classification& c, glm::vec3 v) {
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
