#include "core/LightVolume.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/LabelOptics.h"
#include "core/Parallel.h"
#include "core/TemplateEstimator.h"
#include "core/TransmittanceSweep.h"
#include "core/WorkCounters.h"

namespace diaphane {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// Marks every cell within `radius` cells (Chebyshev distance) of a marked cell: three separable
// passes of a running count.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& in, glm::ivec3 d, int radius) {
    std::vector<std::uint8_t> cur = in, next(in.size());
    const std::size_t stride[3] = {1, std::size_t(d.x), std::size_t(d.x) * d.y};
    for (int axis = 0; axis < 3; ++axis) {
        const int n = d[axis];
        const int o1 = (axis + 1) % 3, o2 = (axis + 2) % 3;
        for (int b = 0; b < d[o2]; ++b)
            for (int a = 0; a < d[o1]; ++a) {
                const std::size_t base = std::size_t(a) * stride[o1] + std::size_t(b) * stride[o2];
                int count = 0;
                // Window [i - radius, i + radius] slides along the line.
                for (int i = 0; i < std::min(radius, n); ++i) count += cur[base + i * stride[axis]];
                for (int i = 0; i < n; ++i) {
                    const int add = i + radius, drop = i - radius - 1;
                    if (add < n) count += cur[base + std::size_t(add) * stride[axis]];
                    if (drop >= 0) count -= cur[base + std::size_t(drop) * stride[axis]];
                    next[base + std::size_t(i) * stride[axis]] = count > 0 ? 1 : 0;
                }
            }
        std::swap(cur, next);
    }
    return cur;
}

}  // namespace

LightVolume::LightVolume(const VolumeSampler& sampler, const glm::dmat4& voxelFromWorld,
                         double referenceStepMm, LightVolumeOptions options)
    : sampler_(sampler),
      voxelFromWorld_(voxelFromWorld),
      worldFromVoxel_(glm::inverse(voxelFromWorld)),
      referenceStep_(referenceStepMm),
      options_(options) {
    options_.downsample = std::max(1, options_.downsample);
    dims_ = (sampler.dims() + options_.downsample - 1) / options_.downsample;
}

glm::vec3 LightVolume::cellCentre(glm::ivec3 c) const {
    const int ds = options_.downsample;
    const glm::vec3 centre = glm::vec3(c) * float(ds) + 0.5f * float(ds - 1);
    return glm::min(centre, glm::vec3(sampler_.dims() - 1));
}

std::size_t LightVolume::bytes() const {
    std::size_t n = factor_.size() * sizeof(glm::vec3) + valid_.size();
    for (const auto& t : transmittance_) n += t.values().size() * sizeof(float);
    return n;
}

const TransmittanceGrid* LightVolume::transmittance(int light) const {
    return light >= 0 && light < int(transmittance_.size()) ? &transmittance_[std::size_t(light)]
                                                            : nullptr;
}

glm::vec3 LightVolume::factor(glm::vec3 voxel, int light) const {
    if (!built_ || light < 0 || light >= lights_) return glm::vec3(1.0f);
    const int ds = options_.downsample;
    const float half = 0.5f * float(ds - 1);
    int i0[3], i1[3];
    float f[3];
    for (int a = 0; a < 3; ++a) {
        float x = std::clamp((voxel[a] - half) / float(ds), 0.0f, float(dims_[a] - 1));
        if (x != x) x = 0.0f;
        const int lo = std::min(int(x), dims_[a] - 1);
        i0[a] = lo;
        i1[a] = std::min(lo + 1, dims_[a] - 1);
        f[a] = x - float(lo);
    }
    const std::size_t offset = std::size_t(light) * valid_.size();
    glm::vec3 sum(0.0f);
    float weight = 0.0f;
    for (int n = 0; n < 8; ++n) {
        const glm::ivec3 c((n & 1) ? i1[0] : i0[0], (n & 2) ? i1[1] : i0[1],
                           (n & 4) ? i1[2] : i0[2]);
        const std::size_t i = cellIndex(c);
        if (!valid_[i]) continue;  // only cells that hold material carry an estimate
        const float w =
            ((n & 1) ? f[0] : 1 - f[0]) * ((n & 2) ? f[1] : 1 - f[1]) * ((n & 4) ? f[2] : 1 - f[2]);
        sum += w * factor_[offset + i];
        weight += w;
    }
    return weight > 0.0f ? sum / weight : glm::vec3(1.0f);
}

