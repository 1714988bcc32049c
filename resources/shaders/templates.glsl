// TemplateEstimator on the GPU, function by function (METHOD.md §4-§5): the template of the
// sample's material, its +z turned toward the light and rotated per choice cell; each photon on
// the light's side weighted by its occlusion (and the thin-part test further along the same
// line) and coloured by the albedo where it lies; photons in another material moved by the
// refractive-index ratio and reweighted by the opacity ratio, or mirrored under total internal
// reflection; early photon termination by energy x ray transmittance; the multiple-scattering
// gain of the sample's albedo. With DIAPHANE_SHADOW_GRID (the light volume's global shadow) the
// transmittance grid toward the light weighs each photon instead of the occlusion march.
#include "chandrasekhar.glsl"
#include "classification.glsl"
#include "label.glsl"
#include "lights.glsl"
#include "stats.glsl"
#include "template_data.glsl"
#include "volume.glsl"
#include "work.glsl"

#ifdef DIAPHANE_SHADOW_GRID
// The light volume's global shadow (light_volume_build.comp): TransmittanceGrid::sample.
float shadowGridAt(vec3 voxel);
#endif

struct Lookup {
    float sigmaT;
    int material;
};

struct Frame {
    vec3 voxel, world;
    int material;
    vec3 albedo;
    int light;
    float lightDistance;
    float scale;     // mm per mean free path
    vec3 t, b, l;    // world axes of the template (l toward the light)
    vec3 tv, bv, lv;  // the same, times scale, in voxel units
};

// Orthonormal basis around a unit vector (Duff et al. 2017), as in the generator.
void basis(vec3 n, out vec3 t, out vec3 b) {
    const float sign = n.z >= 0.0 ? 1.0 : -1.0;
    const float a = -1.0 / (sign + n.z);
    const float c = n.x * n.y * a;
    t = vec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = vec3(c, sign + n.y * n.y * a, -n.y);
}

