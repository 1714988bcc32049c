#pragma once
// An OpenGL vertex array object. The full-screen passes generate their vertices from
// gl_VertexID, but a core profile still needs a bound VAO to draw.

#include "render/GlHandle.h"

namespace diaphane::render {

struct GlVertexArrayTraits {
    static constexpr GlObjectKind kKind = GlObjectKind::VertexArray;
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};

class GlVertexArray : public GlHandle<GlVertexArrayTraits> {
public:
    GlVertexArray() = default;
    static GlVertexArray create();

private:
    explicit GlVertexArray(GLuint id) : GlHandle(id) {}
};

}  // namespace diaphane::render
