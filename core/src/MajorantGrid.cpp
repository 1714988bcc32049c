#include "core/MajorantGrid.h"
#include "core/ShadowRay.h"

#include <cmath>

namespace diaphane {
namespace {

// Classification::lookup interpolates in float, which can land an ulp above the larger of the
// two table entries; a majorant this much larger is still tight and never below sigma_t.
constexpr float kRoundingMargin = 1.0f + 1e-5f;

}  // namespace

MajorantGrid::MajorantGrid(const BlockGrid& blocks, glm::ivec3 volumeDims,
                           const Classification& classification)
    : cellSize_(blocks.blockSize()), cellDims_(blocks.blockDims()), volumeDims_(volumeDims) {
    majorants_.resize(std::size_t(blocks.blockCount()));
    for (int i = 0; i < blocks.blockCount(); ++i) {
        const glm::vec2 r = blocks.range(i);
        majorants_[std::size_t(i)] = classification.maxSigmaT(r.x, r.y) * kRoundingMargin;
        maxMajorant_ = std::max(maxMajorant_, majorants_[std::size_t(i)]);
    }
}

glm::ivec3 MajorantGrid::cellOf(glm::dvec3 voxel) const {
    glm::ivec3 c;
    for (int a = 0; a < 3; ++a) {
        // Same rule as the ray caster's block lookup: the floor of the coordinate, clamped, so
        // the half voxel outside the outermost centres belongs to the edge cells.
        const double v = std::isnan(voxel[a]) ? 0.0 : voxel[a];
        const int i = int(std::clamp(std::floor(v), 0.0, double(volumeDims_[a] - 1)));
        c[a] = std::min(i / cellSize_, cellDims_[a] - 1);
    }
    return c;
}

bool MajorantGrid::clip(glm::dvec3 o, glm::dvec3 d, double& t0, double& t1) const {
    return clipRayToVolume(o, d, volumeDims_, t0, t1);
}

}  // namespace diaphane