std::vector<glm::vec4> LightVolume::premultipliedFactors(int light) const {
    std::vector<glm::vec4> out(valid_.size(), glm::vec4(0.0f));
    if (!built_ || light < 0 || light >= lights_) return out;
    const std::size_t offset = std::size_t(light) * valid_.size();
    for (std::size_t i = 0; i < valid_.size(); ++i) {
        if (valid_[i]) out[i] = glm::vec4(factor_[offset + i], 1.0f);
    }
    return out;
}

bool LightVolume::buildTransmittance(const Classification& classification, const Lighting& lighting,
                                     const LightVolumeControl& control) {
    transmittance_.clear();
    if (!options_.globalShadow) return true;
    // The same sweep as the fluence's uncollided part (and the GPU's, GpuTransmittanceSweep):
    // slice by slice along a directional light, with light entering through the side faces;
    // one shadow ray per cell toward a point light.
    for (const Light& light : lighting.lights) {
        transmittance_.push_back(sweepTransmittance(sampler_, classification, voxelFromWorld_,
                                                    light, options_.downsample, referenceStep_, 0,
                                                    control.cancel));
        if (control.cancelled()) return false;
    }
    return true;
}

std::uint64_t LightVolume::evaluate(const Classification& classification,
                                    const TemplateSet& templates, const Lighting& lighting,
                                    const RenderSettings& settings,
                                    const std::vector<std::uint8_t>& which, int threads,
                                    const LightVolumeControl& control) {
    RenderSettings rs = settings;
    rs.templatesPerSample = options_.templatesPerCell;
    rs.earlyPhotonThreshold = 0.0f;  // the cache serves every camera: read every photon
    const TemplateEstimator estimator(sampler_, classification, templates, voxelFromWorld_,
                                      referenceStep_, rs);
    const int ds = options_.downsample;
    const glm::ivec3 full = sampler_.dims();
    const std::size_t cells = valid_.size();
    std::vector<std::uint64_t> perSlice(std::size_t(dims_.z), 0);
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> slicesDone{0};
    parallelFor(dims_.z, threads, [&](int z) {
        if (control.cancelled()) return;
        TemplateStats stats;
        for (int y = 0; y < dims_.y; ++y)
            for (int x = 0; x < dims_.x; ++x) {
                const glm::ivec3 c(x, y, z);
                const std::size_t i = cellIndex(c);
                if (!which.empty() && !which[i]) continue;
                // The most opaque voxel of the cell's footprint, widened by the one voxel that
                // trilinear samples inside the cell also read, decides its material and albedo:
                // cells just outside a surface then carry their own (brighter) estimate instead of
                // interpolation stretching the one beneath the surface outward.
                float bestSigma = 0.0f;
                glm::ivec3 best(0);
                Optics bestOptics;
                const glm::ivec3 lo = glm::max(c * ds - 1, glm::ivec3(0));
                const glm::ivec3 hi = glm::min(c * ds + ds, full - 1);
                for (int k = lo.z; k <= hi.z; ++k)
                    for (int j = lo.y; j <= hi.y; ++j)
                        for (int v = lo.x; v <= hi.x; ++v) {
                            const Optics o = classification.lookup(sampler_.voxelScalar(v, j, k));
                            if (o.sigmaT > bestSigma) {
                                bestSigma = o.sigmaT;
                                best = {v, j, k};
                                bestOptics = o;
                            }
                        }
                valid_[i] = bestSigma > 0.0f ? 1 : 0;
                material_[i] = valid_[i] ? std::int16_t(bestOptics.material) : std::int16_t(-1);
                for (int l = 0; l < lights_; ++l)
                    factor_[std::size_t(l) * cells + i] = glm::vec3(1);
                if (!valid_[i]) continue;
                glm::vec3 albedo = bestOptics.color;
                if (sampler_.hasColor()) albedo *= sampler_.color(glm::vec3(best));
                const glm::vec3 p = cellCentre(c);
                const glm::dvec3 world =
                    glm::dvec3(worldFromVoxel_ * glm::dvec4(glm::dvec3(p), 1.0));
                for (int l = 0; l < lights_; ++l) {
                    const glm::vec3 sc = estimator.scatter(p, world, bestOptics.material, albedo,
                                                           lighting.lights[std::size_t(l)], 1.0f,
                                                           stats, transmittance(l));
                    glm::vec3 f;
                    for (int ch = 0; ch < 3; ++ch)
                        f[ch] = albedo[ch] > 1e-6f ? sc[ch] / albedo[ch] : 0.0f;
                    factor_[std::size_t(l) * cells + i] = f;
                }
                ++perSlice[std::size_t(z)];
            }
        const int done = slicesDone.fetch_add(1) + 1;
        if (control.progress && std::this_thread::get_id() == caller) {
            control.progress(double(done) / double(dims_.z));
        }
    });
    std::uint64_t n = 0;
    for (auto v : perSlice) n += v;
    return n;
}

