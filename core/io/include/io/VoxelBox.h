#pragma once
// A box of voxels in a volume's index space: begin inclusive, end exclusive.

#include <glm/glm.hpp>

namespace diaphane::io {

struct VoxelBox {
    glm::ivec3 begin{0};
    glm::ivec3 end{0};

    glm::ivec3 size() const { return end - begin; }
    bool empty() const { return end.x <= begin.x || end.y <= begin.y || end.z <= begin.z; }
    bool operator==(const VoxelBox&) const = default;
};

}  // namespace diaphane::io
