#version 450 core
// Method templates: the scatterer-template estimate of the in-scattered light (METHOD.md §4),
// which carries the albedo and colour bleeding itself.
#include "raycast.glsl"
#include "templates.glsl"

vec3 scatteredLight(int light, Sample s) { return scatter(s, light); }
