// CpuRayCaster::transmittanceToLight: exp(-optical depth) from a world point to a light,
// midpoint rule over steps of dsMm, stopping at the light (point lights) or once the light is
// gone (optical depth past kShadowMaxOpticalDepth).
#include "classification.glsl"
#include "label.glsl"
#include "lights.glsl"
#include "ray_box.glsl"
#include "volume.glsl"
#include "work.glsl"

float transmittanceToLight(vec3 world, int light, float dsMm) {
    const vec3 o = (uVoxelFromWorld * vec4(world, 1.0)).xyz;
    const vec3 d = mat3(uVoxelFromWorld) * toLight(light, world);
    float t0, t1;
    if (!clipToBox(o, d, vec3(-0.5), vec3(uDims.xyz) - 0.5, t0, t1)) return 1.0;
    t1 = min(t1, distanceFrom(light, world));
    float tau = 0.0;
    for (int n = 0; n < kMaxSegments; ++n) {
        const float a = t0 + float(n) * dsMm;
        if (!(a < t1 && tau < kShadowMaxOpticalDepth)) break;
        const float b = min(a + dsMm, t1);
        spend(1);
        tau += opticsAt(o + (0.5 * (a + b)) * d).sigmaT * (b - a);
    }
    return exp(-tau);
}
