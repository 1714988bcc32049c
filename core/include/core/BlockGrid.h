#pragma once
// Min/max of the scalar per block of voxels, for empty-space skipping. Each block's range also
// covers the voxels one beyond its faces, because trilinear samples inside the block read them.

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/Classification.h"
#include "core/VolumeSampler.h"

namespace diaphane {

class BlockGrid {
public:
    static constexpr int kDefaultBlockSize = 8;

    BlockGrid() = default;
    BlockGrid(const VolumeSampler& volume, int blockSize = kDefaultBlockSize);
    /// Ranges known already (a brick store's, widened by the neighbours'), blockIndex order.
    BlockGrid(int blockSize, glm::ivec3 blockDims, std::vector<glm::vec2> ranges);

    int blockSize() const { return blockSize_; }
    glm::ivec3 blockDims() const { return blockDims_; }
    int blockCount() const { return blockDims_.x * blockDims_.y * blockDims_.z; }
    int blockIndex(glm::ivec3 b) const { return (b.z * blockDims_.y + b.y) * blockDims_.x + b.x; }
    glm::vec2 range(int block) const { return ranges_[std::size_t(block)]; }

    /// Per block: 1 when some scalar in its range has non-zero extinction.
    std::vector<std::uint8_t> visibility(const Classification& c) const;

private:
    int blockSize_ = kDefaultBlockSize;
    glm::ivec3 blockDims_{0};
    std::vector<glm::vec2> ranges_;
};

}  // namespace diaphane
