#pragma once
// A volume on the GPU: the scalar as a 3D texture (R8 or R16 normalized for integer data, with
// a decode back to scalar units; R32F for float data and for the luminance of colour data), the
// colour of colour data as sRGB RGBA8 (so the texture unit filters in linear RGB, like
// VolumeSampler), and the min/max block grid for empty-space skipping, computed on the GPU.
// Uploaded once; classification edits never touch it.

#include <cstddef>
#include <glm/glm.hpp>

#include "core/BlockGrid.h"
#include "core/Volume.h"
#include "render/GlBuffer.h"
#include "render/GlProgram.h"
#include "render/GlTexture.h"
#include "render/ShaderBlocks.h"

namespace diaphane::render {

class GpuVolume {
public:
    /// Uploads the volume's textures and fills the VolumeBlock uniform buffer. Throws GpuError
    /// when a texture exceeds the GPU's limits or memory.
    GpuVolume(const Volume& volume, int blockSize = BlockGrid::kDefaultBlockSize);

    /// Fills the min/max block grid (block_ranges.comp); once per volume.
    void computeBlockRanges(const GlProgram& blockRanges) const;
    /// Binds the volume textures and block textures to their units and the uniform block.
    void bind() const;

    const VolumeBlock& block() const { return block_; }
    glm::ivec3 dims() const { return glm::ivec3(block_.dims); }
    glm::ivec3 blockDims() const { return glm::ivec3(block_.blockDims); }
    bool hasColor() const { return bool(color_); }
    GLenum scalarFormat() const { return scalar_.internalFormat(); }
    const GlTexture& blockRanges() const { return blockRanges_; }
    const GlTexture& blockVisible() const { return blockVisible_; }
    /// Bytes sent to the GPU by the upload, and bytes the textures hold.
    std::size_t uploadedBytes() const { return uploadedBytes_; }
    std::size_t gpuBytes() const;

private:
    void uploadScalars(const Volume& volume);
    void uploadColors(const Volume& volume);

    VolumeBlock block_;
    GlTexture scalar_;
    GlTexture color_;
    GlTexture blockRanges_;   // RG32F: min, max scalar per block
    GlTexture blockVisible_;  // R8UI: written by block_visibility.comp per classification
    GlBuffer uniforms_;
    std::size_t uploadedBytes_ = 0;
};

}  // namespace diaphane::render
