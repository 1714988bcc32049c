// Front-to-back ray casting, one ray per pixel: the GPU twin of CpuRayCaster::castRay. The
// target stores the image top-down, so gl_FragCoord.y is the CPU's pixel row.
#include "camera.glsl"
#include "classification.glsl"
#include "clipping.glsl"
#include "compositing.glsl"
#include "empty_space.glsl"
#include "random.glsl"
#include "ray_box.glsl"
#include "shade.glsl"
#include "stats.glsl"

layout(location = 0) out vec4 fragColor;

vec4 castRay(Ray ray, float jitter) {
    const vec3 o = (uVoxelFromWorld * vec4(ray.origin, 1.0)).xyz;
    const vec3 d = mat3(uVoxelFromWorld) * ray.direction;
    float t0, t1;
    if (!clipToBox(o, d, vec3(-0.5), vec3(uDims.xyz) - 0.5, t0, t1)) return vec4(0.0);
    if (!clipRay(ray.origin, ray.direction, t0, t1)) return vec4(0.0);
    const float ds = uStep.x;
    vec3 C = vec3(0.0);
    float T = 1.0;
    // Segments between lattice points t0 + (jitter + n) ds, each sampled at its midpoint and
    // weighted by its own length, so a homogeneous medium gives exactly exp(-sigma_t L).
    int n = t0 + jitter * ds > t0 ? 0 : 1;
    float a = t0;
    for (int guard = 0; a < t1 && guard < kMaxSegments; ++guard) {
        const float next = t0 + (jitter + float(n)) * ds;
        const float b = min(next, t1);
        const float tm = 0.5 * (a + b);
        const vec3 p = o + tm * d;
        const ivec3 block = blockAt(p);
        if (uSwitches.x != 0 && !blockVisible(block)) {
            // Jump to the last lattice point before the block's exit.
            const float tExit = blockExit(o, d, block, t1);
            countSkippedBlock();
            if (tExit > next) {
                const int k = int(floor((tExit - next) / ds));
                a = t0 + (jitter + float(n + k)) * ds;
                n += k + 1;
            } else {
                a = b;
                ++n;
            }
            continue;
        }
        const Optics optics = lookup(scalar(p));
        countSample();
        if (optics.sigmaT > 0.0) {
            const vec3 world = ray.origin + tm * ray.direction;
            const Sample s = Sample(p, world, -ray.direction, optics.color * color(p),
                                    optics.material, T);
            composite(C, T, optics.sigmaT * (b - a), shade(s));
            if (uSwitches.y != 0 && T < kTerminationTransmittance) break;
        }
        a = b;
        ++n;
    }
    return vec4(C, 1.0 - T);
}

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    const float jitter = uImage.z != 0 ? pixelJitter(pixel) : 0.5;
    fragColor = castRay(rayThrough(vec2(pixel) + 0.5), jitter);
}
