#pragma once
// Counts the OpenGL objects the RAII wrappers own, per kind, so a test can prove that tearing
// down a renderer and its context frees everything it made.

#include <array>
#include <atomic>

namespace diaphane::render {

enum class GlObjectKind { Texture, Buffer, Framebuffer, Program, Shader, VertexArray, Query };
inline constexpr int kGlObjectKindCount = 7;

class GlLiveObjects {
public:
    /// Objects of one kind created by a wrapper and not yet deleted.
    static int count(GlObjectKind kind) { return counts_[index(kind)].load(); }
    /// All kinds together.
    static int total() {
        int n = 0;
        for (const auto& c : counts_) n += c.load();
        return n;
    }

    static void created(GlObjectKind kind) { counts_[index(kind)].fetch_add(1); }
    static void destroyed(GlObjectKind kind) { counts_[index(kind)].fetch_sub(1); }

private:
    static int index(GlObjectKind kind) { return static_cast<int>(kind); }
    static inline std::array<std::atomic<int>, kGlObjectKindCount> counts_{};
};

}  // namespace diaphane::render
