#include "render/GlTexture.h"

#include <string>

#include "render/GlErrors.h"
#include "render/GpuError.h"

namespace diaphane::render {

std::size_t bytesPerTexel(GLenum f) {
    switch (f) {
        case GL_R8:
        case GL_R8UI:
            return 1;
        case GL_R16:
        case GL_R16F:
        case GL_R16I:
            return 2;
        case GL_R32F:
        case GL_R32I:
        case GL_RGBA8:
        case GL_SRGB8_ALPHA8:
        case GL_RG16F:
            return 4;
        case GL_RG32F:
        case GL_RGBA16F:
            return 8;
        case GL_RGBA32F:
            return 16;
        default:
            return 0;
    }
}

std::size_t GlTexture::byteCount() const {
    return bytesPerTexel(internalFormat_) * std::size_t(size_.x) * std::size_t(size_.y) *
           std::size_t(size_.z);
}

GlTexture GlTexture::create(GLenum target, GLenum internalFormat, glm::ivec3 size,
                            const char* what) {
    const int dimension = target == GL_TEXTURE_1D ? 1 : target == GL_TEXTURE_2D ? 2 : 3;
    for (int a = dimension; a < 3; ++a) size[a] = 1;
    GLint limit = 0;
    glGetIntegerv(dimension == 3 ? GL_MAX_3D_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE, &limit);
    for (int a = 0; a < dimension; ++a) {
        if (size[a] < 1 || size[a] > limit) {
            throw GpuError(std::string(what) + " is " + std::to_string(size.x) + "x" +
                           std::to_string(size.y) + "x" + std::to_string(size.z) +
                           " texels, beyond this GPU's limit of " + std::to_string(limit) +
                           " per axis");
        }
    }
    drainGlErrors();
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    GlTexture t(id, target, internalFormat, size);
    if (dimension == 1) glTextureStorage1D(id, 1, internalFormat, size.x);
    if (dimension == 2) glTextureStorage2D(id, 1, internalFormat, size.x, size.y);
    if (dimension == 3) glTextureStorage3D(id, 1, internalFormat, size.x, size.y, size.z);
    if (const GLenum e = drainGlErrors(); e != GL_NO_ERROR) {
        const double mib = double(t.byteCount()) / (1024.0 * 1024.0);
        throw GpuError("cannot allocate " + std::string(what) + " (" + std::to_string(size.x) +
                       "x" + std::to_string(size.y) + "x" + std::to_string(size.z) + ", " +
                       std::to_string(int(mib + 0.5)) + " MiB): " + glErrorName(e));
    }
    t.setSampling(GL_NEAREST);
    return t;
}

void GlTexture::setSampling(GLenum filter) const {
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, GLint(filter));
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, GLint(filter));
    glTextureParameteri(id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

}  // namespace diaphane::render
