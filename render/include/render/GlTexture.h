#pragma once
// An OpenGL texture with immutable storage (DSA). Allocation checks for GL_OUT_OF_MEMORY and
// the size limits, so a volume too large for the GPU becomes a GpuError instead of a black image.

#include <glm/glm.hpp>

#include "render/GlHandle.h"

namespace diaphane::render {

struct GlTextureTraits {
    static constexpr GlObjectKind kKind = GlObjectKind::Texture;
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};

class GlTexture : public GlHandle<GlTextureTraits> {
public:
    GlTexture() = default;

    /// Allocates a 1D, 2D or 3D texture (size.y, size.z ignored below the dimension), one mip
    /// level. `what` names the texture in error messages ("the volume texture"). Throws GpuError
    /// when the size exceeds the context's limits or the GPU cannot allocate it.
    static GlTexture create(GLenum target, GLenum internalFormat, glm::ivec3 size,
                            const char* what);

    GLenum target() const { return target_; }
    GLenum internalFormat() const { return internalFormat_; }
    glm::ivec3 size() const { return size_; }
    /// Bytes of GPU memory the storage takes (one level).
    std::size_t byteCount() const;

    /// Sets min/mag filter and wrap mode (clamp to edge on every axis).
    void setSampling(GLenum filter) const;

private:
    GlTexture(GLuint id, GLenum target, GLenum internalFormat, glm::ivec3 size)
        : GlHandle(id), target_(target), internalFormat_(internalFormat), size_(size) {}

    GLenum target_ = 0;
    GLenum internalFormat_ = 0;
    glm::ivec3 size_{0};
};

/// Bytes per texel of the internal formats the renderer uses (0 for others).
std::size_t bytesPerTexel(GLenum internalFormat);

}  // namespace diaphane::render
