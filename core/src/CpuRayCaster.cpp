#include "core/CpuRayCaster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/Error.h"
#include "core/IntensityProjection.h"
#include "core/LabelOptics.h"
#include "core/Parallel.h"
#include "core/PixelJitter.h"
#include "core/ShadowRay.h"

namespace diaphane {
namespace {

constexpr int kTileSize = 16;
constexpr double kInf = std::numeric_limits<double>::infinity();

float smoothstep(float a, float b, float x) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

}  // namespace

float CpuRayCaster::transmittanceToLight(glm::dvec3 world, const Light& light, double ds) const {
    return shadowTransmittance(p_.sampler(), p_.classification(), p_.voxelFromWorld(), world, light,
                               ds);
}

float CpuRayCaster::phong(glm::vec3 voxel, glm::dvec3 toLight, glm::dvec3 toEye) const {
    // The sampler's gradient is per mm along the voxel axes; worldFromVoxelLinear_ is
    // direction * diag(spacing), so dividing by the spacing first leaves the rotation alone.
    const VolumeSampler& sampler = p_.sampler();
    const glm::dvec3 g = p_.worldFromVoxelLinear() *
                         (glm::dvec3(shadingGradient(sampler, p_.classification(), voxel)) /
                          glm::dvec3(sampler.spacing()));
    const double mag = glm::length(g);
    const float w = smoothstep(raycast::kGradientLow, raycast::kGradientHigh, float(mag));
    if (w <= 0.0f) return 1.0f;
    glm::dvec3 n = -g / mag;
    if (glm::dot(n, toEye) < 0.0) n = -n;
    const double diffuse = std::max(0.0, glm::dot(n, toLight));
    const glm::dvec3 h = glm::normalize(toLight + toEye);
    const double spec = std::pow(std::max(0.0, glm::dot(n, h)), double(raycast::kPhongShininess));
    const float s = float(raycast::kPhongDiffuse * diffuse + raycast::kPhongSpecular * spec);
    return (1.0f - w) + w * s;
}

glm::vec3 CpuRayCaster::shade(Method method, glm::vec3 voxel, glm::dvec3 world, glm::dvec3 toEye,
                              glm::vec3 albedo, int material, double rayT, const RenderSettings& s,
                              const TemplateEstimator* templates, const LightVolume* lightVolume,
                              const FluenceSolver* fluence, TemplateStats& stats) const {
    const Lighting& lighting = p_.lighting();
    glm::vec3 out = albedo * lighting.ambient;
    for (std::size_t li = 0; li < lighting.lights.size(); ++li) {
        const Light& light = lighting.lights[li];
        glm::vec3 scattered = albedo;
        switch (method) {
            case Method::Unlit:
                break;
            case Method::Phong:
                scattered *= phong(voxel, light.toLight(world), toEye);
                break;
            case Method::Shadow:
                scattered *=
                    transmittanceToLight(world, light, s.shadowStepFactor * p_.referenceStepMm());
                break;
            case Method::Templates:
                scattered =
                    templates->scatter(voxel, world, material, albedo, light, float(rayT), stats);
                break;
            case Method::TemplatesCached:
                scattered *= lightVolume->factor(voxel, int(li));
                break;
            case Method::Fluence:
                scattered *= fluence->sample(voxel, int(li));
                break;
            case Method::PathTrace:
                break;  // rejected in render()
            case Method::MaxIntensity:
            case Method::MinIntensity:
                break;  // castProjectionRay: no light
        }
        out += light.radianceAt(world) * scattered;
    }
    return out;
}

CpuRayCaster::RayResult CpuRayCaster::castRay(const Ray& ray, float jitter, const RenderSettings& s,
                                              const TemplateEstimator* templates,
                                              const LightVolume* lightVolume,
                                              const FluenceSolver* fluence) const {
    RayResult r{glm::vec4(0.0f), {}};
    const VolumeSampler& sampler = p_.sampler();
    const BlockGrid& blocks = p_.blocks();
    const std::vector<std::uint8_t>& blockVisible = p_.blockVisibility();
    const Classification& classification = p_.classification();
    const CutMask* cut = p_.cutMask();
    const glm::dvec3 o = glm::dvec3(p_.voxelFromWorld() * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 d = glm::dmat3(p_.voxelFromWorld()) * ray.direction;
    double t0, t1;
    if (!clipRayToVolume(o, d, sampler.dims(), t0, t1)) return r;
    // t is millimetres along the world ray in both spaces, so the world-space cut applies as is.
    if (!s.clipping.clipRay(ray.origin, ray.direction, t0, t1)) return r;
    const double ds = s.stepFactor * p_.referenceStepMm();
    const glm::ivec3 dims = sampler.dims();
    const int bs = blocks.blockSize();
    const glm::ivec3 bdims = blocks.blockDims();
    const glm::dvec3 toEye = -ray.direction;

    // Double accumulators: thousands of tiny steps must still give exp(-sigma_t L) to 1e-6.
    glm::dvec3 C(0.0);
    double T = 1.0;
    // Segments between lattice points t0 + (jitter + n) ds, each sampled at its midpoint and
    // weighted by its own length, so a homogeneous medium gives exactly exp(-sigma_t L).
    double a = t0;
    double emptyFrom = -1.0;  // the midpoint of the last segment sampled empty, if the last
    double denseSigma = 0.0;  // sigma_t of the last segment if it was split into parts
    double next = t0 + double(jitter) * ds;
    if (next <= t0) next = t0 + ds;
    while (a < t1) {
        const double b = std::min(next, t1);
        const double tm = 0.5 * (a + b);
        const glm::dvec3 p = o + tm * d;
        if (s.emptySpaceSkipping) {
            glm::ivec3 block;
            for (int ax = 0; ax < 3; ++ax) {
                const int cell = std::clamp(int(std::floor(p[ax])), 0, dims[ax] - 1);
                block[ax] = std::min(cell / bs, bdims[ax] - 1);
            }
            if (!blockVisible[std::size_t(blocks.blockIndex(block))]) {
                double tExit = t1;
                for (int ax = 0; ax < 3; ++ax) {
                    if (d[ax] == 0.0) continue;
                    const double lo = block[ax] == 0 ? -kInf : double(block[ax] * bs);
                    const double hi =
                        block[ax] == bdims[ax] - 1 ? kInf : double((block[ax] + 1) * bs);
                    const double face = d[ax] > 0.0 ? hi : lo;
                    if (std::isfinite(face)) tExit = std::min(tExit, (face - o[ax]) / d[ax]);
                }
                ++r.stats.skippedBlocks;
                emptyFrom = -1.0;
                denseSigma = 0.0;
                // Jump to the last lattice point before the block's exit; the segment that
                // crosses the exit is sampled as usual, so skipping never changes the image.
                if (tExit > next) {
                    const double n = std::floor((tExit - next) / ds);
                    a = next + n * ds;
                    next = a + ds;
                } else {
                    a = b;
                    next += ds;
                }
                continue;
            }
        }
        const glm::vec3 pv(p);
        if (cut && cut->cutAt(pv)) {  // the scissors took it: as if empty
            emptyFrom = -1.0;
            denseSigma = 0.0;
            a = b;
            next += ds;
            continue;
        }
        const Optics optics = opticsAt(sampler, classification, pv);
        ++r.stats.samples;
        // Composites [from, to] in `parts` parts, each classified and shaded at its midpoint.
        auto compositeParts = [&](double from, double to, int parts) {
            r.stats.samples += std::uint64_t(parts);
            for (int k = 0; k < parts; ++k) {
                const double pa = from + (to - from) * k / parts;
                const double pb = from + (to - from) * (k + 1) / parts;
                const double pt = 0.5 * (pa + pb);
                const glm::vec3 q(o + pt * d);
                const Optics op = opticsAt(sampler, classification, q);
                if (!(op.sigmaT > 0.0f)) continue;
                const double x = double(op.sigmaT) * (pb - pa);
                glm::vec3 c = op.color;
                if (sampler.hasColor()) c *= sampler.color(q);
                const glm::dvec3 world = ray.origin + pt * ray.direction;
                const glm::vec3 scattered =
                    shade(s.method, q, world, toEye, c, op.material, T, s, templates, lightVolume,
                          fluence, r.stats.templates);
                C += (T * -std::expm1(-x)) * glm::dvec3(scattered);
                T *= std::exp(-x);
            }
        };
        // Method fluence splits an optically thick segment into parts (fluenceParts), from the
        // midpoint of an empty segment before it, and the near half of an empty segment after
        // it: a surface in the half of a segment its midpoint misses is found by the parts.
        const bool split = s.method == Method::Fluence;
        if (optics.sigmaT > 0.0f) {
            const double back = split && emptyFrom >= 0.0 ? emptyFrom : a;
            const int parts = split ? raycast::fluenceParts(double(optics.sigmaT) * (b - back)) : 1;
            emptyFrom = -1.0;
            denseSigma = parts > 1 ? double(optics.sigmaT) : 0.0;
            if (parts > 1) {
                compositeParts(back, b, parts);
            } else {
                const double x = double(optics.sigmaT) * (b - a);
                const double alpha = -std::expm1(-x);
                glm::vec3 c = optics.color;
                if (sampler.hasColor()) c *= sampler.color(pv);
                const glm::dvec3 world = ray.origin + tm * ray.direction;
                const glm::vec3 scattered =
                    shade(s.method, pv, world, toEye, c, optics.material, T, s, templates,
                          lightVolume, fluence, r.stats.templates);
                C += (T * alpha) * glm::dvec3(scattered);
                T *= std::exp(-x);
            }
            if (s.earlyRayTermination && T < raycast::kTerminationTransmittance) break;
        } else {
            if (split && denseSigma > 0.0) {
                compositeParts(a, tm, raycast::fluenceParts(denseSigma * (tm - a)));
                if (s.earlyRayTermination && T < raycast::kTerminationTransmittance) break;
            }
            denseSigma = 0.0;
            emptyFrom = tm;
        }
        a = b;
        next += ds;
    }
    r.rgba = glm::vec4(glm::vec3(C), float(1.0 - T));
    return r;
}

CpuRayCaster::RayResult CpuRayCaster::castProjectionRay(const Ray& ray, float jitter,
                                                        const RenderSettings& s) const {
    const bool maximum = s.method == Method::MaxIntensity;
    const ProjectedSample sample = projectRay(p_, ray, s, jitter, maximum);
    return {projectionColor(p_, sample), {}};
}

Image CpuRayCaster::render(const Camera& camera, int width, int height,
                           const RenderSettings& settings, RayCastStats* stats) const {
    const MethodInfo& method = methodInfo(settings.method);
    if (!method.rayCast) {
        throw Error("the CPU ray caster does not render method '" + std::string(method.name) + "'");
    }
    Image image(width, height);
    const int tilesX = (width + kTileSize - 1) / kTileSize;
    const int tilesY = (height + kTileSize - 1) / kTileSize;
    std::vector<RayCastStats> tileStats(std::size_t(tilesX) * tilesY);
    // One snapshot of the templates for the whole frame.
    const std::shared_ptr<const TemplateSet> templateSet = p_.templates();
    std::optional<TemplateEstimator> estimator;
    if (settings.method == Method::Templates) {
        estimator.emplace(p_.sampler(), p_.classification(), *templateSet, p_.voxelFromWorld(),
                          p_.referenceStepMm(), settings);
    }
    const TemplateEstimator* est = estimator ? &*estimator : nullptr;
    // The finest light volume that is current: the coarse one while the fine one is built.
    const LightVolume* lightVolume = nullptr;
    if (method.needsLightVolume) {
        lightVolume = p_.lightVolume(settings);
        if (!lightVolume) {
            throw Error("method '" + std::string(method.name) +
                        "' needs the light volume of these settings: prepare the scene first");
        }
    }
    // The same for the solved fluence.
    const FluenceSolver* fluence = nullptr;
    if (method.needsFluence) {
        fluence = p_.fluence(settings);
        if (!fluence) {
            throw Error("method '" + std::string(method.name) +
                        "' needs the solved fluence of these settings: prepare the scene first");
        }
    }
    parallelFor(tilesX * tilesY, settings.threads, [&](int tile) {
        const int tx = tile % tilesX, ty = tile / tilesX;
        RayCastStats& st = tileStats[std::size_t(tile)];
        for (int y = ty * kTileSize; y < std::min(height, (ty + 1) * kTileSize); ++y) {
            for (int x = tx * kTileSize; x < std::min(width, (tx + 1) * kTileSize); ++x) {
                const Ray ray = camera.rayThrough(x + 0.5, y + 0.5, width, height);
                const float j = settings.jitter ? pixelJitter(x, y) : 0.5f;
                const RayResult res = method.projection
                                          ? castProjectionRay(ray, j, settings)
                                          : castRay(ray, j, settings, est, lightVolume, fluence);
                image.at(x, y) = res.rgba;
                st.samples += res.stats.samples;
                st.skippedBlocks += res.stats.skippedBlocks;
                st.templates += res.stats.templates;
            }
        }
    });
    if (stats) {
        *stats = {};
        for (const auto& t : tileStats) {
            stats->samples += t.samples;
            stats->skippedBlocks += t.skippedBlocks;
            stats->templates += t.templates;
        }
    }
    return image;
}

}  // namespace diaphane
