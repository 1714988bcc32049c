#include "core/PhotonTally.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "core/Hashing.h"
#include "core/LabelOptics.h"
#include "core/OrthonormalBasis.h"
#include "core/Parallel.h"
#include "core/PathTracer.h"

namespace diaphane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFixedOne = double(1 << 24);
constexpr int kRouletteDepth = 3;
constexpr double kMaxSurvival = 0.95;
constexpr std::uint64_t kChunk = 1024;

}  // namespace

class PhotonTally::Rng {
public:
    Rng(std::uint64_t seed, std::uint64_t photon) : state_(mix64(seed + mix64(photon + 1))) {}
    double uniform() {
        state_ += 0x9e3779b97f4a7c15ULL;
        return unitInterval(mix64(state_));
    }
    double freePath(double mu) { return -std::log1p(-uniform()) / mu; }

private:
    std::uint64_t state_;
};

PhotonTally::PhotonTally(const VolumeSampler& sampler, const Classification& classification,
                         const glm::dmat4& voxelFromWorld, const Light& light,
                         const CoarseMedium& medium, float phaseG, std::uint64_t seed)
    : sampler_(sampler),
      classification_(classification),
      blocks_(sampler),
      majorants_(blocks_, sampler.dims(), classification_),
      voxelFromWorld_(voxelFromWorld),
      voxelFromWorldLinear_(glm::dmat3(voxelFromWorld)),
      light_(light),
      layout_(medium.layout),
      cellSigmaT_(medium.sigmaT),
      phaseG_(phaseG),
      seed_(seed),
      tally_((layout_.cellCount() + 2) * 3, 0) {
    const glm::dmat4 worldFromVoxel = glm::inverse(voxelFromWorld);
    const glm::dvec3 d = glm::dvec3(sampler.dims());
    glm::dvec3 corners[8];
    glm::dvec3 centre(0.0);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 v((c & 1) ? d.x - 0.5 : -0.5, (c & 2) ? d.y - 0.5 : -0.5,
                           (c & 4) ? d.z - 0.5 : -0.5);
        corners[c] = glm::dvec3(worldFromVoxel * glm::dvec4(v, 1.0));
        centre += corners[c] / 8.0;
    }
    double radius = 0.0;
    for (const glm::dvec3& c : corners) radius = std::max(radius, glm::length(c - centre));
    if (light.type == LightType::Directional) {
        // Photons start on a rectangle across the beam, outside the box, covering its shadow.
        axisW_ = -glm::normalize(light.direction);
        orthonormalBasis(axisW_, axisU_, axisV_);
        double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
        for (const glm::dvec3& c : corners) {
            const double a = glm::dot(c - centre, axisU_), b = glm::dot(c - centre, axisV_);
            lo[0] = std::min(lo[0], a);
            hi[0] = std::max(hi[0], a);
            lo[1] = std::min(lo[1], b);
            hi[1] = std::max(hi[1], b);
        }
        origin_ = centre - (radius + 1.0) * axisW_ + lo[0] * axisU_ + lo[1] * axisV_;
        extentU_ = hi[0] - lo[0];
        extentV_ = hi[1] - lo[1];
        emitted_ = extentU_ * extentV_;  // E = 1 over the rectangle
    } else {
        // A cone from the light around the box's bounding sphere (the whole sphere from inside
        // it); intensity Light::kPointReferenceMm^2 makes E = 1 at the reference distance.
        origin_ = light.position;
        const glm::dvec3 toCentre = centre - light.position;
        const double dist = glm::length(toCentre);
        axisW_ = dist > 0.0 ? toCentre / dist : glm::dvec3(0.0, 0.0, 1.0);
        orthonormalBasis(axisW_, axisU_, axisV_);
        cosCone_ = dist > radius ? std::sqrt(1.0 - (radius * radius) / (dist * dist)) : -1.0;
        emitted_ =
            Light::kPointReferenceMm * Light::kPointReferenceMm * 2.0 * kPi * (1.0 - cosCone_);
    }
}

