#include "core/FluenceSolver.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/Hashing.h"
#include "core/LabelOptics.h"
#include "core/Parallel.h"
#include "core/PathTracer.h"
#include "core/PhotonTally.h"
#include "core/ShadowRay.h"
#include "core/TransmittanceSweep.h"
#include "core/WorkCounters.h"

namespace diaphane {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The optics of the lit medium are measured on about this many voxels.
constexpr double kOpticsSamples = 2e6;
// First flights traced to normalise the first-collision source (about 1 % noise on the hand).
constexpr std::uint64_t kSourceFlights = 65536;
// Cells at least this many mean free paths thick get at most kDiffusiveAveragedSweeps averaged
// sweeps: on the benchmark's heads (cells of 3.6 mfp) 3 instead of 8 moved RMSE by under 1 %
// for 25-30 % less build, while the slab of optical thickness 1 and the one-voxel sheet (cells
// of 0.1-1 mfp) came out 5-6 % dark with 3.
constexpr double kDiffusiveCellMfp = 2.0;
constexpr int kDiffusiveAveragedSweeps = 3;
// Medium counts as lit where T E / E_ref exceeds this (the lit extent).
constexpr float kLitTransmittance = 0.01f;

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

bool isCancelled(const std::atomic<bool>* cancel) {
    return cancel && cancel->load(std::memory_order_relaxed);
}

}  // namespace

struct FluenceSolver::CellSums {
    CoarseMedium medium;
    std::vector<std::vector<glm::vec3>> emission;  ///< per light, per cell, per mm^3
};

FluenceSolver::FluenceSolver(const VolumeSampler& sampler, const glm::dmat4& voxelFromWorld,
                             double referenceStepMm)
    : sampler_(sampler),
      voxelFromWorld_(voxelFromWorld),
      worldFromVoxel_(glm::inverse(voxelFromWorld)),
      referenceStep_(referenceStepMm) {}

float FluenceSolver::singleScatterPhase(double cosTheta, double g) {
    if (g == 0.0) return 1.0f;
    return float(4.0 * kPi * henyeyGreenstein(cosTheta, g));
}

const TransmittanceGrid* FluenceSolver::transmittance(int light) const {
    return light >= 0 && light < int(transmittance_.size()) ? transmittance_[std::size_t(light)]
                                                            : nullptr;
}

glm::vec3 FluenceSolver::sampleGrids(glm::vec3 voxel, int light) const {
    const TransmittanceGrid* t = transmittance(light);
    const float tr = t ? t->sample(voxel) : 1.0f;
    return glm::vec3(tr) + grid_.sample(voxel, light);
}

glm::vec3 FluenceSolver::sample(glm::vec3 voxel, int light) const {
    return glm::vec3(transmittanceAt(voxel, light)) + grid_.sample(voxel, light);
}

float FluenceSolver::transmittanceAt(glm::vec3 voxel, int light) const {
    const TransmittanceGrid* t = transmittance(light);
    if (!t || light < 0 || light >= int(lighting_.lights.size())) return 1.0f;
    const Light& l = lighting_.lights[std::size_t(light)];
    const glm::dvec3 v(voxel);
    glm::dvec3 toLight = l.direction;
    double reach = std::numeric_limits<double>::infinity();
    if (l.type == LightType::Point) {
        const glm::dvec3 w = glm::dvec3(worldFromVoxel_ * glm::dvec4(v, 1.0));
        toLight = l.toLight(w);
        reach = l.distanceFrom(w);
    }
    const glm::dvec3 dv = glm::dmat3(voxelFromWorld_) * toLight;  // voxels per mm
    const double largest = std::max({std::abs(dv.x), std::abs(dv.y), std::abs(dv.z)});
    if (!(largest > 0.0)) return t->sample(voxel);
    const int cs = t->cellSize();
    double t0, t1;
    clipRayToVolume(v, dv, sampler_.dims(), t0, t1);
    const double cell = double(cs) / largest;  // one grid cell along the major axis, mm
    const double len = std::min({cell, std::max(t1, 0.0), reach});
    const int steps = 2 * cs;
    double tau = 0.0;
    for (int k = 0; k < steps; ++k) {
        const glm::vec3 q(v + ((k + 0.5) / steps * len) * dv);
        tau += opticsAt(sampler_, classification_, q).sigmaT;
    }
    tau *= len / steps;
    const float beyond = len < cell ? 1.0f : t->sample(glm::vec3(v + len * dv));
    return beyond * float(std::exp(-tau));
}

