// CpuRayCaster::phong: Blinn-Phong on the scalar gradient, blended with S = 1 where the gradient
// is weak (kGradientLow..kGradientHigh, scalar units per mm) so homogeneous interiors do not
// shade by noise. The normal faces the eye.
#include "constants.glsl"
#include "label.glsl"

float phong(vec3 voxel, vec3 toLight, vec3 toEye) {
    const vec3 g = mat3(uWorldFromVoxelGradient) * shadingGradient(voxel);
    const float mag = length(g);
    const float w = smoothstep(kGradientLow, kGradientHigh, mag);
    if (w <= 0.0) return 1.0;
    vec3 n = -g / mag;
    if (dot(n, toEye) < 0.0) n = -n;
    const float diffuse = max(0.0, dot(n, toLight));
    const vec3 h = normalize(toLight + toEye);
    const float spec = pow(max(0.0, dot(n, h)), kPhongShininess);
    const float s = kPhongDiffuse * diffuse + kPhongSpecular * spec;
    return (1.0 - w) + w * s;
}
