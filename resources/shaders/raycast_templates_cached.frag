#version 450 core
// Method templates-cached: S is the template factor read from the light volume with one
// filtered fetch (light_volume.glsl), computed on the CPU by core's LightVolume, as
// CpuRayCaster::shade does for Method::TemplatesCached.
#include "light_volume.glsl"
#include "raycast.glsl"

vec3 scatteredLight(int light, Sample s) { return s.albedo * lightVolumeFactor(s.voxel, light); }
