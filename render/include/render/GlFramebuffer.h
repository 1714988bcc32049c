#pragma once
// An OpenGL framebuffer object with one colour texture: the offscreen target every frame is
// rendered into (tests, screenshots, the CLI and, through present(), the widget).

#include "render/GlHandle.h"
#include "render/GlTexture.h"

namespace diaphane::render {

struct GlFramebufferTraits {
    static constexpr GlObjectKind kKind = GlObjectKind::Framebuffer;
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};

class GlFramebuffer : public GlHandle<GlFramebufferTraits> {
public:
    GlFramebuffer() = default;

    /// A framebuffer drawing into a new width x height texture of internalFormat. Throws
    /// GpuError when the texture cannot be allocated or the framebuffer is incomplete.
    static GlFramebuffer create(int width, int height, GLenum internalFormat, const char* what);

    const GlTexture& color() const { return color_; }
    int width() const { return color_.size().x; }
    int height() const { return color_.size().y; }

private:
    GlFramebuffer(GLuint id, GlTexture color) : GlHandle(id), color_(std::move(color)) {}
    GlTexture color_;
};

}  // namespace diaphane::render
