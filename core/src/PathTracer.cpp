#include "core/PathTracer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/Check.h"
#include "core/Error.h"
#include "core/Hashing.h"
#include "core/LabelOptics.h"
#include "core/OrthonormalBasis.h"
#include "core/Parallel.h"

namespace diaphane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInvFourPi = 1.0 / (4.0 * kPi);
constexpr int kTileSize = 16;
// Below this |g| the HG inversion divides by ~0; sample the (indistinguishable) isotropic phase.
constexpr double kIsotropicG = 1e-3;
// Ratio tracking: once the running transmittance is this small, continue with probability
// 1 - kTrRouletteKill and boost the survivors (unbiased), instead of tracking to the exit for a
// negligible contribution.
constexpr double kTrRouletteBelow = 0.05;
constexpr double kTrRouletteKill = 0.75;
// Russian roulette on the path never survives with certainty, so paths end even at albedo 1
// (METHOD.md §9).
constexpr double kMaxSurvival = 0.95;

}  // namespace

// Counter-based random numbers: the stream of sample s of pixel p is SplitMix64 started from a
// hash of (seed, p, s), so a sample draws the same numbers whichever thread or pass runs it.
class PathTracer::Rng {
public:
    Rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t sample)
        : state_(mix64(seed + mix64(stream + mix64(sample)))) {}
    /// Uniform in [0, 1).
    double uniform() {
        state_ += 0x9e3779b97f4a7c15ULL;
        return unitInterval(mix64(state_));
    }
    /// Exponential free path of rate mu (> 0).
    double freePath(double mu) { return -std::log1p(-uniform()) / mu; }

private:
    std::uint64_t state_;
};

double henyeyGreenstein(double cosTheta, double g) {
    const double d = 1.0 + g * g - 2.0 * g * cosTheta;
    return kInvFourPi * (1.0 - g * g) / (d * std::sqrt(d));
}

double sampleHenyeyGreensteinCos(double g, double u) {
    if (std::abs(g) < kIsotropicG) return 1.0 - 2.0 * u;
    // Inverse of the CDF in cos theta (u = 0 gives forward scattering, cos = 1).
    const double s = (1.0 - g * g) / (1.0 + g - 2.0 * g * u);
    return std::clamp((1.0 + g * g - s * s) / (2.0 * g), -1.0, 1.0);
}

PathTracer::PathTracer(const PreparedScene& prepared) : p_(prepared) {}

const MajorantGrid& PathTracer::majorants() const {
    const MajorantGrid* m = p_.majorants();
    if (!m) {
        throw Error("path tracer: the scene was not prepared for method pathtrace (no majorants)");
    }
    return *m;
}

PathTracer::VoxelRay PathTracer::toVoxel(glm::dvec3 worldOrigin, glm::dvec3 worldDir) const {
    // The map is affine, so t keeps measuring millimetres along the unit world direction.
    return {glm::dvec3(p_.voxelFromWorld() * glm::dvec4(worldOrigin, 1.0)),
            glm::dmat3(p_.voxelFromWorld()) * worldDir};
}

float PathTracer::sigmaT(glm::vec3 voxel) const {
    return opticsAt(p_.sampler(), p_.classification(), voxel).sigmaT;
}

glm::vec3 PathTracer::albedo(glm::vec3 voxel) const {
    const VolumeSampler& sampler = p_.sampler();
    glm::vec3 c = opticsAt(sampler, p_.classification(), voxel).color;
    if (sampler.hasColor()) c *= sampler.color(voxel);
    return c;
}

bool PathTracer::sampleCollision(const VoxelRay& ray, double t0, double t1, float scale, Rng& rng,
                                 Collision& hit, const CutMask* cut) const {
    // Tentative collisions at the majorant's rate, each real with probability sigma_t / majorant:
    // real ones then fall with density sigma_t(t) T(t), whatever the majorant. The exponential is
    // memoryless, so a flight that crosses into the next cell restarts at its face.
    bool collided = false;
    majorants().traverse(ray.origin, ray.direction, t0, t1, [&](double a, double b, float mu) {
        if (mu <= 0.0f) return true;  // nothing to collide with in this cell
        const double m = double(mu) * scale;
        for (double t = a + rng.freePath(m); t < b; t += rng.freePath(m)) {
            const glm::vec3 p(ray.origin + t * ray.direction);
            if (cut && cut->cutAt(p)) continue;  // cut away: a null collision
            const double s = sigmaT(p);
            DIAPHANE_CHECK_LE(s, m);
            if (rng.uniform() * m < s) {
                hit = {t, p};
                collided = true;
                return false;
            }
        }
        return true;
    });
    return collided;
}

