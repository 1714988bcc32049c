#include "core/TransmittanceGrid.h"

#include <algorithm>
#include <cmath>

namespace diaphane {

float TransmittanceGrid::sample(glm::vec3 voxel) const {
    if (values_.empty()) return 1.0f;
    const float half = 0.5f * float(cellSize_ - 1);
    int i0[3], i1[3];
    float f[3];
    for (int a = 0; a < 3; ++a) {
        const float u = (voxel[a] - half) / float(cellSize_);
        if (!(u >= -1.0f && u <= float(dims_[a]))) return 1.0f;  // outside (or NaN)
        const float x = std::clamp(u, 0.0f, float(dims_[a] - 1));
        const int lo = std::min(int(x), dims_[a] - 1);
        i0[a] = lo;
        i1[a] = std::min(lo + 1, dims_[a] - 1);
        f[a] = x - float(lo);
    }
    float r = 0.0f;
    for (int n = 0; n < 8; ++n) {
        const glm::ivec3 c((n & 1) ? i1[0] : i0[0], (n & 2) ? i1[1] : i0[1],
                           (n & 4) ? i1[2] : i0[2]);
        const float w =
            ((n & 1) ? f[0] : 1 - f[0]) * ((n & 2) ? f[1] : 1 - f[1]) * ((n & 4) ? f[2] : 1 - f[2]);
        r += w * values_[index(c)];
    }
    return r;
}

}  // namespace diaphane