float FluenceSolver::irradianceFactor(const Light& light, glm::vec3 voxel) const {
    if (light.type == LightType::Directional) return 1.0f;
    const glm::dvec3 w = glm::dvec3(worldFromVoxel_ * glm::dvec4(glm::dvec3(voxel), 1.0));
    const double d2 = std::max(glm::dot(light.position - w, light.position - w), 1e-6);
    return float(Light::kPointReferenceMm * Light::kPointReferenceMm / d2);
}

glm::vec3 FluenceSolver::jitter(std::uint64_t index, int k) {
    const std::uint64_t h = mix64(index * 8 + std::uint64_t(k) + 0x9e3779b97f4a7c15ULL);
    return glm::vec3(float(h & 0xffff), float((h >> 16) & 0xffff), float((h >> 32) & 0xffff)) *
           (1.0f / 65536.0f);
}

SceneOptics FluenceSolver::measureOptics(const Classification& classification,
                                         const Lighting& lighting, int threads) const {
    // One jittered sample of the classified (trilinear) medium per block of stride^3 voxels, as
    // the path tracer sees it: a transfer-function band between two voxel values is medium too.
    const glm::ivec3 dims = sampler_.dims();
    const double voxels = double(dims.x) * dims.y * dims.z;
    const int stride = std::max(1, int(std::ceil(std::cbrt(voxels / kOpticsSamples))));
    const glm::ivec3 blocks = (dims + stride - 1) / stride;
    struct Partial {
        double power = 0.0, sigma = 0.0;
        glm::dvec3 albedo{0.0};
        float maxAlbedo = 0.0f;
        glm::ivec3 lo{1 << 30}, hi{-1};
    };
    std::vector<Partial> partial(static_cast<std::size_t>(blocks.z));
    std::vector<std::uint8_t> occupied(std::size_t(blocks.x) * blocks.y * blocks.z, 0);
    parallelFor(blocks.z, threads, [&](int bz) {
        Partial& p = partial[std::size_t(bz)];
        for (int by = 0; by < blocks.y; ++by)
            for (int bx = 0; bx < blocks.x; ++bx) {
                const glm::ivec3 b(bx, by, bz);
                const std::uint64_t index = (std::uint64_t(bz) * blocks.y + by) * blocks.x + bx;
                const glm::vec3 v = glm::vec3(b * stride) - 0.5f + jitter(index, 0) * float(stride);
                if (v.x > dims.x - 0.5f || v.y > dims.y - 0.5f || v.z > dims.z - 0.5f) continue;
                const Optics o = opticsAt(sampler_, classification, v);
                if (!(o.sigmaT > 0.0f)) continue;
                occupied[index] = 1;
                glm::vec3 albedo = o.color;
                if (sampler_.hasColor()) albedo *= sampler_.color(v);
                p.maxAlbedo = std::max({p.maxAlbedo, albedo.x, albedo.y, albedo.z});
                float lit = 0.0f;
                for (std::size_t l = 0; l < lighting.lights.size(); ++l) {
                    lit += transmittance_[l]->sample(v) * irradianceFactor(lighting.lights[l], v);
                }
                const double w = double(o.sigmaT) * (albedo.x + albedo.y + albedo.z) / 3.0 * lit;
                p.power += w;
                p.sigma += w * o.sigmaT;
                p.albedo += w * glm::dvec3(albedo);
                if (lit > kLitTransmittance) {
                    p.lo = glm::min(p.lo, b);
                    p.hi = glm::max(p.hi, b);
                }
            }
    });
    SceneOptics optics;
    optics.volumeDims = dims;
    optics.spacingMm = sampler_.spacing();
    Partial sum;
    for (const Partial& p : partial) {
        sum.power += p.power;
        sum.sigma += p.sigma;
        sum.albedo += p.albedo;
        sum.maxAlbedo = std::max(sum.maxAlbedo, p.maxAlbedo);
        sum.lo = glm::min(sum.lo, p.lo);
        sum.hi = glm::max(sum.hi, p.hi);
    }
    optics.sourcePower = sum.power;
    optics.maxAlbedo = sum.maxAlbedo;
    if (sum.power > 0.0) {
        optics.sigmaT = sum.sigma / sum.power;
        optics.albedo = sum.albedo / sum.power;
    }
    if (sum.hi.x >= sum.lo.x) {
        const glm::dvec3 extent = glm::dvec3((sum.hi - sum.lo + 1) * stride) * sampler_.spacing();
        optics.litExtentMm = std::max({extent.x, extent.y, extent.z});
    }
    // Mean chord 4 V / A of the medium from the occupied blocks: the area counts the block faces
    // between medium and empty space (the volume box's faces included), which overestimates a
    // slanted surface by up to sqrt(3) and so errs toward finer cells.
    const glm::dvec3 blockMm = double(stride) * sampler_.spacing();
    const double faceMm2[3] = {blockMm.y * blockMm.z, blockMm.x * blockMm.z, blockMm.x * blockMm.y};
    double volume = 0.0, area = 0.0;
    for (int z = 0; z < blocks.z; ++z)
        for (int y = 0; y < blocks.y; ++y)
            for (int x = 0; x < blocks.x; ++x) {
                const glm::ivec3 b(x, y, z);
                auto at = [&](glm::ivec3 q) {
                    if (q.x < 0 || q.y < 0 || q.z < 0 || q.x >= blocks.x || q.y >= blocks.y ||
                        q.z >= blocks.z) {
                        return 0;
                    }
                    return int(occupied[(std::size_t(q.z) * blocks.y + q.y) * blocks.x + q.x]);
                };
                if (!at(b)) continue;
                volume += blockMm.x * blockMm.y * blockMm.z;
                for (int a = 0; a < 3; ++a) {
                    glm::ivec3 lo = b, hi = b;
                    lo[a] -= 1;
                    hi[a] += 1;
                    area += faceMm2[a] * ((at(lo) ? 0 : 1) + (at(hi) ? 0 : 1));
                }
            }
    if (area > 0.0) optics.meanChordMm = 4.0 * volume / area;
    return optics;
}

