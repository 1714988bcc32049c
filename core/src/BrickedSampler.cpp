#include "core/BrickedSampler.h"

#include <algorithm>

#include "core/Check.h"
#include "core/Image.h"
#include "core/VolumeSampler.h"

namespace diaphane {
namespace {

float lerp(float a, float b, float t) { return a + t * (b - a); }

// VolumeSampler::trilinear's arithmetic on corners in Weights order.
float lerpForm(const float c[8], const float f[3]) {
    const float c00 = lerp(c[0], c[1], f[0]), c10 = lerp(c[2], c[3], f[0]);
    const float c01 = lerp(c[4], c[5], f[0]), c11 = lerp(c[6], c[7], f[0]);
    return lerp(lerp(c00, c10, f[1]), lerp(c01, c11, f[1]), f[2]);
}

// VolumeSampler's weighted sum (its clamped path and its colour).
template <typename T>
T weightsForm(const T c[8], const float f[3]) {
    T r(0.0f);
    for (int n = 0; n < 8; ++n) {
        const int dx = n & 1, dy = (n >> 1) & 1, dz = n >> 2;
        const float w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
        r += w * c[n];
    }
    return r;
}

// The 8 corner values of the cell lo..hi at one level, fetched through fetch(brick, local
// offset) for resident bricks and constant(brick) for transparent ones; false when a corner's
// brick is missing.
template <typename T, typename Fetch, typename Constant>
bool gather(const BrickedSampler::Level& l, const int lo[3], const int hi[3], T out[8],
            Fetch&& fetch, Constant&& constant) {
    const glm::ivec3 bs = l.grid.brickSize;
    const glm::ivec3 b0(lo[0] / bs.x, lo[1] / bs.y, lo[2] / bs.z);
    const glm::ivec3 b1(hi[0] / bs.x, hi[1] / bs.y, hi[2] / bs.z);
    if (b0 == b1) {
        // One brick holds the cell (most samples).
        const int index = l.grid.brickIndex(b0);
        const std::uint8_t state = l.state[std::size_t(index)];
        if (state == BrickedSampler::kMissing) return false;
        if (state == BrickedSampler::kConstant) {
            for (int n = 0; n < 8; ++n) out[n] = constant(index);
            return true;
        }
        const glm::ivec3 e = l.grid.brickExtent(b0), o = b0 * bs;
        const std::size_t sy = std::size_t(e.x), sz = std::size_t(e.x) * std::size_t(e.y);
        const std::size_t x[2] = {std::size_t(lo[0] - o.x), std::size_t(hi[0] - o.x)};
        const std::size_t y[2] = {std::size_t(lo[1] - o.y) * sy, std::size_t(hi[1] - o.y) * sy};
        const std::size_t z[2] = {std::size_t(lo[2] - o.z) * sz, std::size_t(hi[2] - o.z) * sz};
        for (int n = 0; n < 8; ++n) out[n] = fetch(index, x[n & 1] + y[(n >> 1) & 1] + z[n >> 2]);
        return true;
    }
    for (int n = 0; n < 8; ++n) {
        const glm::ivec3 v(n & 1 ? hi[0] : lo[0], (n >> 1) & 1 ? hi[1] : lo[1],
                           n >> 2 ? hi[2] : lo[2]);
        const glm::ivec3 b = v / bs;
        const int index = l.grid.brickIndex(b);
        const std::uint8_t state = l.state[std::size_t(index)];
        if (state == BrickedSampler::kMissing) return false;
        if (state == BrickedSampler::kConstant) {
            out[n] = constant(index);
            continue;
        }
        const glm::ivec3 e = l.grid.brickExtent(b), q = v - b * bs;
        out[n] = fetch(index,
                       (std::size_t(q.z) * std::size_t(e.y) + std::size_t(q.y)) * std::size_t(e.x) +
                           std::size_t(q.x));
    }
    return true;
}

}  // namespace

BrickedSampler::BrickedSampler(glm::dvec3 spacing, bool color, std::vector<Level> levels,
                               std::vector<std::uint8_t> chosen,
                               std::vector<std::shared_ptr<const BrickCache::Brick>> held)
    : spacing_(spacing),
      color_(color),
      levels_(std::move(levels)),
      chosen_(std::move(chosen)),
      held_(std::move(held)) {
    DIAPHANE_CHECK(!levels_.empty());
    const BrickLevel& g = levels_.front().grid;
    dims_ = g.dims;
    blockSize_ = g.brickSize.x;
    blockDims_ = g.brickCount;
    DIAPHANE_CHECK(chosen_.size() == std::size_t(g.bricks()));
    invTwoSpacing_ = glm::vec3(0.5 / spacing_);
}

int BrickedSampler::blockOf(glm::vec3 v) const {
    int b[3];
    for (int a = 0; a < 3; ++a) {
        const float x = v[a] < 0.0f ? 0.0f : v[a];  // also NaN -> the last clamp below
        int i = x == x ? int(x) / blockSize_ : 0;
        b[a] = std::min(i, blockDims_[a] - 1);
    }
    return (b[2] * blockDims_.y + b[1]) * blockDims_.x + b[0];
}

glm::vec3 BrickedSampler::levelCoordinate(const Level& l, int level, glm::vec3 v) {
    if (level == 0) return v;
    return (v + 0.5f) / glm::vec3(l.grid.factor) - 0.5f;
}

BrickedSampler::Corners BrickedSampler::cornersAt(const Level& l, glm::vec3 x) const {
    Corners c;
    c.insideCells = true;
    for (int a = 0; a < 3; ++a) {
        const float maxIndex = float(l.grid.dims[a] - 1);
        c.insideCells = c.insideCells && x[a] >= 0.0f && x[a] < maxIndex;
        float xa = x[a] < 0.0f ? 0.0f : (x[a] > maxIndex ? maxIndex : x[a]);
        if (xa != xa) xa = 0.0f;
        int lo = int(xa);
        if (lo > l.grid.dims[a] - 1) lo = l.grid.dims[a] - 1;
        c.lo[a] = lo;
        c.hi[a] = lo + 1 < l.grid.dims[a] ? lo + 1 : lo;
        c.f[a] = xa - float(lo);
    }
    return c;
}

bool BrickedSampler::gatherScalars(const Level& l, const Corners& c, float out[8]) const {
    return gather<float>(
        l, c.lo, c.hi, out,
        [&](int brick, std::size_t at) { return l.scalars[std::size_t(brick)][at]; },
        [&](int brick) { return l.constant[std::size_t(brick)]; });
}

float BrickedSampler::sampleAtLevel(int level, glm::vec3 v, bool& ok) const {
    const Level& l = levels_[std::size_t(level)];
    const Corners c = cornersAt(l, levelCoordinate(l, level, v));
    float corner[8];
    ok = gatherScalars(l, c, corner);
    if (!ok) return 0.0f;
    return c.insideCells ? lerpForm(corner, c.f) : weightsForm(corner, c.f);
}

float BrickedSampler::sampleScalar(int level, glm::vec3 v) const {
    bool ok;
    const float s = sampleAtLevel(level, v, ok);
    if (ok) return s;
    return sampleAtLevel(int(levels_.size()) - 1, v, ok);  // always resident
}

glm::vec3 BrickedSampler::color(glm::vec3 v) const {
    if (!color_) return glm::vec3(1.0f);
    const auto at = [&](int level, glm::vec3& out) {
        const Level& l = levels_[std::size_t(level)];
        const Corners c = cornersAt(l, levelCoordinate(l, level, v));
        glm::vec3 corner[8];
        if (!gather<glm::vec3>(
                l, c.lo, c.hi, corner,
                [&](int brick, std::size_t i) { return l.colors[std::size_t(brick)][i]; },
                [&](int brick) {
                    return glm::vec3(srgbDecode(l.constant[std::size_t(brick)] / 255.0f));
                })) {
            return false;
        }
        out = weightsForm(corner, c.f);
        return true;
    };
    glm::vec3 out(1.0f);
    if (!at(levelAt(v), out)) at(int(levels_.size()) - 1, out);
    return out;
}

glm::vec3 BrickedSampler::gradient(glm::vec3 v) const {
    const int level = levelAt(v);
    const Level& l0 = levels_.front();
    if (level == 0 && v.x >= 1.0f && v.y >= 1.0f && v.z >= 1.0f &&
        v.x < float(dims_.x - 1) - 1.0f && v.y < float(dims_.y - 1) - 1.0f &&
        v.z < float(dims_.z - 1) - 1.0f) {
        // VolumeSampler's fast path: six cells one voxel from v's, at v's fraction.
        const int i[3] = {int(v.x), int(v.y), int(v.z)};
        const float f[3] = {v.x - float(i[0]), v.y - float(i[1]), v.z - float(i[2])};
        glm::vec3 g(0.0f);
        bool ok = true;
        for (int a = 0; a < 3 && ok; ++a) {
            float side[2];
            for (int s = 0; s < 2 && ok; ++s) {
                int lo[3] = {i[0], i[1], i[2]}, hi[3];
                lo[a] += s ? 1 : -1;
                for (int b = 0; b < 3; ++b) hi[b] = lo[b] + 1;
                float corner[8];
                ok = gatherScalars(
                    l0,
                    Corners{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}, {f[0], f[1], f[2]}, true},
                    corner);
                side[s] = ok ? lerpForm(corner, f) : 0.0f;
            }
            g[a] = (side[1] - side[0]) * invTwoSpacing_[a];
        }
        if (ok) return g;
    }
    if (level == 0) {
        return VolumeSampler::centralDifferences([&](glm::vec3 p) { return sampleScalar(0, p); }, v,
                                                 dims_, invTwoSpacing_);
    }
    // One voxel of this sample's level apart (closer, they would see its trilinear cells as
    // facets: banded shading).
    const glm::vec3 f(levels_[std::size_t(level)].grid.factor);
    return VolumeSampler::centralDifferences(
        [&](glm::vec3 p) { return sampleScalar(level, v + (p - v) * f); }, v, dims_,
        invTwoSpacing_ / f);
}

}  // namespace diaphane
