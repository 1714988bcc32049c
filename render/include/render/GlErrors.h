#pragma once
// glGetError helpers. The debug callback (GlDebugLog) reports errors as they happen; these catch
// what a context without KHR_debug output would otherwise hide.

#include <epoxy/gl.h>

#include <string>

namespace diaphane::render {

/// Reads and clears every pending GL error; returns the first, or GL_NO_ERROR.
GLenum drainGlErrors();
/// "GL_OUT_OF_MEMORY" and so on.
std::string glErrorName(GLenum error);

}  // namespace diaphane::render
