// CpuRayCaster::shade: light scattered toward the eye at a sample, per unit opacity:
// albedo x ambient plus, per light, radiance x scatteredLight (METHOD.md §7). Each method's
// stage file defines scatteredLight: albedo x S, or the template estimate.
#include "lights.glsl"
#include "work.glsl"

struct Sample {
    vec3 voxel;    // voxel coordinates
    vec3 world;    // world, mm
    vec3 toEye;    // world, unit
    vec3 albedo;   // scattering albedo with the data colour, linear RGB
    int material;  // dominant material, -1 for none
    float rayT;    // the ray's transmittance before this sample
};

vec3 scatteredLight(int light, Sample s);

vec3 shade(Sample s) {
    vec3 result = s.albedo * uAmbient.rgb;
    for (int i = 0; i < uLightCount.x; ++i) {
        spend(1);
        result += radianceAt(i, s.world) * scatteredLight(i, s);
    }
    return result;
}