double PathTracer::ratioTrack(const VoxelRay& ray, double t0, double t1, float scale,
                              Rng& rng) const {
    // The same tentative collisions as delta tracking, but every one multiplies the estimate by
    // its null probability 1 - sigma_t / majorant instead of ending it: E[product] = exp(-tau).
    double tr = 1.0;
    majorants().traverse(ray.origin, ray.direction, t0, t1, [&](double a, double b, float mu) {
        if (mu <= 0.0f) return true;
        const double m = double(mu) * scale;
        for (double t = a + rng.freePath(m); t < b; t += rng.freePath(m)) {
            const double s = sigmaT(glm::vec3(ray.origin + t * ray.direction));
            DIAPHANE_CHECK_LE(s, m);
            tr *= 1.0 - s / m;
            if (tr < kTrRouletteBelow) {
                if (rng.uniform() < kTrRouletteKill) {
                    tr = 0.0;
                    return false;
                }
                tr /= 1.0 - kTrRouletteKill;
            }
        }
        return true;
    });
    return tr;
}

double PathTracer::transmittance(glm::dvec3 world, const Light& light, float scale,
                                 Rng& rng) const {
    const VoxelRay ray = toVoxel(world, light.toLight(world));
    double t0, t1;
    if (!majorants().clip(ray.origin, ray.direction, t0, t1)) return 1.0;
    t1 = std::min(t1, light.distanceFrom(world));
    if (t1 <= t0) return 1.0;
    return ratioTrack(ray, t0, t1, scale, rng);
}

glm::vec3 PathTracer::directLight(glm::dvec3 world, glm::dvec3 direction, Rng& rng) const {
    glm::vec3 sum(0.0f);
    for (const Light& light : p_.lighting().lights) {
        const glm::dvec3 toLight = light.toLight(world);
        // Light travels along -toLight and leaves toward the eye along -direction.
        const double phase = settings_.phaseG == 0.0f
                                 ? kInvFourPi
                                 : henyeyGreenstein(glm::dot(direction, toLight), settings_.phaseG);
        const double tr = transmittance(world, light, settings_.majorantScale, rng);
        if (tr > 0.0) sum += light.radianceAt(world) * float(4.0 * kPi * phase * tr);
    }
    return sum;
}

glm::dvec3 PathTracer::samplePhase(glm::dvec3 direction, Rng& rng) const {
    const double cosTheta = sampleHenyeyGreensteinCos(settings_.phaseG, rng.uniform());
    const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
    const double phi = 2.0 * kPi * rng.uniform();
    glm::dvec3 u, v;
    orthonormalBasis(direction, u, v);
    return glm::normalize(sinTheta * std::cos(phi) * u + sinTheta * std::sin(phi) * v +
                          cosTheta * direction);
}

glm::vec4 PathTracer::tracePath(const Ray& primary, Rng& rng) const {
    glm::dvec3 origin = primary.origin, dir = primary.direction;
    glm::vec3 radiance(0.0f), throughput(1.0f);
    float primaryCollided = 0.0f;
    for (int depth = 0;; ++depth) {
        const VoxelRay ray = toVoxel(origin, dir);
        double t0, t1;
        Collision c;
        bool inside = majorants().clip(ray.origin, ray.direction, t0, t1);
        // Clipping narrows the primary ray only (world and voxel rays share t, in mm).
        if (inside && depth == 0) inside = settings_.clipping.clipRay(origin, dir, t0, t1);
        // The scissors cut the primary ray only, as clipping does.
        const CutMask* cut = depth == 0 ? p_.cutMask() : nullptr;
        if (!inside || !sampleCollision(ray, t0, t1, settings_.majorantScale, rng, c, cut)) {
            // Escaped: a scattered path sees the uniform environment; the primary ray shows the
            // background through alpha instead.
            if (depth > 0) radiance += throughput * p_.lighting().ambient;
            break;
        }
        if (depth == 0) primaryCollided = 1.0f;
        if (depth == settings_.maxDepth) break;  // light scattered once more is not counted
        // The collision is real with density sigma_t T; scattering (not absorption) carries the
        // albedo's fraction on, per channel.
        throughput *= albedo(c.voxel);
        if (throughput == glm::vec3(0.0f)) break;
        origin += c.t * dir;
        radiance += throughput * directLight(origin, dir, rng);
        if (depth + 1 >= settings_.rouletteDepth) {
            const double q = std::min(kMaxSurvival,
                                      double(std::max({throughput.r, throughput.g, throughput.b})));
            if (rng.uniform() >= q) break;
            throughput /= float(q);
        }
        dir = samplePhase(dir, rng);
    }
    return glm::vec4(radiance, primaryCollided);
}

