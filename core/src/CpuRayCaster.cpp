#include "core/CpuRayCaster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "core/Check.h"
#include "core/Error.h"
#include "core/IntensityProjection.h"
#include "core/LabelOptics.h"
#include "core/Parallel.h"
#include "core/PixelJitter.h"
#include "core/ShadowRay.h"

namespace diaphane {
namespace {

constexpr int kTileSize = 16;
// Directional lights a ray shades inline with per-ray half vectors (more: through shade()).
constexpr std::size_t kMaxInlineLights = 4;
constexpr double kInf = std::numeric_limits<double>::infinity();
// A segment this close to the step (relative) is a whole step: the table's opacity holds.
constexpr double kWholeStep = 1e-9;

float smoothstep(float a, float b, float x) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// x^kPhongShininess by repeated squaring (the exponent is a power of two): exact up to rounding,
// without pow()'s log and exp per sample.
float specularPower(float x) {
    static_assert(raycast::kPhongShininess == 32.0f, "specularPower squares five times");
    for (int i = 0; i < 5; ++i) x *= x;
    return x;
}

// Blinn-Phong S on a world-space gradient g (scalar units per mm), blended with 1 where the
// gradient is weak; the normal faces the eye. h: the half vector normalize(toLight + toEye).
float phongFromGradient(glm::vec3 g, glm::vec3 toLight, glm::vec3 toEye, glm::vec3 h) {
    const float mag = glm::length(g);
    const float w = smoothstep(raycast::kGradientLow, raycast::kGradientHigh, mag);
    if (w <= 0.0f) return 1.0f;
    glm::vec3 n = -g / mag;
    if (glm::dot(n, toEye) < 0.0f) n = -n;
    const float diffuse = std::max(0.0f, glm::dot(n, toLight));
    const float spec = specularPower(std::max(0.0f, glm::dot(n, h)));
    const float s = raycast::kPhongDiffuse * diffuse + raycast::kPhongSpecular * spec;
    return (1.0f - w) + w * s;
}

// The block of the grid holding voxel-space point p (clamped to the grid). blockShift:
// log2 of the block size when it is a power of two (a shift instead of a division), else -1.
glm::ivec3 blockAt(const BlockGrid& blocks, glm::ivec3 dims, glm::dvec3 p, int blockShift) {
    const int bs = blocks.blockSize();
    const glm::ivec3 bdims = blocks.blockDims();
    glm::ivec3 block;
    for (int ax = 0; ax < 3; ++ax) {
        const int cell = std::clamp(int(std::floor(p[ax])), 0, dims[ax] - 1);
        block[ax] = std::min(blockShift >= 0 ? cell >> blockShift : cell / bs, bdims[ax] - 1);
    }
    return block;
}

// Where the ray o + t d leaves `block` (t, at most tEnd); the grid's outer faces reach to
// infinity, so clamped points stay in their edge block. invD: 1 / d per axis (d != 0).
double blockExitT(const BlockGrid& blocks, glm::dvec3 o, glm::dvec3 d, glm::dvec3 invD,
                  glm::ivec3 block, double tEnd) {
    const int bs = blocks.blockSize();
    const glm::ivec3 bdims = blocks.blockDims();
    double tExit = tEnd;
    for (int ax = 0; ax < 3; ++ax) {
        if (d[ax] > 0.0) {
            if (block[ax] < bdims[ax] - 1) {
                tExit = std::min(tExit, (double((block[ax] + 1) * bs) - o[ax]) * invD[ax]);
            }
        } else if (d[ax] < 0.0 && block[ax] > 0) {
            tExit = std::min(tExit, (double(block[ax] * bs) - o[ax]) * invD[ax]);
        }
    }
    return tExit;
}

}  // namespace

template <typename Sampler>
struct CpuRayCaster::View {
    const Sampler& sampler;
    const BlockGrid& blocks;
    const std::vector<std::uint8_t>& blockVisibility;
    const Classification& classification;
    const Lighting& lighting;
    const CutMask* cut;
    const glm::dmat4& voxelFromWorld;
    const glm::dmat3& worldFromVoxelLinear;
    double referenceStepMm;
};

struct CpuRayCaster::Frame {
    const RenderSettings& settings;
    const TemplateEstimator* templates = nullptr;
    const LightVolume* lightVolume = nullptr;
    const FluenceSolver* fluence = nullptr;
    /// The sampler's gradient (per mm along the voxel axes) to world space:
    /// worldFromVoxelLinear * diag(1 / spacing), which leaves the rotation alone.
    glm::mat3 gradientToWorld{1.0f};
    double stepMm = 0.0;     ///< the step ds
    bool tabulated = false;  ///< the classification's step opacities are for stepMm
    /// Every light is directional: radiance and direction are the same at every sample.
    bool directionalOnly = false;
    /// With directionalOnly: ambient + the lights' radiance, what `unlit` multiplies the albedo by.
    glm::vec3 unlitGain{0.0f};
    /// unlit, directional lights only: a sample's light is albedo x unlitGain.
    bool unlitInline = false;
    /// phong, at most kMaxInlineLights lights, all directional: castRay shades in line with the
    /// half vectors of its ray (what shade() computes per sample and light).
    bool phongInline = false;
    std::vector<glm::vec3> toLights;   ///< with phongInline: per light, as shade() rounds it
    std::vector<glm::vec3> radiances;  ///< with phongInline: per light
    const GradientVolume* gradients = nullptr;  ///< the prepared gradients (phong), or null
    int blockShift = -1;  ///< log2 of the block size when a power of two, else -1
};

float CpuRayCaster::transmittanceToLight(glm::dvec3 world, const Light& light, double ds) const {
    DIAPHANE_CHECK(p_);
    return shadowTransmittance(p_->sampler(), p_->classification(), p_->voxelFromWorld(), world,
                               light, ds);
}

template <typename Sampler>
float CpuRayCaster::phong(const Frame& frame, const View<Sampler>& view, glm::vec3 voxel,
                          glm::vec3 toLight, glm::vec3 toEye) const {
    // Single precision throughout, as the shader (phong.glsl).
    return phongFromGradient(worldGradient(frame, view, voxel), toLight, toEye,
                             glm::normalize(toLight + toEye));
}

template <typename Sampler>
glm::vec3 CpuRayCaster::worldGradient(const Frame& frame, const View<Sampler>& view,
                                      glm::vec3 voxel) const {
    if constexpr (std::is_same_v<Sampler, VolumeSampler>) {
        if (frame.gradients) {
            return frame.gradientToWorld * frame.gradients->gradient(view.sampler, voxel);
        }
    }
    return frame.gradientToWorld * shadingGradient(view.sampler, view.classification, voxel);
}

// The lighting methods other than unlit and phong read the prepared scene (a streamed frame
// has none: StreamedVolume::frame refuses them).
template <typename Sampler>
glm::vec3 CpuRayCaster::shade(const Frame& frame, const View<Sampler>& view, glm::vec3 voxel,
                              glm::dvec3 world, glm::vec3 toEye, glm::vec3 albedo, int material,
                              double rayT, TemplateStats& stats) const {
    const RenderSettings& s = frame.settings;
    if (s.method == Method::Unlit && frame.directionalOnly) return albedo * frame.unlitGain;
    const Lighting& lighting = view.lighting;
    glm::vec3 out = albedo * lighting.ambient;
    for (std::size_t li = 0; li < lighting.lights.size(); ++li) {
        const Light& light = lighting.lights[li];
        glm::vec3 scattered = albedo;
        switch (s.method) {
            case Method::Unlit:
                break;
            case Method::Phong:
                scattered *= phong(frame, view, voxel, glm::vec3(light.toLight(world)), toEye);
                break;
            case Method::Shadow:
                scattered *=
                    transmittanceToLight(world, light, s.shadowStepFactor * p_->referenceStepMm());
                break;
            case Method::Templates:
                scattered = frame.templates->scatter(voxel, world, material, albedo, light,
                                                     float(rayT), stats);
                break;
            case Method::TemplatesCached:
                scattered *= frame.lightVolume->factor(voxel, int(li));
                break;
            case Method::Fluence:
                scattered *= frame.fluence->sample(voxel, int(li));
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

template <typename Sampler>
CpuRayCaster::RayResult CpuRayCaster::castRay(const Ray& ray, float jitter, const Frame& frame,
                                              const View<Sampler>& view) const {
    const RenderSettings& s = frame.settings;
    RayResult r{glm::vec4(0.0f), {}};
    const Sampler& sampler = view.sampler;
    const BlockGrid& blocks = view.blocks;
    const std::vector<std::uint8_t>& blockVisibility = view.blockVisibility;
    const Classification& classification = view.classification;
    const CutMask* cut = view.cut;
    const glm::dvec3 o = glm::dvec3(view.voxelFromWorld * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 d = glm::dmat3(view.voxelFromWorld) * ray.direction;
    double t0, t1;
    if (!clipRayToVolume(o, d, sampler.dims(), t0, t1)) return r;
    // t is millimetres along the world ray in both spaces, so the world-space cut applies as is.
    if (!s.clipping.clipRay(ray.origin, ray.direction, t0, t1)) return r;
    const glm::dvec3 invD(d.x != 0.0 ? 1.0 / d.x : 0.0, d.y != 0.0 ? 1.0 / d.y : 0.0,
                          d.z != 0.0 ? 1.0 / d.z : 0.0);
    const double ds = frame.stepMm;
    const double invDs = 1.0 / ds;
    const glm::ivec3 dims = sampler.dims();
    double blockExit = -kInf;  // where the ray leaves the block the last sample fell in
    bool blockVisible = true;
    const glm::vec3 toEye(-ray.direction);
    std::uint64_t samples = 0, skipped = 0;  // r.stats at the end: no store per sample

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
    // phong in line: the half vectors of this ray.
    std::array<glm::vec3, kMaxInlineLights> halfVectors{};
    if (frame.phongInline) {
        for (std::size_t li = 0; li < frame.toLights.size(); ++li) {
            halfVectors[li] = glm::normalize(frame.toLights[li] + toEye);
        }
    }
    const glm::vec3 ambient = view.lighting.ambient;
    // Shades the sample at voxel q (ray parameter t) and composites it with opacity alpha.
    const auto composite = [&](glm::vec3 q, double t, glm::vec3 albedo, int material,
                               double alpha) {
        if (sampler.hasColor()) albedo *= sampler.color(q);
        glm::vec3 scattered;
        if (frame.unlitInline) {
            scattered = albedo * frame.unlitGain;
        } else if (frame.phongInline) {
            // shade()'s sums in its order, without the per-sample light and half vector.
            const glm::vec3 g = worldGradient(frame, view, q);
            scattered = albedo * ambient;
            for (std::size_t li = 0; li < frame.toLights.size(); ++li) {
                const float S = phongFromGradient(g, frame.toLights[li], toEye, halfVectors[li]);
                scattered += frame.radiances[li] * (albedo * S);
            }
        } else {
            const glm::dvec3 world = ray.origin + t * ray.direction;
            scattered = shade(frame, view, q, world, toEye, albedo, material, T, r.stats.templates);
        }
        C += (T * alpha) * glm::dvec3(scattered);
        T *= 1.0 - alpha;
    };
    // Composites [from, to] in `parts` parts, each classified and shaded at its midpoint.
    const auto compositeParts = [&](double from, double to, int parts) {
        samples += std::uint64_t(parts);
        for (int k = 0; k < parts; ++k) {
            const double pa = from + (to - from) * k / parts;
            const double pb = from + (to - from) * (k + 1) / parts;
            const double pt = 0.5 * (pa + pb);
            const glm::vec3 q(o + pt * d);
            const Optics op = opticsAt(sampler, classification, q);
            if (!(op.sigmaT > 0.0f)) continue;
            composite(q, pt, op.color, op.material, -std::expm1(-double(op.sigmaT) * (pb - pa)));
        }
    };
    // Method fluence splits an optically thick segment into parts (fluenceParts), from the
    // midpoint of an empty segment before it, and the near half of an empty segment after it:
    // a surface in the half of a segment its midpoint misses is found by the parts.
    const bool split = s.method == Method::Fluence;
    while (a < t1) {
        const double b = std::min(next, t1);
        const double tm = 0.5 * (a + b);
        const glm::dvec3 p = o + tm * d;
        if (s.emptySpaceSkipping) {
            // The block is looked up once per block the ray enters, not once per sample.
            if (tm >= blockExit) {
                const glm::ivec3 block = blockAt(blocks, dims, p, frame.blockShift);
                blockVisible = blockVisibility[std::size_t(blocks.blockIndex(block))] != 0;
                blockExit = blockExitT(blocks, o, d, invD, block, t1);
            }
            if (!blockVisible) {
                ++skipped;
                emptyFrom = -1.0;
                denseSigma = 0.0;
                // Jump to the last lattice point before the block's exit; the segment that
                // crosses the exit is sampled as usual, so skipping never changes the image.
                if (blockExit > next) {
                    const double n = std::floor((blockExit - next) * invDs);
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
        const StepOptics optics = stepOpticsAt(sampler, classification, pv);
        ++samples;
        if (optics.sigmaT > 0.0f) {
            const double back = split && emptyFrom >= 0.0 ? emptyFrom : a;
            const int parts = split ? raycast::fluenceParts(double(optics.sigmaT) * (b - back)) : 1;
            emptyFrom = -1.0;
            denseSigma = parts > 1 ? double(optics.sigmaT) : 0.0;
            if (parts > 1) {
                compositeParts(back, b, parts);
            } else {
                // Whole steps take the table's opacity; the clipped first and last segments (and
                // a step the table was not made for) their own.
                const double len = b - a;
                const double alpha = frame.tabulated && std::abs(len - ds) <= kWholeStep * ds
                                         ? double(optics.alpha)
                                         : -std::expm1(-double(optics.sigmaT) * len);
                composite(pv, tm, optics.color, optics.material, alpha);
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
    r.stats.samples = samples;
    r.stats.skippedBlocks = skipped;
    r.rgba = glm::vec4(glm::vec3(C), float(1.0 - T));
    return r;
}

CpuRayCaster::RayResult CpuRayCaster::castProjectionRay(const Ray& ray, float jitter,
                                                        const RenderSettings& s) const {
    const bool maximum = s.method == Method::MaxIntensity;
    const ProjectedSample sample = projectRay(*p_, ray, s, jitter, maximum);
    return {projectionColor(*p_, sample), {}};
}

template <typename Sampler>
Image CpuRayCaster::renderView(const View<Sampler>& view, Frame& frame, const Camera& camera,
                               int width, int height, RayCastStats* stats) const {
    const RenderSettings& settings = frame.settings;
    const MethodInfo& method = methodInfo(settings.method);
    glm::dmat3 perSpacing(1.0);
    for (int ax = 0; ax < 3; ++ax) perSpacing[ax][ax] = 1.0 / view.sampler.spacing()[ax];
    frame.gradientToWorld = glm::mat3(view.worldFromVoxelLinear * perSpacing);
    frame.stepMm = settings.stepFactor * view.referenceStepMm;
    frame.tabulated = view.classification.tabulatedStepMm() == frame.stepMm;
    frame.directionalOnly = true;
    frame.unlitGain = glm::vec3(view.lighting.ambient);
    for (const Light& light : view.lighting.lights) {
        frame.directionalOnly = frame.directionalOnly && light.type == LightType::Directional;
        frame.unlitGain += light.radiance();
    }
    Image image(width, height);
    const int tilesX = (width + kTileSize - 1) / kTileSize;
    const int tilesY = (height + kTileSize - 1) / kTileSize;
    std::vector<RayCastStats> tileStats(std::size_t(tilesX) * tilesY);
    const int bs = view.blocks.blockSize();
    if (bs > 0 && (bs & (bs - 1)) == 0) {
        frame.blockShift = 0;
        while ((1 << frame.blockShift) < bs) ++frame.blockShift;
    }
    frame.unlitInline = settings.method == Method::Unlit && frame.directionalOnly;
    frame.phongInline = settings.method == Method::Phong && frame.directionalOnly &&
                        view.lighting.lights.size() <= kMaxInlineLights;
    if (frame.phongInline) {
        for (const Light& light : view.lighting.lights) {
            frame.toLights.push_back(glm::vec3(light.direction));
            frame.radiances.push_back(light.radiance());
        }
    }
    // The prepared gradients exist for a volume in memory only.
    if constexpr (std::is_same_v<Sampler, VolumeSampler>) {
        if (settings.method == Method::Phong && p_) frame.gradients = p_->gradients();
    }
    parallelFor(tilesX * tilesY, settings.threads, [&](int tile) {
        const int tx = tile % tilesX, ty = tile / tilesX;
        RayCastStats& st = tileStats[std::size_t(tile)];
        for (int y = ty * kTileSize; y < std::min(height, (ty + 1) * kTileSize); ++y) {
            for (int x = tx * kTileSize; x < std::min(width, (tx + 1) * kTileSize); ++x) {
                const Ray ray = camera.rayThrough(x + 0.5, y + 0.5, width, height);
                const float j = settings.jitter ? pixelJitter(x, y) : 0.5f;
                const RayResult res = method.projection ? castProjectionRay(ray, j, settings)
                                                        : castRay(ray, j, frame, view);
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

Image CpuRayCaster::render(const Camera& camera, int width, int height,
                           const RenderSettings& settings, RayCastStats* stats) const {
    const MethodInfo& method = methodInfo(settings.method);
    if (!method.rayCast) {
        throw Error("the CPU ray caster does not render method '" + std::string(method.name) + "'");
    }
    if (streamed_) {
        if (settings.method != Method::Unlit && settings.method != Method::Phong) {
            throw Error("a streamed volume renders with methods unlit and phong, not '" +
                        std::string(method.name) + "'");
        }
        const StreamedFrame& f = *streamed_;
        const View<BrickedSampler> view{
            f.sampler, f.blocks,         f.blockVisibility,      *f.classification, f.lighting,
            nullptr,   f.voxelFromWorld, f.worldFromVoxelLinear, f.referenceStepMm};
        Frame frame{settings};
        return renderView(view, frame, camera, width, height, stats);
    }
    // One snapshot of the templates for the whole frame.
    const std::shared_ptr<const TemplateSet> templateSet = p_->templates();
    std::optional<TemplateEstimator> estimator;
    if (settings.method == Method::Templates) {
        estimator.emplace(p_->sampler(), p_->classification(), *templateSet, p_->voxelFromWorld(),
                          p_->referenceStepMm(), settings);
    }
    const TemplateEstimator* est = estimator ? &*estimator : nullptr;
    // The finest light volume that is current: the coarse one while the fine one is built.
    const LightVolume* lightVolume = nullptr;
    if (method.needsLightVolume) {
        lightVolume = p_->lightVolume(settings);
        if (!lightVolume) {
            throw Error("method '" + std::string(method.name) +
                        "' needs the light volume of these settings: prepare the scene first");
        }
    }
    // The same for the solved fluence.
    const FluenceSolver* fluence = nullptr;
    if (method.needsFluence) {
        fluence = p_->fluence(settings);
        if (!fluence) {
            throw Error("method '" + std::string(method.name) +
                        "' needs the solved fluence of these settings: prepare the scene first");
        }
    }
    const View<VolumeSampler> view{
        p_->sampler(),        p_->blocks(),  p_->blockVisibility(), p_->classification(),
        p_->lighting(),       p_->cutMask(), p_->voxelFromWorld(),  p_->worldFromVoxelLinear(),
        p_->referenceStepMm()};
    Frame frame{settings, est, lightVolume, fluence};
    return renderView(view, frame, camera, width, height, stats);
}

}  // namespace diaphane
