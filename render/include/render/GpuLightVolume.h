#pragma once
// The light volume of method templates-cached on the GPU: core's LightVolume (computed on the
// CPU, incrementally) as one RGBA16F 3D texture per light with linear filtering, each cell's
// factor F premultiplied by whether the cell holds material and that flag in alpha
// (LightVolume::premultipliedFactors), so one filtered fetch and a division reproduce
// LightVolume::factor. Uploaded only when the light volume's content changed; or built on the
// GPU (build(): light_volume_build.comp, after transmittance_sweep.comp for the global shadow),
// with no read-back: the same cells within RGBA16F rounding (GpuLightVolumeBuildTest).

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "core/LightVolume.h"
#include "render/GlBuffer.h"
#include "render/GlTexture.h"
#include "render/GpuClassification.h"
#include "render/GpuLightVolumeBuild.h"
#include "render/GpuPrograms.h"
#include "render/GpuTemplates.h"
#include "render/GpuTransmittanceSweep.h"
#include "render/GpuVolume.h"

namespace diaphane::render {

class GpuLightVolume {
public:
    /// Computes every light's cells on the GPU for `settings.lightVolume` (downsample, global
    /// shadow, templates per cell) and `settings`' template switches, as LightVolume::build
    /// does on the CPU. With `timed` each stage is waited for and timed (wall clock to glFinish).
    GpuLightVolumeBuildStats build(GpuPrograms& programs, const GpuVolume& volume,
                                   const GpuClassification& classification,
                                   const GpuTemplates& templates, const Lighting& lighting,
                                   const RenderSettings& settings,
                                   const GpuLightVolumeInputs& inputs, bool timed = false);
    /// Light i's texture (tests: GpuTransmittanceSweep::read-like read-backs).
    const GlTexture& texture(int light) const { return textures_.at(std::size_t(light)); }
    /// Writes every light's cells; allocates textures when the cell grid or the number of
    /// lights changed. Returns the bytes sent. Throws GpuError when a texture cannot be made.
    std::size_t upload(const LightVolume& lightVolume);
    /// Binds light i's texture to unit binding::kLightVolume + i and sets the downsample uniform
    /// (binding::kLightVolumeDownsampleLocation) of `program`.
    void bind(unsigned program) const;

    bool empty() const { return textures_.empty(); }
    std::size_t gpuBytes() const;

private:
    /// Textures for `lights` lights of `dims` cells (kept when they already are).
    void allocate(glm::ivec3 dims, int lights);

    std::vector<GlTexture> textures_;
    std::vector<GlTexture> shadow_;  ///< per light, the global-shadow transmittance (GPU builds)
    GpuTransmittanceSweep sweep_;
    GlBuffer lighting_, frame_, stats_;
    glm::ivec3 dims_{0};
    int downsample_ = 1;
};

}  // namespace diaphane::render
