// core/LabelOptics.h on the GPU: the optics of a sample for scalar data and label maps alike.
// A label map never interpolates its label numbers: the labels of the 8 voxels around a sample
// (texelFetch, in VolumeSampler::weights' order) each get a trilinear indicator, and the optics
// are their indicator-weighted blend; the material is the label with the largest share of
// sigma_t, and shading reads the gradient of that label's indicator. Programs for a label map
// are compiled with DIAPHANE_LABEL_MAP defined (GpuPrograms::kLabelMapDefines); the others
// keep the scalar path alone.
#include "classification.glsl"
#include "volume.glsl"

#ifdef DIAPHANE_LABEL_MAP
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

// The blended optics at a sample; `label` is the one its material names. Fixed-count loops
// only, which the compiler unrolls (a loop of data-dependent count would spend iterations of
// llvmpipe's budget that work.glsl does not count).
Optics labelOpticsAt(vec3 voxel, out float label) {
    ivec3 i0, i1;
    vec3 f;
    cellCorners(voxel, i0, i1, f);
    vec4 labelsLo, labelsHi, weightsLo, weightsHi;  // corners 0-3 and 4-7
    for (int n = 0; n < 8; ++n) {
        const ivec3 c = ivec3((n & 1) != 0 ? i1.x : i0.x, (n & 2) != 0 ? i1.y : i0.y,
                              (n & 4) != 0 ? i1.z : i0.z);
        const float w = ((n & 1) != 0 ? f.x : 1.0 - f.x) * ((n & 2) != 0 ? f.y : 1.0 - f.y) *
                        ((n & 4) != 0 ? f.z : 1.0 - f.z);
        if (n < 4) {
            labelsLo[n] = labelAt(c);
            weightsLo[n] = w;
        } else {
            labelsHi[n - 4] = labelAt(c);
            weightsHi[n - 4] = w;
        }
    }
    // Sum over labels of I_L sigma_L = sum over corners of w_n sigma(label_n); the material is
    // the label with the largest I_L sigma_L, the first corner's on a tie.
    Optics r = Optics(0.0, vec3(0.0), -1);
    float best = -1.0;
    vec3 bestColor = vec3(0.0);
    label = 0.0;
    for (int n = 0; n < 8; ++n) {
        const float l = n < 4 ? labelsLo[n] : labelsHi[n - 4];
        const float w = n < 4 ? weightsLo[n] : weightsHi[n - 4];
        const Optics o = lookup(l);
        r.sigmaT += w * o.sigmaT;
        r.color += (w * o.sigmaT) * o.color;
        const float indicator = dot(weightsLo, vec4(equal(labelsLo, vec4(l)))) +
                                dot(weightsHi, vec4(equal(labelsHi, vec4(l))));
        const float e = indicator * o.sigmaT;
        if (e > best) {
            best = e;
            label = l;
            r.material = o.material;
            bestColor = o.color;
        }
    }
    r.color = r.sigmaT > 0.0 ? r.color * (1.0 / r.sigmaT) : bestColor;
    return r;
}

#endif

Optics opticsAt(vec3 voxel) {
#ifdef DIAPHANE_LABEL_MAP
    float label;
    return labelOpticsAt(voxel, label);
#else
    return lookup(scalar(voxel));
#endif
}

// The gradient shading reads, per mm along the voxel axes (core/LabelOptics.h shadingGradient).
vec3 shadingGradient(vec3 voxel) {
#ifndef DIAPHANE_LABEL_MAP
    return gradient(voxel);
#else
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
#endif
}
