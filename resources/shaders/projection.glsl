// Methods mip and minip, the GPU twin of core's IntensityProjection: the largest (smallest)
// scalar among the primary ray's samples (the CPU's lattice, clipping and scissors; no
// skipping, no early termination), shown in its classified colour with the opacity of a
// reference step. The stage file defines PROJECT_MAXIMUM (1: maximum, 0: minimum). A ray may
// span several passes (work.glsl): the best sample so far and the place on the lattice are kept
// in two images between passes.
#include "camera.glsl"
#include "classification.glsl"
#include "clipping.glsl"
#include "compositing.glsl"
#include "cut.glsl"
#include "primary_ray.glsl"
#include "random.glsl"
#include "ray_box.glsl"
#include "stats.glsl"
#include "work.glsl"

layout(rgba32f, binding = 2) uniform image2D uRayColor;  // xyz: voxel of the best sample, w: value
layout(rgba32f, binding = 3) uniform image2D uRayCursor;  // x: segment start a, y: lattice n

layout(location = 0) out vec4 fragColor;

// A voxel x this far below the box marks "no sample yet".
const float kNoSample = -1.0e30;

struct ProjectionState {
    vec3 voxel;   // where the best value was sampled (x = kNoSample: nowhere yet)
    float value;  // the best value
    float a;      // start of the next segment, mm along the ray
    int n;        // index of the next lattice point
};

bool better(float v, float best) { return PROJECT_MAXIMUM != 0 ? v > best : v < best; }

// Marches from the state's segment until the ray ends or the pass's work is spent; true when
// the ray is finished.
bool project(Ray ray, float jitter, inout ProjectionState s) {
    vec3 o, d;
    float t0, t1;
    if (!primaryRayInVolume(ray, o, d, t0, t1)) return true;
    const float ds = uStep.x;
    if (uPass == 0) {
        s.a = t0;
        s.n = t0 + jitter * ds > t0 ? 0 : 1;
    }
    while (s.a < t1) {
        if (outOfWork()) return false;
        spend(1);
        const float next = t0 + (jitter + float(s.n)) * ds;
        const float b = min(next, t1);
        const vec3 p = o + (0.5 * (s.a + b)) * d;
        if (!cutAway(p)) {
            const float v = scalar(p);
            countSample();
            if (s.voxel.x == kNoSample || better(v, s.value)) {
                s.voxel = p;
                s.value = v;
            }
        }
        s.a = b;
        ++s.n;
    }
    return true;
}

vec4 projectionColor(ProjectionState s) {
    if (s.voxel.x == kNoSample) return vec4(0.0);
    const Optics o = lookup(s.value);
    const float alpha = opacityOfDepth(o.sigmaT * uStep.z);
    return vec4(alpha * o.color * color(s.voxel), alpha);
}

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    ProjectionState s = ProjectionState(vec3(kNoSample), 0.0, 0.0, 0);
    if (uPass > 0) {
        const vec4 best = imageLoad(uRayColor, pixel);
        const vec2 cursor = imageLoad(uRayCursor, pixel).xy;
        s = ProjectionState(best.xyz, best.w, cursor.x, int(cursor.y));
    }
    const float jitter = uImage.z != 0 ? pixelJitter(pixel) : 0.5;
    if (!project(rayThrough(vec2(pixel) + 0.5), jitter, s)) countUnfinishedRay();
    imageStore(uRayColor, pixel, vec4(s.voxel, s.value));
    imageStore(uRayCursor, pixel, vec4(s.a, float(s.n), 0.0, 0.0));
    if (loopsWereCut()) reportLoopsCut();
    fragColor = projectionColor(s);
}