// TemplateEstimator::voxelChoice: a hash of the cell, so neighbours differ without pattern.
uint voxelChoice(vec3 voxel) {
    const uvec3 c = uvec3(ivec3(floor(voxel)));
    uint h = c.x * 0x8da6b343u ^ c.y * 0xd8163841u ^ c.z * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

// Outside the volume box is empty, not the clamped edge voxel.
Lookup lookup(vec3 v) {
    if (any(lessThan(v, vec3(-0.5))) || any(greaterThan(v, vec3(uDims.xyz) - 0.5))) {
        return Lookup(0.0, -1);
    }
    const Optics o = opticsAt(v);
    return Lookup(o.sigmaT, o.material);
}

vec3 albedoAt(vec3 v) { return opticsAt(v).color * color(v); }

// Moves a photon that lies in material `there` (METHOD.md §5); d in voxel units.
void crossBoundary(vec3 voxel, int here, int there, inout vec3 d, inout float lengthMm,
                   inout float energy) {
    const float n1 = uMaterials[here].refractiveIndex, n2 = uMaterials[there].refractiveIndex;
    if (n1 > n2) {
        vec3 g = mat3(uWorldFromVoxelGradient) * shadingGradient(voxel + d);
        const vec3 dw = mat3(uWorldFromVoxel) * d;
        const float gl = length(g), dl = length(dw);
        if (gl > 0.0 && dl > 0.0) {
            g /= gl;
            const float cosIn = abs(dot(dw / dl, g));
            const float sinOut = n1 / n2 * sqrt(max(0.0, 1.0 - cosIn * cosIn));
            if (sinOut > 1.0) {  // total internal reflection: mirror at the boundary
                d = mat3(uVoxelFromWorld) * (dw - 2.0 * dot(dw, g) * g);
                return;
            }
        }
    }
    if (n1 != n2) {
        d *= n1 / n2;
        lengthMm *= n1 / n2;
    }
    const float a1 = uMaterials[here].opacity;
    if (a1 > 0.0) energy *= uMaterials[there].opacity / a1;
}

// One template's estimate; false when no photon on the light's side was read.
bool estimateOne(GpuTemplate tmpl, Frame f, float rayT, out vec3 estimate) {
    const int steps = uTemplateSwitches.x;
    const float threshold = uTemplateParams.x;
    vec3 num = vec3(0.0);
    float den = 0.0;
    for (uint i = 0u; i < tmpl.photonCount; ++i) {
        const Photon ph = photon(tmpl, i);
        if (threshold > 0.0 && den > 0.0 && ph.energy * rayT < threshold) break;
        countPhotonRead();
        spend(1);
        if (!isPointLight(f.light)) {
            if (ph.offset.z <= 0.0) continue;
        } else {
            const vec3 q = f.world + f.scale * (ph.offset.x * f.t + ph.offset.y * f.b +
                                                ph.offset.z * f.l);
            if (!(distanceFrom(f.light, q) < f.lightDistance)) continue;
        }
        vec3 d = ph.offset.x * f.tv + ph.offset.y * f.bv + ph.offset.z * f.lv;
        float lengthMm = f.scale * length(ph.offset);
        float energy = ph.energy;
        Lookup at = lookup(f.voxel + d);
        if (uTemplateSwitches.w != 0 && at.material >= 0 && at.material != f.material) {
            crossBoundary(f.voxel, f.material, at.material, d, lengthMm, energy);
            at = lookup(f.voxel + d);
        }
#ifdef DIAPHANE_SHADOW_GRID
        const float v = shadowGridAt(f.voxel + d);  // global: transmittance to the light
#else
        // Occlusion at the photon and, for the thin-part test, further along the same line.
        float tau = at.sigmaT * lengthMm;
        for (int j = 2; j <= steps && tau < kTemplateMaxOpticalDepth; ++j) {
            tau += lookup(f.voxel + float(j) * d).sigmaT * lengthMm;
            spend(1);
        }
        const float v = exp(-tau);
#endif
        const vec3 c = at.sigmaT > 0.0 ? albedoAt(f.voxel + d) : f.albedo;
        num += (energy * v) * c;
        den += energy;
    }
    if (!(den > 0.0)) return false;
    estimate = num / den;
    return true;
}

// TemplateEstimator::scatter: S_c for one light at a sample.
vec3 scatter(Sample s, int light) {
    const int m = s.material;
    if (m < 0 || m >= int(uTemplateParams.z) || uMaterials[m].templateCount == 0) return s.albedo;
    const uint choice = voxelChoice(s.voxel * float(kChoiceCellsPerVoxel));
    const vec2 rot = uRotations[(choice >> 8) % uint(kRotations)].xy;
    Frame f;
    f.voxel = s.voxel;
    f.world = s.world;
    f.material = m;
    f.albedo = s.albedo;
    f.light = light;
    f.lightDistance = distanceFrom(light, s.world);
    f.scale = uMaterials[m].scaleMm;
    f.l = toLight(light, s.world);
    vec3 t0, b0;
    basis(f.l, t0, b0);
    f.t = rot.x * t0 + rot.y * b0;
    f.b = -rot.y * t0 + rot.x * b0;
    const mat3 voxelFromWorld = mat3(uVoxelFromWorld);
    f.tv = voxelFromWorld * (f.scale * f.t);
    f.bv = voxelFromWorld * (f.scale * f.b);
    f.lv = voxelFromWorld * (f.scale * f.l);

    // Blend consecutive templates of the material (the paper's remedy for template noise).
    const uint count = uint(uMaterials[m].templateCount);
    const uint blend = uint(clamp(uTemplateSwitches.y, 1, int(count)));
    vec3 sum = vec3(0.0);
    int used = 0;
    for (uint k = 0u; k < blend; ++k) {
        const uint index = (choice % count + k) % count;
        spend(1);
        vec3 estimate;
        if (estimateOne(uTemplates[uint(uMaterials[m].firstTemplate) + index], f, s.rayT,
                        estimate)) {
            sum += estimate;
            ++used;
        }
    }
    vec3 sc = used > 0 ? sum / float(used) : s.albedo;
    if (uTemplateParams.y != 0.0) {
        for (int c = 0; c < 3; ++c) sc[c] *= multipleScatteringGain(s.albedo[c]);
    }
    return sc;
}
