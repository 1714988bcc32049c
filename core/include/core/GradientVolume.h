#pragma once
// The scalar's central differences per voxel, built once per volume for the CPU caster's
// shading: a lit sample interpolates one gradient (8 corners) instead of taking six trilinear
// scalar samples. Because a one-voxel shift keeps a sample's trilinear weights, the trilinear
// interpolation of the per-voxel differences equals VolumeSampler::gradient exactly (up to float
// rounding) wherever the sample lies one voxel inside the cells; outside that margin gradient()
// answers with the sampler's own clamped differences, so the images stay the same.
//
// Stored as three int16 per voxel (6 bytes). Integer data whose differences fit (CT: 12-13 bit
// values) is stored exactly; otherwise each axis is quantised to 1/32767 of its largest
// difference.

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/VolumeSampler.h"

namespace diaphane {

class GradientVolume {
public:
    GradientVolume() = default;
    /// Built from the sampler's scalars on `threads` threads (0: all cores); deterministic.
    explicit GradientVolume(const VolumeSampler& sampler, int threads = 0);

    bool empty() const { return diffs_.empty(); }
    std::size_t bytes() const { return diffs_.size() * sizeof(Diff); }
    /// Whether every difference is stored exactly (integer data whose differences fit int16).
    bool exact() const { return exact_; }

    /// VolumeSampler::gradient(v) of the sampler this was built from.
    glm::vec3 gradient(const VolumeSampler& sampler, glm::vec3 v) const {
        if (!(v.x >= 1.0f && v.y >= 1.0f && v.z >= 1.0f && v.x < maxIndex_.x - 1.0f &&
              v.y < maxIndex_.y - 1.0f && v.z < maxIndex_.z - 1.0f)) {
            return sampler.gradient(v);
        }
        const int i = int(v.x), j = int(v.y), k = int(v.z);
        const glm::vec3 f = v - glm::vec3(float(i), float(j), float(k));
        const std::ptrdiff_t sy = dims_.x, sz = std::ptrdiff_t(dims_.x) * dims_.y;
        const Diff* c = diffs_.data() + (std::ptrdiff_t(k) * dims_.y + j) * dims_.x + i;
        auto at = [c](std::ptrdiff_t o) {
            return glm::vec3(float(c[o][0]), float(c[o][1]), float(c[o][2]));
        };
        auto lerp = [](glm::vec3 a, glm::vec3 b, float t) { return a + t * (b - a); };
        const glm::vec3 c00 = lerp(at(0), at(1), f.x), c10 = lerp(at(sy), at(sy + 1), f.x);
        const glm::vec3 c01 = lerp(at(sz), at(sz + 1), f.x);
        const glm::vec3 c11 = lerp(at(sz + sy), at(sz + sy + 1), f.x);
        return lerp(lerp(c00, c10, f.y), lerp(c01, c11, f.y), f.z) * decode_;
    }

private:
    using Diff = std::array<std::int16_t, 3>;
    glm::ivec3 dims_{0};
    glm::vec3 maxIndex_{0.0f};
    /// Per axis: stored difference to scalar units per mm (1 / (2 spacing quantisation)).
    glm::vec3 decode_{0.0f};
    bool exact_ = false;
    std::vector<Diff> diffs_;
};

}  // namespace diaphane