FluenceSolver::CellSums FluenceSolver::accumulateCells(
    const Classification& classification, const Lighting& lighting, const CellLayout& layout,
    int stride, const std::vector<std::vector<glm::vec3>>& sweptSources, int threads) const {
    // The medium: m^3 strata per cell, one jittered sample of the classified trilinear medium in
    // each (at least 8 per cell, one per stride^3 voxels), so that thin bands and shells between
    // voxel values weigh what they hold. Samples beyond the volume are empty.
    const glm::ivec3 f = layout.cellVoxels;
    const glm::ivec3 dims = sampler_.dims();
    const int b = std::max(1, stride);
    const glm::ivec3 m = glm::max(glm::ivec3(2), f / b);
    const float invCount = 1.0f / float(m.x * m.y * m.z);
    const std::size_t lights = lighting.lights.size();
    CellSums sums;
    sums.medium = CoarseMedium::empty(layout);
    sums.emission.assign(lights, std::vector<glm::vec3>(layout.cellCount(), glm::vec3(0.0f)));
    const glm::vec3 hi = glm::vec3(dims) - 0.5f;
    const glm::vec3 strata = glm::vec3(f) / glm::vec3(m);
    parallelFor(layout.dims.z, threads, [&](int cz) {
        for (int cy = 0; cy < layout.dims.y; ++cy)
            for (int cx = 0; cx < layout.dims.x; ++cx) {
                const std::size_t c = layout.index(cx, cy, cz);
                const glm::vec3 corner = glm::vec3(glm::ivec3(cx, cy, cz) * f) - 0.5f;
                float sigmaT = 0.0f;
                glm::vec3 sigmaS(0.0f);
                int k = 0;
                for (int sz = 0; sz < m.z; ++sz)
                    for (int sy = 0; sy < m.y; ++sy)
                        for (int sx = 0; sx < m.x; ++sx, ++k) {
                            const glm::vec3 v =
                                corner + (glm::vec3(sx, sy, sz) + jitter(c, k)) * strata;
                            if (v.x > hi.x || v.y > hi.y || v.z > hi.z) continue;
                            const Optics o = opticsAt(sampler_, classification, v);
                            if (!(o.sigmaT > 0.0f)) continue;
                            glm::vec3 albedo = o.color;
                            if (sampler_.hasColor()) albedo *= sampler_.color(v);
                            sigmaT += o.sigmaT;
                            sigmaS += o.sigmaT * albedo;
                            for (std::size_t l = 0; l < lights; ++l) {
                                if (!sweptSources[l].empty()) continue;
                                const float phi0 = transmittance_[l]->sample(v) *
                                                   irradianceFactor(lighting.lights[l], v);
                                sums.emission[l][c] += o.sigmaT * albedo * phi0 * invCount;
                            }
                        }
                sums.medium.sigmaT[c] = sigmaT * invCount;
                sums.medium.sigmaS[c] = sigmaS * invCount;
                sums.medium.occupied[c] = sigmaT > 0.0f ? 1 : 0;
            }
    });
    // Swept sources (directional lights): each transmittance cell's loss into the coarse cells
    // it overlaps, by the overlapped volume (a transmittance cell of cs voxels straddles two
    // coarse cells wherever cs does not divide f; putting it whole into the cell of its centre
    // gave cells 2 or 3 transmittance cells per axis in turn, a striped source).
    for (std::size_t l = 0; l < lights; ++l) {
        const std::vector<glm::vec3>& src = sweptSources[l];
        if (src.empty()) continue;
        const TransmittanceGrid& t = *transmittance_[l];
        const int cs = t.cellSize();
        const glm::ivec3 td = t.dims();
        const float perVoxel = 1.0f / float(f.x * f.y * f.z);
        // Per axis, the coarse cells a transmittance cell overlaps and how many of its voxels
        // lie in each; voxels past the last coarse cell count in the last one.
        struct Part {
            int cell;
            int voxels;
        };
        std::array<std::vector<std::vector<Part>>, 3> parts;
        for (int a = 0; a < 3; ++a) {
            auto& axis = parts[std::size_t(a)];
            axis.resize(std::size_t(td[a]));
            const int last = layout.dims[a] - 1;
            for (int x = 0; x < td[a]; ++x) {
                for (int v = x * cs; v < (x + 1) * cs;) {
                    const int c = std::min(v / f[a], last);
                    const int end =
                        c == last ? (x + 1) * cs : std::min((c + 1) * f[a], (x + 1) * cs);
                    axis[std::size_t(x)].push_back({c, end - v});
                    v = end;
                }
            }
        }
        std::vector<glm::vec3>& e = sums.emission[l];
        parallelFor(layout.dims.z, threads, [&](int cz) {
            for (int z = 0; z < td.z; ++z) {
                for (const Part& pz : parts[2][std::size_t(z)]) {
                    if (pz.cell != cz) continue;
                    for (int y = 0; y < td.y; ++y) {
                        for (const Part& py : parts[1][std::size_t(y)]) {
                            const float wyz = float(py.voxels * pz.voxels) * perVoxel;
                            for (int x = 0; x < td.x; ++x) {
                                const glm::vec3 q = src[t.index({x, y, z})];
                                for (const Part& px : parts[0][std::size_t(x)]) {
                                    e[layout.index(px.cell, py.cell, cz)] +=
                                        (wyz * float(px.voxels)) * q;
                                }
                            }
                        }
                    }
                }
            }
        });
    }
    return sums;
}