double PhotonTally::toPower() const { return photons_ > 0 ? emitted_ / double(photons_) : 0.0; }

void PhotonTally::score(std::size_t slot, glm::vec3 weight) {
    for (int c = 0; c < 3; ++c) {
        const auto v = std::uint64_t(std::llround(double(weight[c]) * kFixedOne));
        if (v)
            std::atomic_ref<std::uint64_t>(tally_[slot * 3 + std::size_t(c)])
                .fetch_add(v, std::memory_order_relaxed);
    }
}

void PhotonTally::tracePhoton(std::uint64_t index) {
    Rng rng(seed_, index);
    glm::dvec3 origin, dir;
    if (light_.type == LightType::Directional) {
        origin = origin_ + rng.uniform() * extentU_ * axisU_ + rng.uniform() * extentV_ * axisV_;
        dir = axisW_;
    } else {
        const double cosT = 1.0 - rng.uniform() * (1.0 - cosCone_);
        const double sinT = std::sqrt(std::max(0.0, 1.0 - cosT * cosT));
        const double phi = 2.0 * kPi * rng.uniform();
        origin = origin_;
        dir = sinT * std::cos(phi) * axisU_ + sinT * std::sin(phi) * axisV_ + cosT * axisW_;
    }
    glm::vec3 w(1.0f);
    const std::size_t powerSlot = layout_.cellCount();
    for (int depth = 0;; ++depth) {
        const glm::dvec3 ov = glm::dvec3(voxelFromWorld_ * glm::dvec4(origin, 1.0));
        const glm::dvec3 dv = voxelFromWorldLinear_ * dir;
        double t0, t1;
        double hitT = 0.0;
        glm::vec3 hit(0.0f);
        bool collided = false;
        const bool inside = majorants_.clip(ov, dv, t0, t1);
        if (inside) {
            majorants_.traverse(ov, dv, t0, t1, [&](double a, double b, float mu) {
                if (mu <= 0.0f) return true;
                for (double t = a + rng.freePath(mu); t < b; t += rng.freePath(mu)) {
                    const glm::vec3 p(ov + t * dv);
                    if (rng.uniform() * mu < opticsAt(sampler_, classification_, p).sigmaT) {
                        hitT = t;
                        hit = p;
                        collided = true;
                        return false;
                    }
                }
                return true;
            });
        }
        // Track length of a scattered photon's flight inside the box, cell by cell.
        if (depth > 0 && inside) trackLength(ov, dv, t0, collided ? hitT : t1, w);
        if (!collided) {
            if (depth > 0) score(powerSlot + 1, w);
            return;
        }
        glm::vec3 albedo = opticsAt(sampler_, classification_, hit).color;
        if (sampler_.hasColor()) albedo *= sampler_.color(hit);
        w *= albedo;
        if (depth == 0) score(powerSlot, w);
        if (firstFlightsOnly_ || w == glm::vec3(0.0f)) return;
        if (depth + 1 >= kRouletteDepth) {
            const double q = std::min(kMaxSurvival, double(std::max({w.r, w.g, w.b})));
            if (rng.uniform() >= q) return;
            w /= float(q);
        }
        origin += hitT * dir;
        const double cosTheta = sampleHenyeyGreensteinCos(phaseG_, rng.uniform());
        const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
        const double phi = 2.0 * kPi * rng.uniform();
        glm::dvec3 u, v;
        orthonormalBasis(dir, u, v);
        dir = glm::normalize(sinTheta * std::cos(phi) * u + sinTheta * std::sin(phi) * v +
                             cosTheta * dir);
    }
}