std::vector<int> LightVolume::reachCells(const Classification& classification,
                                         const TemplateSet& templates,
                                         const RenderSettings& settings) const {
    const RenderSettings rs = settings;
    const TemplateEstimator estimator(sampler_, classification, templates, voxelFromWorld_,
                                      referenceStep_, rs);
    const auto& materials = classification.materials();
    float nMax = 1.0f, nMin = 1e30f;
    for (const Material& m : materials) {
        nMax = std::max(nMax, m.refractiveIndex);
        nMin = std::min(nMin, m.refractiveIndex);
    }
    const double refraction = nMin < 1e29f ? double(nMax) / nMin : 1.0;
    const double multiple = options_.globalShadow ? 1.0 : std::max(1.0f, settings.thinPartMultiple);
    const glm::dvec3 sp = sampler_.spacing();
    const double cellMm = options_.downsample * std::min({sp.x, sp.y, sp.z});
    std::vector<int> reach(materials.size(), 1);  // 1: a cell's footprint and interpolation
    for (std::size_t m = 0; m < materials.size(); ++m) {
        const MaterialTemplates* t = templates.forMaterial(int(m));
        if (!t) continue;
        const double reachMm =
            double(estimator.templateScaleMm(int(m))) * t->largestExtent * refraction * multiple;
        // Capped at the grid's size: a near-transparent material's mean free path can be metres.
        const double cellsAway =
            std::min(reachMm / cellMm, double(std::max({dims_.x, dims_.y, dims_.z})));
        reach[m] = int(std::ceil(cellsAway)) + 1;
    }
    return reach;
}

bool LightVolume::matches(const RenderSettings& s, int downsample) const {
    if (!built_) return false;
    LightVolumeOptions want = s.lightVolume;
    want.downsample = downsample;
    return options_ == want && sameEstimateSettings(builtWith_, s);
}

bool LightVolume::sameEstimateSettings(const RenderSettings& a, const RenderSettings& b) {
    return a.thinPartMultiple == b.thinPartMultiple && a.packedTemplates == b.packedTemplates &&
           a.templateBoundaries == b.templateBoundaries &&
           a.multipleScattering == b.multipleScattering;
}

LightVolumeStats LightVolume::build(const Classification& classification,
                                    std::shared_ptr<const TemplateSet> templates,
                                    const Lighting& lighting, const RenderSettings& settings,
                                    int threads, const LightVolumeControl& control) {
    const auto start = std::chrono::steady_clock::now();
    lights_ = int(lighting.lights.size());
    const std::size_t cells = std::size_t(dims_.x) * dims_.y * dims_.z;
    valid_.assign(cells, 0);
    material_.assign(cells, -1);
    factor_.assign(cells * std::size_t(lights_), glm::vec3(1.0f));
    LightVolumeStats stats;
    stats.cells = cells;
    built_ = false;
    if (buildTransmittance(classification, lighting, control)) {
        stats.evaluated =
            evaluate(classification, *templates, lighting, settings, {}, threads, control);
        work::countLightVolumeCells(stats.evaluated);
    }
    if (control.cancelled()) {
        stats.cancelled = true;
        stats.milliseconds = msSince(start);
        return stats;
    }
    templates_ = std::move(templates);
    builtWith_ = settings;
    built_ = true;
    ++generation_;
    stats.milliseconds = msSince(start);
    return stats;
}

