#include "render/GlFramebuffer.h"

#include <cstdio>
#include <string>

#include "render/GpuError.h"

namespace diaphane::render {

GlFramebuffer GlFramebuffer::create(int width, int height, GLenum internalFormat,
                                    const char* what) {
    GlTexture color =
        GlTexture::create(GL_TEXTURE_2D, internalFormat, glm::ivec3(width, height, 1), what);
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    GlFramebuffer fb(id, std::move(color));
    glNamedFramebufferTexture(id, GL_COLOR_ATTACHMENT0, fb.color_.id(), 0);
    const GLenum status = glCheckNamedFramebufferStatus(id, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04x", unsigned(status));
        throw GpuError(std::string(what) + " framebuffer is incomplete (status " + code + ")");
    }
    return fb;
}

}  // namespace diaphane::render
