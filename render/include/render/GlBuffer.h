#pragma once
// An OpenGL buffer with immutable, dynamically updatable storage (DSA): uniform blocks, the
// template photons, counters.

#include <cstddef>

#include "render/GlHandle.h"

namespace diaphane::render {

struct GlBufferTraits {
    static constexpr GlObjectKind kKind = GlObjectKind::Buffer;
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};

class GlBuffer : public GlHandle<GlBufferTraits> {
public:
    GlBuffer() = default;

    /// Allocates `bytes` (at least 1) with GL_DYNAMIC_STORAGE_BIT, filled from data when given.
    /// Throws GpuError naming `what` when the GPU cannot allocate it.
    static GlBuffer create(std::size_t bytes, const void* data, const char* what);

    std::size_t byteCount() const { return bytes_; }
    /// Replaces bytes [offset, offset + n).
    void update(std::size_t offset, std::size_t n, const void* data) const;

private:
    GlBuffer(GLuint id, std::size_t bytes) : GlHandle(id), bytes_(bytes) {}
    std::size_t bytes_ = 0;
};

}  // namespace diaphane::render
