#version 450 core
// Method phong: S is the gradient Blinn-Phong term.
#include "phong.glsl"
#include "raycast.glsl"

vec3 scatteredLight(int light, Sample s) {
    return s.albedo * phong(s.voxel, toLight(light, s.world), s.toEye);
}
