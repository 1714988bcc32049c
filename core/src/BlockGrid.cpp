#include "core/BlockGrid.h"

#include <algorithm>
#include <utility>

namespace diaphane {

BlockGrid::BlockGrid(const VolumeSampler& volume, int blockSize) : blockSize_(blockSize) {
    const glm::ivec3 d = volume.dims();
    blockDims_ = (d + blockSize - 1) / blockSize;
    ranges_.assign(std::size_t(blockCount()), glm::vec2(0.0f));
    for (int bz = 0; bz < blockDims_.z; ++bz)
        for (int by = 0; by < blockDims_.y; ++by)
            for (int bx = 0; bx < blockDims_.x; ++bx) {
                const glm::ivec3 b(bx, by, bz);
                const glm::ivec3 lo = glm::max(b * blockSize - 1, glm::ivec3(0));
                const glm::ivec3 hi = glm::min((b + 1) * blockSize + 1, d - 1);
                float mn = volume.voxelScalar(lo.x, lo.y, lo.z), mx = mn;
                for (int k = lo.z; k <= hi.z; ++k)
                    for (int j = lo.y; j <= hi.y; ++j)
                        for (int i = lo.x; i <= hi.x; ++i) {
                            const float v = volume.voxelScalar(i, j, k);
                            mn = std::min(mn, v);
                            mx = std::max(mx, v);
                        }
                ranges_[std::size_t(blockIndex(b))] = {mn, mx};
            }
}

BlockGrid::BlockGrid(int blockSize, glm::ivec3 blockDims, std::vector<glm::vec2> ranges)
    : blockSize_(blockSize), blockDims_(blockDims), ranges_(std::move(ranges)) {}

std::vector<std::uint8_t> BlockGrid::visibility(const Classification& c) const {
    std::vector<std::uint8_t> v(ranges_.size());
    for (std::size_t i = 0; i < ranges_.size(); ++i) {
        v[i] = c.anyVisible(ranges_[i].x, ranges_[i].y) ? 1 : 0;
    }
    return v;
}

}  // namespace diaphane
