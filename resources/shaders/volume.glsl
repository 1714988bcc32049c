// VolumeSampler on the GPU: the scalar (and, for colour data, linear RGB) at continuous voxel
// coordinates, voxel centres at integers, clamped at the edges (clamp-to-edge textures sampled
// at (voxel + 0.5) / dims). Integer data sits in normalized textures; uScalarDecode maps a
// texel back to scalar units.
layout(std140, binding = 1) uniform VolumeBlock {
    mat4 uVoxelFromWorld;           // world mm -> voxel coordinates
    mat4 uWorldFromVoxel;           // voxel coordinates -> world mm
    mat4 uWorldFromVoxelGradient;   // upper 3x3: per-mm voxel-axis gradient -> world gradient
    ivec4 uDims;                    // xyz: voxels, w: 1 for colour data
    ivec4 uBlockDims;               // xyz: empty-space blocks, w: block size in voxels
    vec4 uScalarDecode;             // scalar = texel * x + y
    vec4 uInvTwoSpacing;            // xyz: 1 / (2 spacing), 1/mm; w: label map (label.glsl)
};
layout(binding = 0) uniform sampler3D uVolumeScalar;
layout(binding = 1) uniform sampler3D uVolumeColor;  // sRGB texture: filtered in linear RGB

bool hasColor() { return uDims.w != 0; }

float scalar(vec3 voxel) {
    const vec3 uvw = (voxel + 0.5) / vec3(uDims.xyz);
    return texture(uVolumeScalar, uvw).r * uScalarDecode.x + uScalarDecode.y;
}

// The data's linear RGB colour (white for scalar data).
vec3 color(vec3 voxel) {
    if (!hasColor()) return vec3(1.0);
    return texture(uVolumeColor, (voxel + 0.5) / vec3(uDims.xyz)).rgb;
}

// Scalar gradient per millimetre along the voxel axes: central differences one voxel apart.
vec3 gradient(vec3 voxel) {
    vec3 g = vec3(0.0);
    for (int a = 0; a < 3; ++a) {
        if (uDims[a] < 2) continue;
        vec3 lo = voxel, hi = voxel;
        lo[a] -= 1.0;
        hi[a] += 1.0;
        g[a] = (scalar(hi) - scalar(lo)) * uInvTwoSpacing[a];
    }
    return g;
}

float voxelScalar(ivec3 voxel) {
    return texelFetch(uVolumeScalar, voxel, 0).r * uScalarDecode.x + uScalarDecode.y;
}
