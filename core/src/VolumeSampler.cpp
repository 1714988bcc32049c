#include "core/VolumeSampler.h"

#include <cmath>

#include "core/Image.h"

namespace diaphane {

VolumeSampler::VolumeSampler(const Volume& volume)
    : dims_(volume.dims()),
      maxIndex_(glm::vec3(volume.dims() - 1)),
      spacing_(volume.spacing()),
      labelMap_(volume.labelMap) {
    invTwoSpacing_ = glm::vec3(0.5 / spacing_);
    const std::size_t n = volume.voxelCount();
    scalars_.resize(n);
    // NaN and infinite voxels become the range's ends, so every renderer classifies them alike.
    const glm::dvec2 range = volume.valueRange();
    for (std::size_t i = 0; i < n; ++i) {
        float v = volume.scalarAt(i);
        if (std::isnan(v)) v = float(range.x);
        if (std::isinf(v)) v = v > 0 ? float(range.y) : float(range.x);
        scalars_[i] = v;
    }
    if (volume.isColor()) {
        float decode[256];
        for (int b = 0; b < 256; ++b) decode[b] = srgbDecode(b / 255.0f);
        color_.resize(n);
        const std::uint8_t* p = volume.bytes();
        for (std::size_t i = 0; i < n; ++i) {
            color_[i] = {decode[p[3 * i]], decode[p[3 * i + 1]], decode[p[3 * i + 2]]};
        }
    }
}

}  // namespace diaphane
