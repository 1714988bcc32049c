// FluenceSolver::sample on the GPU: S = T + S_c of a light at continuous voxel coordinates.
// T: the transmittance grid (R32F, cell c's centre at voxel c x cs + (cs - 1) / 2, 1 outside
// the grid as TransmittanceGrid::sample) read one grid cell toward the light, times the
// transmittance of that segment marched at two steps per voxel, so surfaces thinner than a cell
// stay sharp (FluenceSolver::transmittanceAt). S_c: one filtered fetch of the premultiplied
// collided grid (GpuFluence) divided by its alpha, 0 where no cell near holds medium.
#include "classification.glsl"
#include "constants.glsl"
#include "label.glsl"
#include "lights.glsl"
#include "ray_box.glsl"
#include "volume.glsl"
#include "work.glsl"

layout(binding = 6) uniform sampler3D uFluenceTransmittance[kMaxLights];
layout(binding = 14) uniform sampler3D uFluenceCollided[kMaxLights];
layout(location = 3) uniform float uFluenceTransmittanceCell;  // voxels per cell
layout(location = 4) uniform vec3 uFluenceCollidedCell;        // voxels per cell, per axis

float fluenceGridTransmittance(vec3 voxel, int light) {
    const float cs = uFluenceTransmittanceCell;
    const vec3 u = (voxel - 0.5 * (cs - 1.0)) / cs;
    const vec3 dims = vec3(textureSize(uFluenceTransmittance[light], 0));
    if (any(lessThan(u, vec3(-1.0))) || any(greaterThan(u, dims))) return 1.0;
    return texture(uFluenceTransmittance[light], (clamp(u, vec3(0.0), dims - 1.0) + 0.5) / dims).r;
}

float fluenceTransmittance(vec3 voxel, vec3 world, int light) {
    const vec3 dv = mat3(uVoxelFromWorld) * toLight(light, world);  // voxels per mm
    const float largest = max(abs(dv.x), max(abs(dv.y), abs(dv.z)));
    if (!(largest > 0.0)) return fluenceGridTransmittance(voxel, light);
    const float cs = uFluenceTransmittanceCell;
    float t0, t1;
    if (!clipToBox(voxel, dv, vec3(-0.5), vec3(uDims.xyz) - 0.5, t0, t1)) t1 = 0.0;
    const float cell = cs / largest;  // one grid cell along the major axis, mm
    const float len = min(min(cell, max(t1, 0.0)), distanceFrom(light, world));
    const int steps = int(2.0 * cs);
    float tau = 0.0;
    for (int k = 0; k < steps; ++k) {
        spend(1);
        tau += opticsAt(voxel + ((float(k) + 0.5) / float(steps) * len) * dv).sigmaT;
    }
    tau *= len / float(steps);
    const float beyond = len < cell ? 1.0 : fluenceGridTransmittance(voxel + len * dv, light);
    return beyond * exp(-tau);
}

vec3 fluenceCollided(vec3 voxel, int light) {
    const vec3 f = uFluenceCollidedCell;
    const vec3 cell = (voxel - 0.5 * (f - 1.0)) / f;
    const vec3 dims = vec3(textureSize(uFluenceCollided[light], 0));
    const vec4 c = texture(uFluenceCollided[light], (clamp(cell, vec3(0.0), dims - 1.0) + 0.5) / dims);
    return c.a > 0.0 ? c.rgb / c.a : vec3(0.0);
}

vec3 fluenceFactor(vec3 voxel, vec3 world, int light) {
    return vec3(fluenceTransmittance(voxel, world, light)) + fluenceCollided(voxel, light);
}
