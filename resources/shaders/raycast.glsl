// Front-to-back ray casting, one ray per pixel: the GPU twin of CpuRayCaster::castRay. The
// target stores the image top-down, so gl_FragCoord.y is the CPU's pixel row. A ray may span
// several passes (work.glsl): its colour, transmittance and place on the lattice are kept in
// two images between passes.
#include "camera.glsl"
#include "classification.glsl"
#include "clipping.glsl"
#include "compositing.glsl"
#include "cut.glsl"
#include "empty_space.glsl"
#include "label.glsl"
#include "primary_ray.glsl"
#include "random.glsl"
#include "ray_box.glsl"
#include "shade.glsl"
#include "stats.glsl"
#include "work.glsl"

layout(rgba32f, binding = 2) uniform image2D uRayColor;   // rgb: C, a: T
// x: segment start a, y: lattice n, z: the last empty midpoint (or -1), w: the last split sigma_t
layout(rgba32f, binding = 3) uniform image2D uRayCursor;

layout(location = 0) out vec4 fragColor;

struct RayState {
    vec3 C;   // colour so far
    float T;  // transmittance so far
    float a;  // start of the next segment, mm along the ray
    int n;    // index of the next lattice point
    float e;  // the midpoint of the last segment sampled empty, if the last; else -1
    float dense;  // sigma_t of the last segment if it was split into parts; else 0
};

#ifdef FLUENCE_PARTS
// Composites [from, to] in `parts` parts, each classified and shaded at its midpoint.
void compositeParts(Ray ray, vec3 o, vec3 d, float from, float to, int parts, inout vec3 C,
                    inout float T) {
    for (int k = 0; k < parts; ++k) {
        const float pa = from + (to - from) * float(k) / float(parts);
        const float pb = from + (to - from) * float(k + 1) / float(parts);
        const float pt = 0.5 * (pa + pb);
        const vec3 q = o + pt * d;
        const Optics op = opticsAt(q);
        countSample();
        if (!(op.sigmaT > 0.0)) continue;
        const vec3 world = ray.origin + pt * ray.direction;
        const Sample smp = Sample(q, world, -ray.direction, op.color * color(q), op.material, T);
        composite(C, T, op.sigmaT * (pb - pa), shade(smp));
    }
}
#endif

// Marches from the state's segment until the ray ends or the pass's work is spent; true when
// the ray is finished.
bool castRay(Ray ray, float jitter, inout RayState s) {
    vec3 o, d;
    float t0, t1;
    if (!primaryRayInVolume(ray, o, d, t0, t1)) return true;
    const float ds = uStep.x;
    if (uPass == 0) {
        // Segments between lattice points t0 + (jitter + n) ds, each sampled at its midpoint
        // and weighted by its own length: a homogeneous medium gives exactly exp(-sigma_t L).
        s.a = t0;
        s.n = t0 + jitter * ds > t0 ? 0 : 1;
    }
    while (s.a < t1) {
        if (uSwitches.y != 0 && s.T < kTerminationTransmittance) return true;
        if (outOfWork()) return false;
        spend(1);
        const float next = t0 + (jitter + float(s.n)) * ds;
        const float b = min(next, t1);
        const float tm = 0.5 * (s.a + b);
        const vec3 p = o + tm * d;
        const ivec3 block = blockAt(p);
        if (uSwitches.x != 0 && !blockVisible(block)) {
            // Jump to the last lattice point before the block's exit.
            const float tExit = blockExit(o, d, block, t1);
            countSkippedBlock();
            s.e = -1.0;
            s.dense = 0.0;
            const int k = tExit > next ? int(floor((tExit - next) / ds)) : -1;
            s.a = k >= 0 ? t0 + (jitter + float(s.n + k)) * ds : b;
            s.n += k >= 0 ? k + 1 : 1;
            continue;
        }
        if (cutAway(p)) {  // the scissors took it: as if empty
            s.e = -1.0;
            s.dense = 0.0;
            s.a = b;
            ++s.n;
            continue;
        }
        const Optics optics = opticsAt(p);
        countSample();
#ifdef FLUENCE_PARTS
        // As CpuRayCaster::castRay for method fluence: an optically thick segment in parts,
        // from the midpoint of an empty segment before it, and the near half of an empty
        // segment after it.
        if (optics.sigmaT > 0.0) {
            const float back = s.e >= 0.0 ? s.e : s.a;
            const int parts = fluenceParts(optics.sigmaT * (b - back));
            s.e = -1.0;
            s.dense = parts > 1 ? optics.sigmaT : 0.0;
            if (parts > 1) {
                compositeParts(ray, o, d, back, b, parts, s.C, s.T);
            } else {
                const vec3 world = ray.origin + tm * ray.direction;
                const Sample smp = Sample(p, world, -ray.direction, optics.color * color(p),
                                          optics.material, s.T);
                composite(s.C, s.T, optics.sigmaT * (b - s.a), shade(smp));
            }
        } else {
            if (s.dense > 0.0) {
                compositeParts(ray, o, d, s.a, tm, fluenceParts(s.dense * (tm - s.a)), s.C, s.T);
            }
            s.dense = 0.0;
            s.e = tm;
        }
#else
        if (optics.sigmaT > 0.0) {
            const vec3 world = ray.origin + tm * ray.direction;
            const Sample smp = Sample(p, world, -ray.direction, optics.color * color(p),
                                      optics.material, s.T);
            composite(s.C, s.T, optics.sigmaT * (b - s.a), shade(smp));
        }
#endif
        s.a = b;
        ++s.n;
    }
    return true;
}

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    RayState s = RayState(vec3(0.0), 1.0, 0.0, 0, -1.0, 0.0);
    if (uPass > 0) {
        const vec4 c = imageLoad(uRayColor, pixel);
        const vec4 cursor = imageLoad(uRayCursor, pixel);
        s = RayState(c.rgb, c.a, cursor.x, int(cursor.y), cursor.z, cursor.w);
    }
    const float jitter = uImage.z != 0 ? pixelJitter(pixel) : 0.5;
    if (!castRay(rayThrough(vec2(pixel) + 0.5), jitter, s)) countUnfinishedRay();
    imageStore(uRayColor, pixel, vec4(s.C, s.T));
    imageStore(uRayCursor, pixel, vec4(s.a, float(s.n), s.e, s.dense));
    if (loopsWereCut()) reportLoopsCut();
    fragColor = vec4(s.C, 1.0 - s.T);
}
