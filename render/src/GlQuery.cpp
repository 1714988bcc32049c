#include "render/GlQuery.h"

namespace diaphane::render {

GlQuery GlQuery::create(GLenum target) {
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    return GlQuery(id);
}

}  // namespace diaphane::render
