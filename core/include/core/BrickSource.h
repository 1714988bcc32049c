#pragma once
// Where the out-of-core renderers read bricks from: a multi-resolution pyramid of bricked
// levels (io::StoreBrickSource adapts the HDF5 brick store). core/ knows no file format; this
// interface is all the brick cache (BrickCache) and the streamed volume (StreamedVolume) see.

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>

#include "core/ScalarType.h"

namespace diaphane {

/// One level of the pyramid, in its own voxels.
struct BrickLevel {
    glm::ivec3 dims{0};        ///< voxels along i, j, k
    glm::ivec3 brickSize{0};   ///< voxels of a brick; bricks at the far edges are cut off
    glm::ivec3 brickCount{0};  ///< bricks along i, j, k
    /// Level-0 voxels per voxel of this level along each axis: voxel v is the centre of level-0
    /// voxels [v * factor, (v + 1) * factor).
    glm::ivec3 factor{1};

    int brickIndex(glm::ivec3 b) const { return (b.z * brickCount.y + b.y) * brickCount.x + b.x; }
    int bricks() const { return brickCount.x * brickCount.y * brickCount.z; }
    glm::ivec3 brickOf(int index) const {
        return {index % brickCount.x, (index / brickCount.x) % brickCount.y,
                index / (brickCount.x * brickCount.y)};
    }
    /// First voxel and voxel count of brick b.
    glm::ivec3 brickBegin(glm::ivec3 b) const { return b * brickSize; }
    glm::ivec3 brickExtent(glm::ivec3 b) const { return glm::min(brickSize, dims - b * brickSize); }
};

class BrickSource {
public:
    virtual ~BrickSource() = default;

    /// Voxel type of readBrick: UInt8, Int16, UInt16 or RGB8.
    virtual ScalarType type() const = 0;
    virtual int levelCount() const = 0;
    virtual BrickLevel level(int level) const = 0;
    /// Level 0's spacing (mm) and voxel (i, j, k, 1) to world (mm, LPS), as Volume makes it.
    virtual glm::dvec3 spacing() const = 0;
    virtual glm::dmat4 worldFromVoxel() const = 0;
    /// Smallest and largest scalar (luma for RGB8) of level 0, when known.
    virtual std::optional<glm::dvec2> valueRange() const = 0;
    /// Stored minimum and maximum scalar of a brick, nullopt when the source has none.
    virtual std::optional<glm::vec2> brickRange(int level, glm::ivec3 brick) const = 0;
    /// Reads a brick's voxels (i fastest; RGB8 as r, g, b bytes) into dst. Thread-safe. Throws
    /// diaphane::Error naming the file, the level and the brick when it cannot be read.
    virtual void readBrick(int level, glm::ivec3 brick, void* dst) const = 0;
};

}  // namespace diaphane