void PhotonTally::trackLength(glm::dvec3 o, glm::dvec3 d, double tBegin, double tEnd, glm::vec3 w) {
    // Amanatides-Woo over the cells (cell c spans voxel coordinates [c f - 1/2, (c + 1) f - 1/2]).
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const glm::dvec3 f(layout_.cellVoxels);
    glm::ivec3 cell, step;
    glm::dvec3 next;
    const glm::dvec3 start = o + tBegin * d;
    for (int a = 0; a < 3; ++a) {
        cell[a] = std::clamp(int(std::floor((start[a] + 0.5) / f[a])), 0, layout_.dims[a] - 1);
        step[a] = d[a] > 0.0 ? 1 : (d[a] < 0.0 ? -1 : 0);
        next[a] =
            step[a] == 0 ? kInf : ((cell[a] + (step[a] > 0 ? 1 : 0)) * f[a] - 0.5 - o[a]) / d[a];
    }
    double t = tBegin;
    while (t < tEnd) {
        const int a = next.x <= next.y ? (next.x <= next.z ? 0 : 2) : (next.y <= next.z ? 1 : 2);
        const double exit = std::min(next[a], tEnd);
        if (exit > t) score(layout_.index(cell.x, cell.y, cell.z), w * float(exit - t));
        t = exit;
        cell[a] += step[a];
        if (cell[a] < 0 || cell[a] >= layout_.dims[a]) break;
        next[a] += double(step[a]) * f[a] / d[a];
    }
}

void PhotonTally::trace(std::uint64_t photons, int threads) {
    const std::uint64_t first = photons_;
    const std::uint64_t chunks = (photons + kChunk - 1) / kChunk;
    parallelFor(int(chunks), threads, [&](int c) {
        const std::uint64_t begin = first + std::uint64_t(c) * kChunk;
        const std::uint64_t end = std::min(first + photons, begin + kChunk);
        for (std::uint64_t p = begin; p < end; ++p) tracePhoton(p);
    });
    photons_ += photons;
}

glm::dvec3 PhotonTally::firstCollisionPower(const VolumeSampler& sampler,
                                            const Classification& classification,
                                            const glm::dmat4& voxelFromWorld, const Light& light,
                                            std::uint64_t photons, std::uint64_t seed,
                                            int threads) {
    const CoarseMedium one =
        CoarseMedium::empty(CellLayout::make(sampler.dims(), sampler.spacing(), sampler.dims()));
    PhotonTally t(sampler, classification, voxelFromWorld, light, one, 0.0f, seed);
    t.firstFlightsOnly_ = true;
    t.trace(photons, threads);
    return t.firstScattered();
}

std::vector<glm::vec3> PhotonTally::collided() const {
    const std::size_t n = layout_.cellCount();
    std::vector<glm::vec3> out(n, glm::vec3(0.0f));
    const double scale = toPower() / kFixedOne / layout_.cellVolumeMm3();
    const glm::dmat4 worldFromVoxel = glm::inverse(voxelFromWorld_);
    for (int z = 0; z < layout_.dims.z; ++z)
        for (int y = 0; y < layout_.dims.y; ++y)
            for (int x = 0; x < layout_.dims.x; ++x) {
                const std::size_t i = layout_.index(x, y, z);
                if (!(cellSigmaT_[i] > 0.0f)) continue;
                // S_c divides by the irradiance at the cell, which falls off for a point light.
                double e = 1.0;
                if (light_.type == LightType::Point) {
                    const glm::dvec3 w =
                        glm::dvec3(worldFromVoxel *
                                   glm::dvec4(glm::dvec3(layout_.voxelOfCell({x, y, z})), 1.0));
                    const double d2 =
                        std::max(glm::dot(light_.position - w, light_.position - w), 1e-6);
                    e = Light::kPointReferenceMm * Light::kPointReferenceMm / d2;
                }
                for (int c = 0; c < 3; ++c) {
                    out[i][c] = float(double(tally_[i * 3 + std::size_t(c)]) * scale / e);
                }
            }
    return out;
}

glm::dvec3 PhotonTally::power(int which) const {
    const std::size_t slot = layout_.cellCount() + std::size_t(which);
    glm::dvec3 p;
    for (int c = 0; c < 3; ++c)
        p[c] = double(tally_[slot * 3 + std::size_t(c)]) / kFixedOne * toPower();
    return p;
}

}  // namespace diaphane
