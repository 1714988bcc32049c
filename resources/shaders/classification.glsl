// Classification::lookup on the GPU: the same 4096-entry table, the same index arithmetic and
// the same linear interpolation of sigma_t and colour (texelFetch, not the texture unit's
// filter, so GPU and CPU classify identically); nearest material.
#include "constants.glsl"

layout(std140, binding = 3) uniform ClassificationBlock {
    vec4 uTable;  // x: scalar of entry 0, y: entries per scalar unit
};
layout(binding = 2) uniform sampler1D uOpticsTable;     // rgb: scattering albedo, a: sigma_t /mm
layout(binding = 3) uniform isampler1D uMaterialTable;  // dominant material, -1 for none

struct Optics {
    float sigmaT;  // extinction per millimetre
    vec3 color;    // scattering albedo, linear RGB, before the data colour
    int material;  // dominant material, -1 when none
};

// Continuous table position of a scalar, clamped to the table.
float tableIndex(float scalar) {
    return clamp((scalar - uTable.x) * uTable.y, 0.0, float(kTableSize - 1));
}

Optics lookup(float scalar) {
    const float x = tableIndex(scalar);
    const int i = int(x);
    const int j = min(i + 1, kTableSize - 1);
    const float f = x - float(i);
    const vec4 a = texelFetch(uOpticsTable, i, 0);
    const vec4 b = texelFetch(uOpticsTable, j, 0);
    Optics o;
    o.sigmaT = a.a + f * (b.a - a.a);
    o.color = a.rgb + f * (b.rgb - a.rgb);
    o.material = texelFetch(uMaterialTable, f < 0.5 ? i : j, 0).r;
    return o;
}
