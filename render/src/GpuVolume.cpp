#include "render/GpuVolume.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/Check.h"
#include "core/SharedConstants.h"

namespace diaphane::render {
namespace {

// Slabs of whole slices of at most this many bytes keep the staging memory small for large
// volumes.
constexpr std::size_t kSlabBytes = std::size_t(16) << 20;

int slicesPerSlab(glm::ivec3 dims, std::size_t bytesPerVoxel) {
    const std::size_t slice = std::size_t(dims.x) * std::size_t(dims.y) * bytesPerVoxel;
    return int(std::clamp<std::size_t>(kSlabBytes / std::max<std::size_t>(slice, 1), 1,
                                       std::size_t(dims.z)));
}

// Saves and restores the unpack alignment around an upload: the GUI's own code may rely on it.
class UnpackAlignment {
public:
    UnpackAlignment() {
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &saved_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    }
    ~UnpackAlignment() { glPixelStorei(GL_UNPACK_ALIGNMENT, saved_); }
    UnpackAlignment(const UnpackAlignment&) = delete;
    UnpackAlignment& operator=(const UnpackAlignment&) = delete;

private:
    GLint saved_ = 4;
};

}  // namespace

GpuVolume::GpuVolume(const Volume& volume, int blockSize) {
    DIAPHANE_CHECK(!volume.empty());
    DIAPHANE_CHECK_GE(blockSize, 1);
    const glm::ivec3 dims = volume.dims();
    const glm::dvec3 spacing = volume.spacing();
    block_.voxelFromWorld = glm::mat4(volume.voxelFromWorld());
    block_.worldFromVoxel = glm::mat4(volume.worldFromVoxel());
    // The sampler's gradient is per mm along the voxel axes; the linear part of worldFromVoxel
    // is direction x diag(spacing), so dividing by the spacing leaves the rotation.
    const glm::dmat3 worldFromVoxelLinear(volume.worldFromVoxel());
    const glm::dmat3 inverseSpacing(glm::dvec3(1.0 / spacing.x, 0.0, 0.0),
                                    glm::dvec3(0.0, 1.0 / spacing.y, 0.0),
                                    glm::dvec3(0.0, 0.0, 1.0 / spacing.z));
    block_.worldFromVoxelGradient = glm::mat4(glm::mat3(worldFromVoxelLinear * inverseSpacing));
    block_.dims = glm::ivec4(dims, volume.isColor() ? 1 : 0);
    block_.blockDims = glm::ivec4((dims + blockSize - 1) / blockSize, blockSize);
    // w: for a label map the scale of its indicator gradient (core/LabelOptics.h), 0 otherwise.
    const double maxSpacing = std::max({spacing.x, spacing.y, spacing.z});
    block_.invTwoSpacing =
        glm::vec4(glm::vec3(0.5 / spacing),
                  volume.labelMap ? shared::kLabelGradientScale * float(maxSpacing) : 0.0f);

    uploadScalars(volume);
    if (volume.isColor()) uploadColors(volume);
    blockVisible_ =
        GlTexture::create(GL_TEXTURE_3D, GL_R8UI, blockDims(), "the block visibility grid");
    uniforms_ = GlBuffer::create(sizeof block_, &block_, "the volume uniform block");
}

void GpuVolume::uploadScalars(const Volume& volume) {
    const glm::ivec3 dims = volume.dims();
    const ScalarType type = volume.type();
    GLenum format = GL_R32F;
    if (type == ScalarType::UInt8) {
        format = GL_R8;
        block_.scalarDecode = glm::vec4(255.0f, 0.0f, 0.0f, 0.0f);
    } else if (type == ScalarType::UInt16 || type == ScalarType::Int16) {
        // Normalized 16 bits hold every value exactly and filter in hardware; signed data is
        // stored with a bias of 32768 because SNORM maps both -32768 and -32767 to -1.
        format = GL_R16;
        block_.scalarDecode =
            glm::vec4(65535.0f, type == ScalarType::Int16 ? -32768.0f : 0.0f, 0.0f, 0.0f);
    } else {
        block_.scalarDecode = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
    }
    scalar_ = GlTexture::create(GL_TEXTURE_3D, format, dims, "the volume texture");
    scalar_.setSampling(GL_LINEAR);

    const UnpackAlignment alignment;
    const std::size_t texel = bytesPerTexel(format);
    const int slab = slicesPerSlab(dims, texel);
    const std::size_t sliceVoxels = std::size_t(dims.x) * std::size_t(dims.y);
    const glm::dvec2 range = volume.valueRange();
    std::vector<std::uint16_t> shorts;
    std::vector<float> floats;
    for (int z0 = 0; z0 < dims.z; z0 += slab) {
        const int nz = std::min(slab, dims.z - z0);
        const std::size_t first = std::size_t(z0) * sliceVoxels;
        const std::size_t n = std::size_t(nz) * sliceVoxels;
        const void* data = nullptr;
        GLenum dataType = GL_FLOAT;
        if (type == ScalarType::UInt8) {
            data = volume.bytes() + first;
            dataType = GL_UNSIGNED_BYTE;
        } else if (type == ScalarType::UInt16) {
            data = volume.bytes() + 2 * first;
            dataType = GL_UNSIGNED_SHORT;
        } else if (type == ScalarType::Int16) {
            shorts.resize(n);
            const auto* src = reinterpret_cast<const std::int16_t*>(volume.bytes()) + first;
            for (std::size_t i = 0; i < n; ++i) shorts[i] = std::uint16_t(int(src[i]) + 32768);
            data = shorts.data();
            dataType = GL_UNSIGNED_SHORT;
        } else {
            // NaN and infinite voxels become the range's ends, exactly as in VolumeSampler.
            floats.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                float v = volume.scalarAt(first + i);
                if (std::isnan(v)) v = float(range.x);
                if (std::isinf(v)) v = v > 0 ? float(range.y) : float(range.x);
                floats[i] = v;
            }
            data = floats.data();
        }
        glTextureSubImage3D(scalar_.id(), 0, 0, 0, z0, dims.x, dims.y, nz, GL_RED, dataType, data);
        uploadedBytes_ += n * texel;
    }
}

