#version 450 core
// core's LightVolume::evaluate on the GPU: the template estimate of every cell of the light
// volume for one light, written premultiplied (rgb = F x v, a = v, v = 1 for a cell that holds
// material; LightVolume::premultipliedFactors) into the RGBA16F image that light_volume.glsl
// reads. A cell takes the material and albedo of the most opaque voxel of its footprint widened
// by one voxel, and F = S_c / albedo per channel. With global shadow the photons are weighed by
// the transmittance grid of transmittance_sweep.comp (compiled with DIAPHANE_SHADOW_GRID, the
// grid on texture unit 22, binding::kShadowGrid), no read-back; without, by the occlusion march.
#include "cells.glsl"
#include "shade.glsl"
#include "templates.glsl"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(rgba16f, binding = 0) uniform writeonly image3D uLightVolumeOut;
layout(location = 3) uniform ivec4 uCells;  // xyz: cells, w: voxels per cell
layout(location = 4) uniform ivec4 uBuild;  // x: light, z: voxels per shadow cell

// shade.glsl (for its Sample) declares this; the cells are lit the way method templates lights.
vec3 scatteredLight(int light, Sample s) { return scatter(s, light); }

#ifdef DIAPHANE_SHADOW_GRID
layout(binding = 22) uniform sampler3D uShadowGrid;  // R32F transmittance cells

float shadowGridAt(vec3 voxel) {
    const ivec3 dims = textureSize(uShadowGrid, 0);
    const float cs = float(uBuild.z);
    const float centre = 0.5 * (cs - 1.0);
    ivec3 i0, i1;
    vec3 f;
    for (int a = 0; a < 3; ++a) {
        const float u = (voxel[a] - centre) / cs;
        if (!(u >= -1.0 && u <= float(dims[a]))) return 1.0;  // outside (or NaN)
        const float x = clamp(u, 0.0, float(dims[a] - 1));
        const int lo = min(int(x), dims[a] - 1);
        i0[a] = lo;
        i1[a] = min(lo + 1, dims[a] - 1);
        f[a] = x - float(lo);
    }
    float r = 0.0;
    for (int n = 0; n < 8; ++n) {
        const ivec3 c = ivec3((n & 1) != 0 ? i1.x : i0.x, (n & 2) != 0 ? i1.y : i0.y,
                              (n & 4) != 0 ? i1.z : i0.z);
        const float w = ((n & 1) != 0 ? f.x : 1.0 - f.x) * ((n & 2) != 0 ? f.y : 1.0 - f.y) *
                        ((n & 4) != 0 ? f.z : 1.0 - f.z);
        r += w * texelFetch(uShadowGrid, c, 0).r;
    }
    return r;
}
#endif

void main() {
    const ivec3 c = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(c, uCells.xyz))) return;
    const int ds = uCells.w;
    const ivec3 lo = max(c * ds - 1, ivec3(0));
    const ivec3 hi = min(c * ds + ds, uDims.xyz - 1);
    float bestSigma = 0.0;
    ivec3 best = ivec3(0);
    Optics bestOptics;
    bestOptics.sigmaT = 0.0;
    bestOptics.color = vec3(0.0);
    bestOptics.material = -1;
    for (int k = lo.z; k <= hi.z; ++k)
        for (int j = lo.y; j <= hi.y; ++j)
            for (int v = lo.x; v <= hi.x; ++v) {
                const Optics o = lookup(voxelScalar(ivec3(v, j, k)));
                if (o.sigmaT > bestSigma) {
                    bestSigma = o.sigmaT;
                    best = ivec3(v, j, k);
                    bestOptics = o;
                }
            }
    if (!(bestSigma > 0.0)) {
        imageStore(uLightVolumeOut, c, vec4(0.0));
        return;
    }
    Sample s;
    s.voxel = cellCentre(c, ds);
    s.world = (uWorldFromVoxel * vec4(s.voxel, 1.0)).xyz;
    s.toEye = vec3(0.0, 0.0, 1.0);
    s.albedo = bestOptics.color * color(vec3(best));
    s.material = bestOptics.material;
    s.rayT = 1.0;
    const vec3 sc = scatter(s, uBuild.x);
    vec3 f;
    for (int ch = 0; ch < 3; ++ch) f[ch] = s.albedo[ch] > 1e-6 ? sc[ch] / s.albedo[ch] : 0.0;
    imageStore(uLightVolumeOut, c, vec4(f, 1.0));
}
