#version 450 core
// core/TransmittanceSweep.h's sweepTransmittance on the GPU (without the first-collision
// source): the uncollided transmittance T toward one light on a grid of cells, written to an
// R32F image that the ray caster then reads as a filtered texture, with no read-back.
//
// A directional light is swept slice by slice from its side along the voxel axis closest to it,
// one dispatch per slice (the host puts an image barrier between them): each cell continues T
// of the point one slice toward the light, bilinear in the previous slice with the part of the
// tube that comes from beyond a side face bringing the unattenuated 1, through the optical
// depth of the segment between them at 2 * uSweep.w midpoints. A point light takes one shadow
// ray per cell (shadow.glsl), in one dispatch.
#include "cells.glsl"
#include "shadow.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(r32f, binding = 0) uniform coherent image3D uTransmittance;

layout(location = 3) uniform ivec4 uGrid;   // xyz: cells, w: voxels per cell
layout(location = 4) uniform ivec4 uSweep;  // x: axis (-1: point light), y: slice, z: upstream
                                            // slice (-1: none), w: samples per half segment
layout(location = 5) uniform vec4 uToLight;  // xyz: voxels per mm toward the light, w: step mm
layout(location = 6) uniform float uReferenceStepMm;  // the point light's shadow-ray step

float sweptCell(ivec3 c, int axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const vec3 p = cellCentre(c, uGrid.w);
    const vec3 dv = uToLight.xyz;
    const float stepMm = uToLight.w;
    float t0, t1;
    if (!clipToBox(p, dv, vec3(-0.5), vec3(uDims.xyz) - 0.5, t0, t1)) t1 = 0.0;
    const float len = min(stepMm, max(t1, 0.0));
    const int samples = 2 * uSweep.w;
    float tau = 0.0;
    for (int k = 0; k < samples; ++k) {
        tau += opticsAt(p + ((float(k) + 0.5) / float(samples) * len) * dv).sigmaT;
    }
    tau *= len / float(samples);
    float upstream = 1.0;
    if (t1 > stepMm && uSweep.z >= 0) {
        const vec3 q = p + stepMm * dv;
        const float cs = float(uGrid.w);
        const int other[2] = int[2](u, w);
        int lo[2], hi[2];
        float f[2];
        float outside = 0.0;
        for (int k = 0; k < 2; ++k) {
            const int ax = other[k];
            const float x = (q[ax] - 0.5 * (cs - 1.0)) / cs;
            const float last = float(uGrid[ax] - 1);
            const float faceHi = (float(uDims[ax]) - 0.5 - 0.5 * (cs - 1.0)) / cs;
            const float border = clamp(max(-x, x + 0.5 - faceHi), 0.0, 1.0);
            outside = 1.0 - (1.0 - outside) * (1.0 - border);
            const float xc = clamp(x, 0.0, last);
            lo[k] = min(int(xc), uGrid[ax] - 1);
            hi[k] = min(lo[k] + 1, uGrid[ax] - 1);
            f[k] = xc - float(lo[k]);
        }
        float inside = 0.0;
        for (int k = 0; k < 4; ++k) {
            ivec3 v;
            v[axis] = uSweep.z;
            v[u] = (k & 1) != 0 ? hi[0] : lo[0];
            v[w] = (k & 2) != 0 ? hi[1] : lo[1];
            const float wu = (k & 1) != 0 ? f[0] : 1.0 - f[0];
            const float ww = (k & 2) != 0 ? f[1] : 1.0 - f[1];
            inside += wu * ww * imageLoad(uTransmittance, v).r;
        }
        upstream = inside + (1.0 - inside) * outside;
    }
    return upstream * exp(-tau);
}

void main() {
    const int axis = uSweep.x;
    ivec3 c;
    if (axis < 0) {
        c = ivec3(gl_GlobalInvocationID);
        if (any(greaterThanEqual(c, uGrid.xyz))) return;
        const vec3 world = (uWorldFromVoxel * vec4(cellCentre(c, uGrid.w), 1.0)).xyz;
        imageStore(uTransmittance, c, vec4(transmittanceToLight(world, 0, uReferenceStepMm)));
        return;
    }
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    if (int(gl_GlobalInvocationID.x) >= uGrid[u] || int(gl_GlobalInvocationID.y) >= uGrid[w]) {
        return;
    }
    c[axis] = uSweep.y;
    c[u] = int(gl_GlobalInvocationID.x);
    c[w] = int(gl_GlobalInvocationID.y);
    imageStore(uTransmittance, c, vec4(sweptCell(c, axis)));
}
