#include "render/GlBuffer.h"

#include <string>

#include "core/Check.h"
#include "render/GlErrors.h"
#include "render/GpuError.h"

namespace diaphane::render {

GlBuffer GlBuffer::create(std::size_t bytes, const void* data, const char* what) {
    if (bytes == 0) bytes = 1;
    drainGlErrors();
    GLuint id = 0;
    glCreateBuffers(1, &id);
    GlBuffer b(id, bytes);
    glNamedBufferStorage(id, GLsizeiptr(bytes), data, GL_DYNAMIC_STORAGE_BIT);
    if (const GLenum e = drainGlErrors(); e != GL_NO_ERROR) {
        throw GpuError("cannot allocate " + std::string(what) + " (" + std::to_string(bytes) +
                       " bytes): " + glErrorName(e));
    }
    return b;
}

void GlBuffer::update(std::size_t offset, std::size_t n, const void* data) const {
    DIAPHANE_CHECK_LE(offset + n, bytes_);
    glNamedBufferSubData(id(), GLintptr(offset), GLsizeiptr(n), data);
}

}  // namespace diaphane::render
