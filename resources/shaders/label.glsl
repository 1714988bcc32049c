// core/LabelOptics.h on the GPU: the optics of a sample for scalar data and label maps alike.
// A label map never interpolates its label numbers: the labels of the 8 voxels around a sample
// (texelFetch, in VolumeSampler::weights' order) each get a trilinear indicator, and the optics
// are their indicator-weighted blend; the material is the label with the largest share of
// sigma_t, and shading reads the gradient of that label's indicator.
#include "classification.glsl"
#include "volume.glsl"

bool isLabelMap() { return uInvTwoSpacing.w > 0.0; }

// VolumeSampler::weights: the 8 voxels around a sample (clamped) and their weights.
void cellCorners(vec3 voxel, out ivec3 i0, out ivec3 i1, out vec3 f) {
    const vec3 x = clamp(voxel, vec3(0.0), vec3(uDims.xyz - 1));
    i0 = min(ivec3(x), uDims.xyz - 1);
    i1 = min(i0 + 1, uDims.xyz - 1);
    f = x - vec3(i0);
}

float labelAt(ivec3 voxel) { return round(voxelScalar(voxel)); }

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

// The blended optics at a sample; `label` is the one its material names. Loops of fixed
// counts only: llvmpipe runs a branch that no lane takes with its lanes masked, and a loop of
// data-dependent count would then still spend iterations (work.glsl) on scalar data.
Optics labelOpticsAt(vec3 voxel, out float label) {
    ivec3 i0, i1;
    vec3 f;
    cellCorners(voxel, i0, i1, f);
    float labels[8];
    float weights[8];
    Optics o[8];
    Optics r = Optics(0.0, vec3(0.0), -1);
    // Sum over labels of I_L sigma_L = sum over corners of w_n sigma(label_n).
    for (int n = 0; n < 8; ++n) {
        const ivec3 c = ivec3((n & 1) != 0 ? i1.x : i0.x, (n & 2) != 0 ? i1.y : i0.y,
                              (n & 4) != 0 ? i1.z : i0.z);
        weights[n] = ((n & 1) != 0 ? f.x : 1.0 - f.x) * ((n & 2) != 0 ? f.y : 1.0 - f.y) *
                     ((n & 4) != 0 ? f.z : 1.0 - f.z);
        labels[n] = labelAt(c);
        o[n] = lookup(labels[n]);
        const float e = weights[n] * o[n].sigmaT;
        r.sigmaT += e;
        r.color += e * o[n].color;
    }
    // The material: the label with the largest I_L sigma_L, the first corner's on a tie.
    float best = -1.0;
    vec3 bestColor = vec3(0.0);
    label = 0.0;
    for (int n = 0; n < 8; ++n) {
        float indicator = 0.0;
        for (int m = 0; m < 8; ++m) {
            if (labels[m] == labels[n]) indicator += weights[m];
        }
        const float e = indicator * o[n].sigmaT;
        if (e > best) {
            best = e;
            label = labels[n];
            r.material = o[n].material;
            bestColor = o[n].color;
        }
    }
    r.color = r.sigmaT > 0.0 ? r.color * (1.0 / r.sigmaT) : bestColor;
    return r;
}

Optics opticsAt(vec3 voxel) {
    if (!isLabelMap()) return lookup(scalar(voxel));
    float label;
    return labelOpticsAt(voxel, label);
}

// The gradient shading reads, per mm along the voxel axes (core/LabelOptics.h shadingGradient).
vec3 shadingGradient(vec3 voxel) {
    if (!isLabelMap()) return gradient(voxel);
    float label;
    labelOpticsAt(voxel, label);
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
