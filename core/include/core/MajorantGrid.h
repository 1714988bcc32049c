#pragma once
// Upper bounds of the extinction per block of voxels, for delta and ratio tracking (METHOD.md §7).
// A cell's majorant is the largest sigma_t the classification takes over the cell's scalar range
// (BlockGrid's min/max, which includes the voxels one beyond the cell that its trilinear samples
// read), not sigma_t at the voxels: a transfer function can peak between two voxel values, and a
// majorant below sigma_t would bias every estimate without any visible sign.

#include <algorithm>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "core/BlockGrid.h"
#include "core/Classification.h"

namespace diaphane {

class MajorantGrid {
public:
    MajorantGrid() = default;
    /// volumeDims: voxels of the volume the blocks were built from (the box is
    /// [-0.5, dims - 0.5] in voxel coordinates).
    MajorantGrid(const BlockGrid& blocks, glm::ivec3 volumeDims,
                 const Classification& classification);

    /// Cells are cubes of cellSize() voxels; cell c covers voxel coordinates
    /// [c * size, (c + 1) * size), the first and last reaching the box faces.
    int cellSize() const { return cellSize_; }
    glm::ivec3 cellDims() const { return cellDims_; }
    /// Majorant of a cell, per millimetre.
    float majorant(glm::ivec3 cell) const {
        return majorants_[std::size_t((cell.z * cellDims_.y + cell.y) * cellDims_.x + cell.x)];
    }
    /// The cell holding a continuous voxel coordinate, clamped to the grid.
    glm::ivec3 cellOf(glm::dvec3 voxel) const;
    /// Largest majorant of all cells, per millimetre.
    float maxMajorant() const { return maxMajorant_; }

    /// Interval [t0, t1] of the ray origin + t * direction (voxel coordinates) inside the volume
    /// box, clipped to t >= 0; false when the ray misses it.
    bool clip(glm::dvec3 origin, glm::dvec3 direction, double& t0, double& t1) const;

    /// Walks the cells the ray origin + t * direction (voxel coordinates; t in any unit, usually
    /// millimetres along a unit world direction) crosses between tBegin and tEnd, front to back,
    /// calling segment(tEnter, tExit, majorant) for each until it returns false. [tBegin, tEnd]
    /// must lie inside the volume box (see clip()).
    template <typename Segment>
    void traverse(glm::dvec3 origin, glm::dvec3 direction, double tBegin, double tEnd,
                  Segment&& segment) const;

private:
    int cellSize_ = BlockGrid::kDefaultBlockSize;
    glm::ivec3 cellDims_{0};
    glm::ivec3 volumeDims_{0};
    std::vector<float> majorants_;
    float maxMajorant_ = 0.0f;
};

template <typename Segment>
void MajorantGrid::traverse(glm::dvec3 o, glm::dvec3 d, double tBegin, double tEnd,
                            Segment&& segment) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // Amanatides-Woo 3D DDA. Crossings are recomputed from the face positions rather than
    // accumulated, so long rays do not drift; where rounding puts a sample a hair into the
    // neighbouring cell, the one-voxel overlap of the cells' scalar ranges still bounds it.
    glm::ivec3 cell = cellOf(o + tBegin * d);
    glm::ivec3 step(0);
    glm::dvec3 tNext(kInf);
    auto crossing = [&](int a) {
        const bool last = step[a] > 0 ? cell[a] + 1 >= cellDims_[a] : cell[a] <= 0;
        if (step[a] == 0 || last) return kInf;
        const double face = double((cell[a] + (step[a] > 0 ? 1 : 0)) * cellSize_);
        return (face - o[a]) / d[a];
    };
    for (int a = 0; a < 3; ++a) {
        step[a] = d[a] > 0.0 ? 1 : (d[a] < 0.0 ? -1 : 0);
        tNext[a] = crossing(a);
    }
    double t = tBegin;
    for (;;) {
        const int axis =
            tNext.x <= tNext.y ? (tNext.x <= tNext.z ? 0 : 2) : (tNext.y <= tNext.z ? 1 : 2);
        const double tExit = std::min(tNext[axis], tEnd);
        if (tExit > t && !segment(t, tExit, majorant(cell))) return;
        if (tNext[axis] >= tEnd) return;
        t = std::max(t, tExit);
        cell[axis] += step[axis];
        tNext[axis] = crossing(axis);
    }
}

}  // namespace diaphane
