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
layout(rg32f, binding = 3) uniform image2D uRayCursor;    // x: segment start a, y: lattice n

layout(location = 0) out vec4 fragColor;

struct RayState {
    vec3 C;   // colour so far
    float T;  // transmittance so far
    float a;  // start of the next segment, mm along the ray
    int n;    // index of the next lattice point
};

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
            const int k = tExit > next ? int(floor((tExit - next) / ds)) : -1;
            s.a = k >= 0 ? t0 + (jitter + float(s.n + k)) * ds : b;
            s.n += k >= 0 ? k + 1 : 1;
            continue;
        }
        if (cutAway(p)) {  // the scissors took it: as if empty
            s.a = b;
            ++s.n;
            continue;
        }
        const Optics optics = opticsAt(p);
        countSample();
        if (optics.sigmaT > 0.0) {
            const vec3 world = ray.origin + tm * ray.direction;
            const Sample smp = Sample(p, world, -ray.direction, optics.color * color(p),
                                      optics.material, s.T);
            composite(s.C, s.T, optics.sigmaT * (b - s.a), shade(smp));
        }
        s.a = b;
        ++s.n;
    }
    return true;
}

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    RayState s = RayState(vec3(0.0), 1.0, 0.0, 0);
    if (uPass > 0) {
        const vec4 c = imageLoad(uRayColor, pixel);
        const vec2 cursor = imageLoad(uRayCursor, pixel).xy;
        s = RayState(c.rgb, c.a, cursor.x, int(cursor.y));
    }
    const float jitter = uImage.z != 0 ? pixelJitter(pixel) : 0.5;
    if (!castRay(rayThrough(vec2(pixel) + 0.5), jitter, s)) countUnfinishedRay();
    imageStore(uRayColor, pixel, vec4(s.C, s.T));
    imageStore(uRayCursor, pixel, vec4(s.a, float(s.n), 0.0, 0.0));
    if (loopsWereCut()) reportLoopsCut();
    fragColor = vec4(s.C, 1.0 - s.T);
}
