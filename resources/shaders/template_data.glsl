// The scatterer templates on the GPU (GpuTemplates): per material its templates and the
// material's optics, per template its photons, each photon in the paper's 32-bit packing
// (PackedTemplate) and, for settings.packedTemplates = false, as floats, so GPU and CPU read
// the very same photons. The per-frame switches mirror RenderSettings' template fields.
#include "constants.glsl"

struct GpuMaterial {
    int firstTemplate;  // index into uTemplates
    int templateCount;  // 0: no templates (absent or invisible material)
    float scaleMm;      // mm per mean free path (TemplateEstimator::templateScaleMm)
    float opacity;      // per reference step
    float refractiveIndex;
    float pad0, pad1, pad2;
};
struct GpuTemplate {
    uint firstPhoton;
    uint photonCount;
    float positionScale;  // PackedTemplate::positionScale, mean free paths
    float energyScale;    // PackedTemplate::energyScale
};

layout(std430, binding = 1) readonly buffer TemplateMaterialsBlock {
    GpuMaterial uMaterials[];
};
layout(std430, binding = 2) readonly buffer TemplatesBlock {
    GpuTemplate uTemplates[];
};
layout(std430, binding = 3) readonly buffer PackedPhotonsBlock {
    uint uPackedPhotons[];
};
layout(std430, binding = 4) readonly buffer FloatPhotonsBlock {
    vec4 uFloatPhotons[];  // xyz: offset in mean free paths, w: energy
};
layout(std140, binding = 4) uniform TemplateBlock {
    ivec4 uTemplateSwitches;  // x: thin-part steps, y: templates per sample, z: packed photons,
                              // w: boundary handling
    vec4 uTemplateParams;     // x: early photon threshold, y: 1 = multiple-scattering gain,
                              // z: materials in uMaterials
    vec4 uRotations[kRotations];  // xy: cos, sin of the per-cell rotation about the light
};

struct Photon {
    vec3 offset;   // mean free paths from the template centre
    float energy;  // fraction of the initial energy absorbed here
};

// PackedTemplate::unpack: x, y, z as signed 8-bit fractions of positionScale, the energy as 8
// bits of sqrt(energy / energyScale).
Photon unpack(uint w, GpuTemplate t) {
    Photon p;
    for (int a = 0; a < 3; ++a) {
        p.offset[a] = float(bitfieldExtract(int(w), 8 * a, 8)) / 127.0 * t.positionScale;
    }
    const float e = float(w >> 24) / 255.0;
    p.energy = e * e * t.energyScale;
    return p;
}

Photon photon(GpuTemplate t, uint i) {
    if (uTemplateSwitches.z != 0) return unpack(uPackedPhotons[t.firstPhoton + i], t);
    const vec4 f = uFloatPhotons[t.firstPhoton + i];
    return Photon(f.xyz, f.w);
}
