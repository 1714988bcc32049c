#version 450 core
// Method shadow: S is the transmittance to the light along a shadow ray (exact single
// scattering).
#include "raycast.glsl"
#include "shadow.glsl"

vec3 scatteredLight(int light, Sample s) {
    return s.albedo * transmittanceToLight(s.world, light, uStep.y);
}
