#include "render/GlVertexArray.h"

namespace diaphane::render {

GlVertexArray GlVertexArray::create() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return GlVertexArray(id);
}

}  // namespace diaphane::render
