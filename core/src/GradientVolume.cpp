#include "core/GradientVolume.h"

#include <algorithm>
#include <cmath>

#include "core/Parallel.h"

namespace diaphane {
namespace {

constexpr float kMaxStored = 32767.0f;

}  // namespace

GradientVolume::GradientVolume(const VolumeSampler& sampler, int threads)
    : dims_(sampler.dims()), maxIndex_(glm::vec3(sampler.dims() - 1)) {
    const glm::ivec3 d = dims_;
    const std::size_t sy = std::size_t(d.x), sz = std::size_t(d.x) * d.y;
    // The difference along axis a at voxel (i, j, k), neighbours clamped to the grid (the
    // interior, the only part gradient() reads, never clamps).
    auto difference = [&](int a, int i, int j, int k) {
        const int idx[3] = {i, j, k};
        int lo[3] = {i, j, k}, hi[3] = {i, j, k};
        lo[a] = std::max(idx[a] - 1, 0);
        hi[a] = std::min(idx[a] + 1, d[a] - 1);
        return sampler.voxelScalar(hi[0], hi[1], hi[2]) - sampler.voxelScalar(lo[0], lo[1], lo[2]);
    };
    // Pass 1, per slice: the largest difference per axis and whether all are integers.
    std::vector<glm::vec3> sliceMax(std::size_t(d.z), glm::vec3(0.0f));
    std::vector<std::uint8_t> sliceInteger(std::size_t(d.z), 1);
    parallelFor(d.z, threads, [&](int k) {
        glm::vec3 m(0.0f);
        bool integer = true;
        for (int j = 0; j < d.y; ++j) {
            for (int i = 0; i < d.x; ++i) {
                for (int a = 0; a < 3; ++a) {
                    const float g = difference(a, i, j, k);
                    m[a] = std::max(m[a], std::abs(g));
                    integer = integer && g == std::nearbyint(g);
                }
            }
        }
        sliceMax[std::size_t(k)] = m;
        sliceInteger[std::size_t(k)] = integer ? 1 : 0;
    });
    glm::vec3 largest(0.0f);
    exact_ = true;
    for (int k = 0; k < d.z; ++k) {
        largest = glm::max(largest, sliceMax[std::size_t(k)]);
        exact_ = exact_ && sliceInteger[std::size_t(k)] != 0;
    }
    exact_ =
        exact_ && largest.x <= kMaxStored && largest.y <= kMaxStored && largest.z <= kMaxStored;
    glm::vec3 encode(1.0f);
    if (!exact_) {
        for (int a = 0; a < 3; ++a) encode[a] = largest[a] > 0.0f ? kMaxStored / largest[a] : 1.0f;
    }
    const glm::dvec3 spacing = sampler.spacing();
    for (int a = 0; a < 3; ++a) decode_[a] = float(0.5 / spacing[a] / double(encode[a]));
    // Pass 2: store.
    diffs_.resize(sz * std::size_t(d.z));
    parallelFor(d.z, threads, [&](int k) {
        for (int j = 0; j < d.y; ++j) {
            for (int i = 0; i < d.x; ++i) {
                Diff& out = diffs_[std::size_t(k) * sz + std::size_t(j) * sy + std::size_t(i)];
                for (int a = 0; a < 3; ++a) {
                    const float g = std::nearbyint(difference(a, i, j, k) * encode[a]);
                    out[std::size_t(a)] = std::int16_t(std::clamp(g, -kMaxStored, kMaxStored));
                }
            }
        }
    });
}

}  // namespace diaphane
