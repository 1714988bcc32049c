#pragma once
// A linked OpenGL program built from embedded shader files (resources/shaders/), the stage of
// each file taken from its extension: .vert, .frag, .comp.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "render/GlHandle.h"

namespace diaphane::render {

struct GlProgramTraits {
    static constexpr GlObjectKind kKind = GlObjectKind::Program;
    static void destroy(GLuint id) { glDeleteProgram(id); }
};

class GlProgram : public GlHandle<GlProgramTraits> {
public:
    GlProgram() = default;

    /// Compiles each stage file (includes expanded) and links them. Throws GpuError with the
    /// compiler's or linker's log and the files behind its source numbers.
    /// `defines` (lines of `#define`) are put after each stage's #version line.
    static GlProgram fromFiles(const std::vector<std::string>& stageFiles,
                               const std::string& defines = {});

    /// Size in bytes of a uniform or storage block as the compiler laid it out (-1 when the
    /// program has no such block): tests compare it with the C++ mirror of the block.
    int blockSize(GLenum interface, const char* blockName) const;
    /// Local work-group size of a compute program.
    void localSize(int size[3]) const;

    const std::vector<std::string>& files() const { return files_; }

private:
    GlProgram(GLuint id, std::vector<std::string> files) : GlHandle(id), files_(std::move(files)) {}
    std::vector<std::string> files_;
};

/// GL_VERTEX_SHADER, GL_FRAGMENT_SHADER or GL_COMPUTE_SHADER from a file name; 0 otherwise.
GLenum shaderStageOf(std::string_view file);

}  // namespace diaphane::render
