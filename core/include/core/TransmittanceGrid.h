#pragma once
// Transmittance to one light on a grid of cells (cell centres at voxel c * cellSize +
// (cellSize - 1) / 2), read with trilinear interpolation; 1 outside the grid.

#include <glm/glm.hpp>
#include <vector>

namespace diaphane {

class TransmittanceGrid {
public:
    TransmittanceGrid() = default;
    TransmittanceGrid(glm::ivec3 dims, int cellSize)
        : dims_(dims), cellSize_(cellSize), values_(std::size_t(dims.x) * dims.y * dims.z, 1.0f) {}

    glm::ivec3 dims() const { return dims_; }
    int cellSize() const { return cellSize_; }
    float& at(glm::ivec3 c) { return values_[index(c)]; }
    float at(glm::ivec3 c) const { return values_[index(c)]; }
    std::size_t index(glm::ivec3 c) const {
        return (std::size_t(c.z) * dims_.y + c.y) * dims_.x + c.x;
    }
    const std::vector<float>& values() const { return values_; }

    /// Trilinear at a full-resolution voxel coordinate.
    float sample(glm::vec3 voxel) const;

private:
    glm::ivec3 dims_{0};
    int cellSize_ = 1;
    std::vector<float> values_;
};

}  // namespace diaphane
