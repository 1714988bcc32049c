#pragma once
// The light volume of method templates-cached on the GPU: core's LightVolume (computed on the
// CPU, incrementally) as one RGBA16F 3D texture per light with linear filtering, each cell's
// factor F premultiplied by whether the cell holds material and that flag in alpha
// (LightVolume::premultipliedFactors), so one filtered fetch and a division reproduce
// LightVolume::factor. Uploaded only when the light volume's content changed.

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "core/LightVolume.h"
#include "render/GlTexture.h"

namespace diaphane::render {

class GpuLightVolume {
public:
    /// Writes every light's cells; allocates textures when the cell grid or the number of
    /// lights changed. Returns the bytes sent. Throws GpuError when a texture cannot be made.
    std::size_t upload(const LightVolume& lightVolume);
    /// Binds light i's texture to unit binding::kLightVolume + i and sets the downsample uniform
    /// (binding::kLightVolumeDownsampleLocation) of `program`.
    void bind(unsigned program) const;

    bool empty() const { return textures_.empty(); }
    std::size_t gpuBytes() const;

private:
    std::vector<GlTexture> textures_;
    glm::ivec3 dims_{0};
    int downsample_ = 1;
};

}  // namespace diaphane::render
