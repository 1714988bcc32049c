#version 450 core
// Method unlit: S = 1, every light reaches every sample.
#include "raycast.glsl"

vec3 scatteredLight(int light, Sample s) { return s.albedo; }
