#pragma once
// The embedded shader files and the one preprocessing step GLSL lacks: `#include "file"`.
// Each file is a plain GLSL file in resources/shaders/; a stage file (.vert, .frag, .comp)
// starts with #version and includes the small single-purpose files it needs. Every file is
// included at most once per stage (as with #pragma once), and #line directives keep compiler
// messages pointing at the original file and line: source string number i is files[i].

#include <string>
#include <string_view>
#include <vector>

namespace diaphane::render {

struct ExpandedShader {
    std::string text;                ///< the stage's source with includes replaced
    std::vector<std::string> files;  ///< files[i] is GLSL source string number i
};

/// Every embedded file, in the order CMake lists them.
std::vector<std::string> shaderFileNames();
/// The embedded text of one file; throws GpuError for a name that is not embedded.
std::string_view shaderFileText(std::string_view name);
/// The stage file with its includes expanded; throws GpuError for an unknown file, an include
/// that is not on a line of its own, or an included file that has a #version line.
/// `defines` (lines of `#define`) go right after the stage's #version line.
ExpandedShader expandShader(std::string_view stageFile, std::string_view defines = {});
/// "source 0 = raycast_phong.frag, 1 = phong.glsl, ..." to append to a compiler log.
std::string describeSources(const ExpandedShader& shader);

}  // namespace diaphane::render
