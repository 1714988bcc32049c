// core/LabelOptics.h on the GPU: the optics of a sample for scalar data and label maps alike.
// A label map never interpolates its label numbers: the labels of the 8 voxels around a sample
// (texelFetch, in VolumeSampler::weights' order) each get a trilinear indicator, and the optics
// are their indicator-weighted blend; the material is the label with the largest share of
// sigma_t, and shading reads the gradient of that label's indicator.
#include "classification.glsl"
#include "volume.glsl"

bool isLabelMap() { return uInvTwoSpacing.w > 0.0; }

struct LabelMix {
    int count;
    float label[8];
    float weight[8];
};

// VolumeSampler::weights: the 8 voxels around a sample (clamped) and their weights.
void cellCorners(vec3 voxel, out ivec3 i0, out ivec3 i1, out vec3 f) {
    const vec3 x = clamp(voxel, vec3(0.0), vec3(uDims.xyz - 1));
    i0 = min(ivec3(x), uDims.xyz - 1);
    i1 = min(i0 + 1, uDims.xyz - 1);
    f = x - vec3(i0);
}

float labelAt(ivec3 voxel) { return round(voxelScalar(voxel)); }

LabelMix labelMix(vec3 voxel) {
    ivec3 i0, i1;
    vec3 f;
    cellCorners(voxel, i0, i1, f);
    LabelMix m;
    m.count = 0;
    for (int n = 0; n < 8; ++n) {
        const ivec3 c = ivec3((n & 1) != 0 ? i1.x : i0.x, (n & 2) != 0 ? i1.y : i0.y,
                              (n & 4) != 0 ? i1.z : i0.z);
        const float w = ((n & 1) != 0 ? f.x : 1.0 - f.x) * ((n & 2) != 0 ? f.y : 1.0 - f.y) *
                        ((n & 4) != 0 ? f.z : 1.0 - f.z);
        const float l = labelAt(c);
        int k = 0;
        while (k < m.count && m.label[k] != l) ++k;
        if (k == m.count) {
            m.label[k] = l;
            m.weight[k] = 0.0;
            ++m.count;
        }
        m.weight[k] += w;
    }
    return m;
}

float labelIndicator(vec3 voxel, float label) {
    ivec3 i0, i1;
    vec3 f;
    cellCorners(voxel, i0, i1, f);
    float r = 0.0;
    for (int n = 0; n < 8; ++n) {
        const ivec3 c = ivec3((n & 1) != 0 ? i1.x : i0.x, (n & 2) != 0 ? i1.y : i0.y,
                              (n & 4) != 0 ? i1.z : i0.z);
        if (labelAt(c) == label) {
            r += ((n & 1) != 0 ? f.x : 1.0 - f.x) * ((n & 2) != 0 ? f.y : 1.0 - f.y) *
                 ((n & 4) != 0 ? f.z : 1.0 - f.z);
        }
    }
    return r;
}

// The blended optics of a mix; `label` is the one its material names.
Optics labelOptics(LabelMix m, out float label) {
    Optics r = Optics(0.0, vec3(0.0), -1);
    float best = -1.0;
    vec3 bestColor = vec3(0.0);
    label = 0.0;
    for (int k = 0; k < m.count; ++k) {
        const Optics o = lookup(m.label[k]);
        const float e = m.weight[k] * o.sigmaT;
        r.sigmaT += e;
        r.color += e * o.color;
        if (e > best) {
            best = e;
            label = m.label[k];
            r.material = o.material;
            bestColor = o.color;
        }
    }
    r.color = r.sigmaT > 0.0 ? r.color * (1.0 / r.sigmaT) : bestColor;
    return r;
}

Optics opticsAt(vec3 voxel) {
    if (!isLabelMap()) return lookup(scalar(voxel));
    float label;
    return labelOptics(labelMix(voxel), label);
}

// The gradient shading reads, per mm along the voxel axes (core/LabelOptics.h shadingGradient).
vec3 shadingGradient(vec3 voxel) {
    if (!isLabelMap()) return gradient(voxel);
    float label;
    labelOptics(labelMix(voxel), label);
    vec3 g = vec3(0.0);
    for (int a = 0; a < 3; ++a) {
        if (uDims[a] < 2) continue;
        vec3 lo = voxel, hi = voxel;
        lo[a] -= 1.0;
        hi[a] += 1.0;
        g[a] = (labelIndicator(hi, label) - labelIndicator(lo, label)) *
               (uInvTwoSpacing.w * uInvTwoSpacing[a]);
    }
    return g;
}
