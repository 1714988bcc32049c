#version 450 core
// Min and max scalar per block of the volume, as BlockGrid: each block's range also covers the
// voxels one beyond its faces, because trilinear samples inside the block read them. Runs once
// per volume upload.
#include "volume.glsl"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(rg32f, binding = 0) uniform writeonly image3D uBlockRanges;

void main() {
    const ivec3 b = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(b, uBlockDims.xyz))) return;
    const int bs = uBlockDims.w;
    const ivec3 lo = max(b * bs - 1, ivec3(0));
    const ivec3 hi = min((b + 1) * bs + 1, uDims.xyz - 1);
    float mn = voxelScalar(lo), mx = mn;
    for (int k = lo.z; k <= hi.z; ++k)
        for (int j = lo.y; j <= hi.y; ++j)
            for (int i = lo.x; i <= hi.x; ++i) {
                const float v = voxelScalar(ivec3(i, j, k));
                mn = min(mn, v);
                mx = max(mx, v);
            }
    imageStore(uBlockRanges, b, vec4(mn, mx, 0.0, 0.0));
}