FluenceStats FluenceSolver::build(const Classification& classification, const Lighting& lighting,
                                  const FluenceOptions& options,
                                  const std::vector<const TransmittanceGrid*>& uncollided) {
    const auto start = std::chrono::steady_clock::now();
    work::countFluenceBuilds(1);
    FluenceStats stats;
    const int lights = int(lighting.lights.size());
    auto progress = [&](double fraction, const std::string& stage) {
        if (options.progress) options.progress(fraction, stage);
    };
    auto cancelled = [&] {
        stats.cancelled = isCancelled(options.cancel);
        stats.msTotal = msSince(start);
        return stats.cancelled;
    };

    // 1. The uncollided transmittance, given or swept, and 2. the plan from the lit medium's
    // optics. Everything is kept aside until the build completes, so a cancelled build leaves the
    // previous one intact; the helpers read transmittance_, pointed at the new grids meanwhile.
    std::vector<TransmittanceGrid> swept, probe;
    std::vector<std::vector<glm::vec3>> sweptSources(static_cast<std::size_t>(lights));
    std::vector<const TransmittanceGrid*> tr(std::size_t(lights), nullptr);
    const std::vector<const TransmittanceGrid*> previous = transmittance_;
    const bool given = int(uncollided.size()) == lights &&
                       std::all_of(uncollided.begin(), uncollided.end(), [](auto* g) { return g; });
    // Sweeps every light at cs voxels per cell, with the first-collision sources or without.
    auto sweepLights = [&](int cs, bool sources, std::vector<TransmittanceGrid>& out) {
        out.clear();
        out.reserve(std::size_t(lights));
        for (int l = 0; l < lights; ++l) {
            const Light& light = lighting.lights[std::size_t(l)];
            std::vector<glm::vec3>* src = sources ? &sweptSources[std::size_t(l)] : nullptr;
            out.push_back(sweepTransmittance(sampler_, classification, voxelFromWorld_, light, cs,
                                             referenceStep_, options.threads, options.cancel, src,
                                             options.transmittanceSteps));
            if (isCancelled(options.cancel)) return false;
            if (src && options.normalizeSource && !src->empty()) {
                // The swept source misplaces energy where layers are thinner than its steps
                // (its totals run 2-17 % off per channel on the colour hand) and a point light's
                // is only local: scale each channel's total to an unbiased estimate from first
                // flights traced through the exact medium.
                const glm::dvec3 exact = PhotonTally::firstCollisionPower(
                    sampler_, classification, voxelFromWorld_, light, kSourceFlights, options.seed,
                    options.threads);
                const double cellMm3 = std::pow(double(out.back().cellSize()), 3) *
                                       sampler_.spacing().x * sampler_.spacing().y *
                                       sampler_.spacing().z;
                glm::dvec3 total(0.0);
                for (const glm::vec3& q : *src) total += glm::dvec3(q) * cellMm3;
                glm::vec3 scale(1.0f);
                for (int c = 0; c < 3; ++c) {
                    if (total[c] > 0.0) scale[c] = float(exact[c] / total[c]);
                }
                for (glm::vec3& q : *src) q *= scale;
            }
        }
        return true;
    };
    auto pointAt = [&](std::vector<TransmittanceGrid>& grids) {
        for (int l = 0; l < lights; ++l) tr[std::size_t(l)] = &grids[std::size_t(l)];
        transmittance_ = tr;
    };
    auto abandon = [&] {
        transmittance_ = previous;
        stats.cancelled = true;
        stats.msTotal = msSince(start);
        return stats;
    };
    auto plan = [&] {
        stats.optics = measureOptics(classification, lighting, options.threads);
        stats.plan = FluencePlan::choose(stats.optics, options.rule);
    };
    progress(0.0, "transmittance");
    if (given) {
        tr = uncollided;
        transmittance_ = tr;
        plan();
    } else if (options.transmittanceCellVoxels > 0) {
        if (!sweepLights(options.transmittanceCellVoxels, true, swept)) return abandon();
        pointAt(swept);
        plan();
    } else {
        // Automatic: a coarse sweep (about 64 cells across) for the plan's optics, then the
        // sweep at half the plan's cell size, which is all the cells' source needs.
        const glm::ivec3 d = sampler_.dims();
        const int probeCells = std::max(1, std::max({d.x, d.y, d.z}) / 64);
        if (!sweepLights(probeCells, false, probe)) return abandon();
        pointAt(probe);
        plan();
        const glm::ivec3 f = stats.plan.layout.cellVoxels;
        const int cs = stats.plan.collided ? std::max(1, std::min({f.x, f.y, f.z}) / 2) : 1;
        if (!sweepLights(cs, stats.plan.collided, swept)) return abandon();
        pointAt(swept);
    }
    stats.msTransmittance = msSince(start);

    progress(0.3, "cells");
    const auto cellsStart = std::chrono::steady_clock::now();
    FluenceGrid grid;
    CoarseMedium kept;
    std::vector<std::vector<glm::vec3>> solutions;
    if (stats.plan.collided && lights > 0) {
        // 3. The coarse medium and the first-collision sources.
        const glm::ivec3 f = stats.plan.layout.cellVoxels;
        const int stride = options.sampleStride > 0 ? options.sampleStride
                                                    : std::max(1, std::min({f.x, f.y, f.z}) / 2);
        CellSums sums = accumulateCells(classification, lighting, stats.plan.layout, stride,
                                        sweptSources, options.threads);
        stats.msCells = msSince(cellsStart);
        if (cancelled()) {
            transmittance_ = previous;
            return stats;
        }
        CoarseMedium medium = sums.medium;
        if (options.phaseG != 0.0f) {
            const float g = options.phaseG;
            for (std::size_t c = 0; c < medium.sigmaT.size(); ++c) {
                const glm::vec3 ss = medium.sigmaS[c];
                medium.sigmaT[c] -= g * (ss.x + ss.y + ss.z) / 3.0f;
                medium.sigmaS[c] = ss * (1.0f - g);
            }
        }
        // Each cell's surface gain (FluencePlan::surfaceGainFor) from its own optical thickness
        // and albedo: a cell the surface cuts holds less medium, is optically thinner and
        // averages its fluence over less depth.
        std::vector<glm::vec3> gains(medium.sigmaT.size(), glm::vec3(1.0f));
        if (options.rule.surfaceGain) {
            const CellLayout& layout = stats.plan.layout;
            const double h = std::min({layout.cellMm.x, layout.cellMm.y, layout.cellMm.z});
            parallelFor(layout.dims.z, options.threads, [&](int z) {
                const std::size_t first = std::size_t(z) * layout.dims.x * layout.dims.y;
                for (std::size_t c = first; c < first + std::size_t(layout.dims.x) * layout.dims.y;
                     ++c) {
                    const double st = medium.sigmaT[c];
                    if (!(st > 0.0)) continue;
                    for (int k = 0; k < 3; ++k) {
                        gains[c][k] =
                            float(FluencePlan::surfaceGainFor(st, medium.sigmaS[c][k] / st, h));
                    }
                }
            });
        }
        // Cells two mean free paths thick or more carry a smooth angular flux: the averaged
        // sweeps against the fixed directions' ray effects do little there.
        const double cellMfp =
            stats.plan.meanFreePathMm > 0.0
                ? std::min({stats.plan.layout.cellMm.x, stats.plan.layout.cellMm.y,
                            stats.plan.layout.cellMm.z}) /
                      stats.plan.meanFreePathMm
                : 0.0;
        // 4. One transport solve per light.
        const auto solveStart = std::chrono::steady_clock::now();
        const bool warm = warmLayout_ == stats.plan.layout && int(warm_.size()) == lights;
        stats.warmStarted = warm;
        grid = FluenceGrid(stats.plan.layout, lights);
        grid.occupied() = medium.occupied;
        solutions.resize(std::size_t(lights));
        for (int l = 0; l < lights; ++l) {
            TransportOptions to;
            to.basePerOctant = stats.plan.basePerOctant;
            to.maxIterations = stats.plan.maxIterations;
            to.tolerance = stats.plan.tolerance;
            to.diffusionAcceleration = options.diffusionAcceleration;
            to.diffusionTolerance = options.diffusionTolerance;
            to.rotateDirections = options.rotateDirections;
            to.averagedSweeps = cellMfp >= kDiffusiveCellMfp
                                    ? std::min(options.averagedSweeps, kDiffusiveAveragedSweeps)
                                    : options.averagedSweeps;
            to.seed = options.seed;
            to.closure = options.closure;
            to.threads = options.threads;
            to.cancel = options.cancel;
            const std::string stage =
                "light " + std::to_string(l + 1) + "/" + std::to_string(lights);
            to.onIteration = [&](int it, double) {
                progress(0.4 + 0.6 *
                                   (l + std::min(1.0, double(it) /
                                                          (to.maxIterations + to.averagedSweeps))) /
                                   lights,
                         stage);
            };
            TransportSource source;
            source.emission = std::move(sums.emission[std::size_t(l)]);
            const TransportResult r = DiscreteOrdinates::solve(
                medium, source, to, warm ? &warm_[std::size_t(l)] : nullptr);
            if (r.cancelled || cancelled()) {
                stats.cancelled = true;
                transmittance_ = previous;
                stats.msTotal = msSince(start);
                return stats;
            }
            FluenceLightStats ls;
            ls.iterations = r.iterations;
            ls.diffusionIterations = r.diffusionIterations;
            ls.converged = r.converged;
            ls.residuals = r.residuals;
            ls.emitted = r.emitted;
            ls.absorbed = r.absorbed;
            ls.leaked = r.leaked;
            stats.lights.push_back(ls);
            // 5. S_c = phi_c / E at the cell centres.
            const Light& light = lighting.lights[std::size_t(l)];
            std::vector<glm::vec3>& cells = grid.cells(l);

            const CellLayout& layout = stats.plan.layout;
            for (int z = 0; z < layout.dims.z; ++z)
                for (int y = 0; y < layout.dims.y; ++y)
                    for (int x = 0; x < layout.dims.x; ++x) {
                        const std::size_t c = layout.index(x, y, z);
                        cells[c] = r.fluence[c] * gains[c] /
                                   irradianceFactor(light, layout.voxelOfCell({x, y, z}));
                    }
            solutions[std::size_t(l)] = r.fluence;
        }
        stats.msSolve = msSince(solveStart);
        kept = std::move(sums.medium);
    } else {
        stats.msCells = msSince(cellsStart);
    }
    // Commit.
    classification_ = classification;
    lighting_ = lighting;
    swept_ = std::move(swept);
    if (!given) {
        for (int l = 0; l < lights; ++l) transmittance_[std::size_t(l)] = &swept_[std::size_t(l)];
    }
    grid_ = std::move(grid);
    medium_ = std::move(kept);
    plan_ = stats.plan;
    if (stats.plan.collided) {
        warmLayout_ = stats.plan.layout;
        warm_ = std::move(solutions);
    }
    built_ = true;
    progress(1.0, "done");
    stats.msTotal = msSince(start);
    return stats;
}

}  // namespace diaphane
