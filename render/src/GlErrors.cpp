#include "render/GlErrors.h"

#include <cstdio>

namespace diaphane::render {

GLenum drainGlErrors() {
    GLenum first = GL_NO_ERROR;
    // Bounded: a lost context may report GL_CONTEXT_LOST forever.
    for (int i = 0; i < 64; ++i) {
        const GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        if (first == GL_NO_ERROR) first = e;
    }
    return first;
}

std::string glErrorName(GLenum e) {
    switch (e) {
        case GL_NO_ERROR:
            return "GL_NO_ERROR";
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY (the GPU has not enough memory)";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_CONTEXT_LOST:
            return "GL_CONTEXT_LOST";
        default: {
            char buf[32];
            std::snprintf(buf, sizeof buf, "GL error 0x%04x", unsigned(e));
            return buf;
        }
    }
}

}  // namespace diaphane::render
