// LightVolume::factor on the GPU: the cached template factor F of a light at continuous voxel
// coordinates. Each light's cells sit in an RGBA16F texture (GpuLightVolume) holding F x v in
// rgb and v in alpha, v = 1 for a cell with material; cell c's centre is voxel
// c x ds + (ds - 1) / 2, clamped at the edges. The filtered fetch divided by its alpha weighs
// the evaluated cells alone, as the CPU does; where none is near, F = 1.
#include "constants.glsl"

layout(binding = 6) uniform sampler3D uLightVolume[kMaxLights];
layout(location = 3) uniform float uLightVolumeDownsample;  // voxels per cell along each axis

vec3 lightVolumeFactor(vec3 voxel, int light) {
    const float ds = uLightVolumeDownsample;
    const vec3 cell = (voxel - 0.5 * (ds - 1.0)) / ds;
    const vec3 dims = vec3(textureSize(uLightVolume[light], 0));
    const vec4 f = texture(uLightVolume[light], (cell + 0.5) / dims);
    return f.a > 0.0 ? f.rgb / f.a : vec3(1.0);
}
