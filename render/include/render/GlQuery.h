#pragma once
// An OpenGL query object; GpuRayCaster::timeFrames uses GL_TIME_ELAPSED queries for the GPU
// time of each frame.

#include "render/GlHandle.h"

namespace diaphane::render {

struct GlQueryTraits {
    static constexpr GlObjectKind kKind = GlObjectKind::Query;
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

class GlQuery : public GlHandle<GlQueryTraits> {
public:
    GlQuery() = default;
    static GlQuery create(GLenum target);

private:
    explicit GlQuery(GLuint id) : GlHandle(id) {}
};

}  // namespace diaphane::render