void GpuVolume::uploadColors(const Volume& volume) {
    const glm::ivec3 dims = volume.dims();
    color_ = GlTexture::create(GL_TEXTURE_3D, GL_SRGB8_ALPHA8, dims, "the colour volume texture");
    color_.setSampling(GL_LINEAR);
    const UnpackAlignment alignment;
    const int slab = slicesPerSlab(dims, 3);
    const std::size_t sliceBytes = std::size_t(dims.x) * std::size_t(dims.y) * 3;
    for (int z0 = 0; z0 < dims.z; z0 += slab) {
        const int nz = std::min(slab, dims.z - z0);
        glTextureSubImage3D(color_.id(), 0, 0, 0, z0, dims.x, dims.y, nz, GL_RGB, GL_UNSIGNED_BYTE,
                            volume.bytes() + std::size_t(z0) * sliceBytes);
        uploadedBytes_ += std::size_t(nz) * sliceBytes;
    }
}

void GpuVolume::uploadBlockVisibility(const std::vector<std::uint8_t>& visible) {
    const glm::ivec3 b = blockDims();
    DIAPHANE_CHECK_OP(visible.size(), ==, std::size_t(b.x) * b.y * b.z);
    const UnpackAlignment alignment;
    glTextureSubImage3D(blockVisible_.id(), 0, 0, 0, 0, b.x, b.y, b.z, GL_RED_INTEGER,
                        GL_UNSIGNED_BYTE, visible.data());
}

void GpuVolume::bind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, binding::kVolumeBlock, uniforms_.id());
    glBindTextureUnit(binding::kVolumeScalar, scalar_.id());
    glBindTextureUnit(binding::kVolumeColor, color_.id());
    glBindTextureUnit(binding::kBlockVisible, blockVisible_.id());
}

std::size_t GpuVolume::gpuBytes() const {
    return scalar_.byteCount() + (color_ ? color_.byteCount() : 0) + blockVisible_.byteCount() +
           uniforms_.byteCount();
}

}  // namespace diaphane::render
