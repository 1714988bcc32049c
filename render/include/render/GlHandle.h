#pragma once
// Ownership of one OpenGL object name: movable, not copyable, deleted with its owner. Traits
// name the kind (for GlLiveObjects) and how to delete it. The context that made the object must
// be current when the handle dies (see GpuRayCaster's lifetime notes).

#include <epoxy/gl.h>

#include <utility>

#include "render/GlLiveObjects.h"

namespace diaphane::render {

template <typename Traits>
class GlHandle {
public:
    GlHandle() = default;
    /// Takes ownership of a name just created by the caller (0 stays empty).
    explicit GlHandle(GLuint id) : id_(id) {
        if (id_ != 0) GlLiveObjects::created(Traits::kKind);
    }
    ~GlHandle() { reset(); }

    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;
    GlHandle(GlHandle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlHandle& operator=(GlHandle&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

    /// Deletes the object now (no-op when empty).
    void reset() {
        if (id_ == 0) return;
        Traits::destroy(id_);
        GlLiveObjects::destroyed(Traits::kKind);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

}  // namespace diaphane::render
