#version 450 core
// Method fluence: S = T + S_c, the solved fluence (fluence.glsl) computed on the CPU by core's
// FluenceSolver, as CpuRayCaster::shade does for Method::Fluence.
// Its rays split optically thick segments into parts (raycast.glsl, FLUENCE_PARTS).
#include "fluence.glsl"

// The parts a ray segment of this optical depth is split into (raycast::fluenceParts).
int fluenceParts(float opticalDepth) {
    const float parts = ceil(opticalDepth / kFluenceSegmentOpticalDepth);
    return parts > 1.0 ? int(min(parts, float(kFluenceMaxParts))) : 1;
}

#define FLUENCE_PARTS 1
#include "raycast.glsl"

vec3 scatteredLight(int light, Sample s) { return s.albedo * fluenceFactor(s.voxel, s.world, light); }