LightVolumeStats LightVolume::update(const Classification& before, const Classification& after,
                                     std::shared_ptr<const TemplateSet> templates,
                                     const Lighting& lighting, const RenderSettings& settings,
                                     int threads, const LightVolumeControl& control) {
    if (!built_ || int(lighting.lights.size()) != lights_ || !templates_ ||
        templates->perMaterial.size() != templates_->perMaterial.size()) {
        return build(after, std::move(templates), lighting, settings, threads, control);
    }
    const auto start = std::chrono::steady_clock::now();
    // Materials whose templates are new objects changed even if their optics did not.
    std::vector<std::uint8_t> newTemplates(templates->perMaterial.size(), 0);
    for (std::size_t m = 0; m < newTemplates.size(); ++m) {
        newTemplates[m] = templates->perMaterial[m] != templates_->perMaterial[m] ? 1 : 0;
    }
    // Cells holding a voxel whose classification changed.
    const int ds = options_.downsample;
    const glm::ivec3 full = sampler_.dims();
    const std::size_t cells = valid_.size();
    std::vector<std::uint8_t> changed(cells, 0);
    // Parallel over cell slices, so each cell is written by one thread.
    parallelFor(dims_.z, threads, [&](int cz) {
        for (int k = cz * ds; k < std::min((cz + 1) * ds, full.z); ++k)
            for (int j = 0; j < full.y; ++j)
                for (int i = 0; i < full.x; ++i) {
                    const float s = sampler_.voxelScalar(i, j, k);
                    const Optics a = before.lookup(s), b = after.lookup(s);
                    const bool templatesChanged = b.material >= 0 &&
                                                  std::size_t(b.material) < newTemplates.size() &&
                                                  newTemplates[std::size_t(b.material)];
                    if (a.sigmaT != b.sigmaT || a.color != b.color || a.material != b.material ||
                        templatesChanged) {
                        changed[cellIndex(glm::ivec3(i, j, k) / ds)] = 1;
                    }
                }
    });
    if (options_.globalShadow) {
        const std::vector<TransmittanceGrid> old = transmittance_;
        if (!buildTransmittance(after, lighting, control)) {
            built_ = false;
            return {0, cells, msSince(start), true};
        }
        for (std::size_t l = 0; l < old.size(); ++l) {
            for (std::size_t i = 0; i < cells; ++i) {
                if (old[l].values()[i] != transmittance_[l].values()[i]) changed[i] = 1;
            }
        }
    }
    // A cell whose own voxels did not change keeps its material, and its estimate reads only
    // within that material's template reach: it is dirty when a change lies within that reach.
    // (A near-transparent material's templates reach far; a dense one's, a few cells.)
    const std::vector<int> reachBefore = reachCells(before, *templates_, settings);
    const std::vector<int> reachAfter = reachCells(after, *templates, settings);
    std::vector<std::uint8_t> dirty = changed;
    std::vector<int> radii;
    for (std::size_t m = 0; m < reachAfter.size(); ++m) {
        radii.push_back(std::max(reachAfter[m], m < reachBefore.size() ? reachBefore[m] : 1));
    }
    std::vector<int> distinct = radii;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    for (int r : distinct) {
        const std::vector<std::uint8_t> near = dilate(changed, dims_, r);
        for (std::size_t i = 0; i < cells; ++i) {
            const int m = material_[i];
            if (near[i] && m >= 0 && std::size_t(m) < radii.size() && radii[std::size_t(m)] == r) {
                dirty[i] = 1;
            }
        }
    }
    LightVolumeStats stats;
    stats.cells = cells;
    const bool any = std::find(dirty.begin(), dirty.end(), 1) != dirty.end();
    if (any) {
        stats.evaluated = evaluate(after, *templates, lighting, settings, dirty, threads, control);
        work::countLightVolumeCells(stats.evaluated);
        ++generation_;
        if (control.cancelled()) {
            built_ = false;  // some dirty cells kept their old estimate
            stats.cancelled = true;
        }
    }
    templates_ = std::move(templates);
    stats.milliseconds = msSince(start);
    return stats;
}

}  // namespace diaphane