void PathTracer::start(const Camera& camera, int width, int height,
                       const PathTraceSettings& settings) {
    if (width <= 0 || height <= 0) throw Error("path tracer: image size must be positive");
    if (settings.maxDepth < 1) throw Error("path tracer: max depth must be at least 1");
    if (settings.rouletteDepth < 1) throw Error("path tracer: roulette depth must be at least 1");
    if (!(std::abs(settings.phaseG) < 1.0f)) {
        throw Error("path tracer: Henyey-Greenstein g must lie in (-1, 1), got " +
                    std::to_string(settings.phaseG));
    }
    if (!(settings.majorantScale > 0.0f)) {
        throw Error("path tracer: majorant scale must be positive");
    }
    majorants();  // throws when the scene was not prepared for path tracing
    camera_ = camera;
    settings_ = settings;
    startSerials_ = p_.serials();
    width_ = width;
    height_ = height;
    samples_ = 0;
    mean_.assign(std::size_t(width) * height, glm::dvec4(0.0));
    m2_.assign(mean_.size(), glm::dvec4(0.0));
}

void PathTracer::accumulate(int samplesPerPixel) {
    if (width_ <= 0) throw Error("path tracer: accumulate() before start()");
    const PreparedScene::Serials& now = p_.serials();
    if (now.volume != startSerials_.volume || now.classification != startSerials_.classification ||
        now.lighting != startSerials_.lighting) {
        throw Error("path tracer: the scene changed since start(); start again");
    }
    if (samplesPerPixel <= 0) return;
    const int tilesX = (width_ + kTileSize - 1) / kTileSize;
    const int tilesY = (height_ + kTileSize - 1) / kTileSize;
    const int first = samples_;
    parallelFor(tilesX * tilesY, settings_.threads, [&](int tile) {
        const int tx = tile % tilesX, ty = tile / tilesX;
        for (int y = ty * kTileSize; y < std::min(height_, (ty + 1) * kTileSize); ++y) {
            for (int x = tx * kTileSize; x < std::min(width_, (tx + 1) * kTileSize); ++x) {
                const std::size_t i = std::size_t(y) * width_ + x;
                const Ray ray = camera_.rayThrough(x + 0.5, y + 0.5, width_, height_);
                glm::dvec4& mean = mean_[i];
                glm::dvec4& m2 = m2_[i];
                for (int s = first; s < first + samplesPerPixel; ++s) {
                    Rng rng(settings_.seed, i, std::uint64_t(s));
                    const glm::dvec4 v(tracePath(ray, rng));
                    const glm::dvec4 delta = v - mean;
                    mean += delta / double(s + 1);
                    m2 += delta * (v - mean);
                }
            }
        }
    });
    samples_ += samplesPerPixel;
}

Image PathTracer::render(const Camera& camera, int width, int height,
                         const PathTraceSettings& settings) {
    start(camera, width, height, settings);
    accumulate(settings.samplesPerPixel);
    return image();
}

Image PathTracer::image() const {
    Image out(width_, height_);
    for (std::size_t i = 0; i < mean_.size(); ++i) out.pixels()[i] = glm::vec4(mean_[i]);
    return out;
}

Image PathTracer::standardError() const {
    Image out(width_, height_);
    const double n = double(samples_);
    for (std::size_t i = 0; i < m2_.size(); ++i) {
        out.pixels()[i] = samples_ < 2 ? glm::vec4(std::numeric_limits<float>::infinity())
                                       : glm::vec4(glm::sqrt(m2_[i] / ((n - 1.0) * n)));
    }
    return out;
}

Estimate PathTracer::transmittanceToLight(glm::dvec3 world, const Light& light, int samples,
                                          const PathTraceSettings& settings) const {
    Estimate e;
    double m2 = 0.0;
    for (int s = 0; s < samples; ++s) {
        // Stream ~0 keeps these numbers apart from every pixel's.
        Rng rng(settings.seed, ~std::uint64_t(0), std::uint64_t(s));
        const double v = transmittance(world, light, settings.majorantScale, rng);
        const double delta = v - e.mean;
        e.mean += delta / double(s + 1);
        m2 += delta * (v - e.mean);
    }
    e.standardError = samples > 1 ? std::sqrt(m2 / (double(samples - 1) * samples)) : 0.0;
    return e;
}

}  // namespace diaphane
