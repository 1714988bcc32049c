#include "render/ShaderSource.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "EmbeddedShaders.h"
#include "render/GpuError.h"

namespace diaphane::render {
namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r");
    return s.substr(first, last - first + 1);
}

// The file named by an `#include "name"` line, or empty when the line is something else.
std::string_view includedName(std::string_view line, std::string_view file, int lineNo) {
    std::string_view t = trim(line);
    if (t.empty() || t[0] != '#') return {};
    t = trim(t.substr(1));
    if (t.substr(0, 7) != "include") return {};
    t = trim(t.substr(7));
    if (t.size() < 3 || t.front() != '"' || t.back() != '"') {
        throw GpuError(std::string(file) + ":" + std::to_string(lineNo) +
                       ": #include expects a quoted file name on a line of its own");
    }
    return t.substr(1, t.size() - 2);
}

void expandInto(std::string_view name, ExpandedShader& out, std::set<std::string>& seen,
                bool isStage) {
    const std::string_view text = shaderFileText(name);
    const int source = int(out.files.size());
    out.files.emplace_back(name);
    seen.emplace(name);
    if (!isStage) out.text += "#line 1 " + std::to_string(source) + "\n";
    int lineNo = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++lineNo;
        const std::string_view t = trim(line);
        if (t.rfind("#version", 0) == 0) {
            if (!isStage) {
                throw GpuError(std::string(name) + ":" + std::to_string(lineNo) +
                               ": an included file must not have a #version line");
            }
            // Numbering after #version: source string numbers start at the stage file.
            out.text += std::string(line) + "\n#line " + std::to_string(lineNo + 1) + " " +
                        std::to_string(source) + "\n";
            continue;
        }
        const std::string_view inc = includedName(line, name, lineNo);
        if (inc.empty()) {
            out.text.append(line);
            out.text += '\n';
            continue;
        }
        if (seen.count(std::string(inc))) {
            out.text += "\n";  // keeps the line count
            continue;
        }
        expandInto(inc, out, seen, false);
        out.text += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(source) + "\n";
    }
}

}  // namespace

std::vector<std::string> shaderFileNames() {
    std::vector<std::string> names;
    for (int i = 0; i < detail::kEmbeddedShaderFileCount; ++i) {
        names.emplace_back(detail::kEmbeddedShaderFiles[i].name);
    }
    return names;
}

std::string_view shaderFileText(std::string_view name) {
    for (int i = 0; i < detail::kEmbeddedShaderFileCount; ++i) {
        if (name == detail::kEmbeddedShaderFiles[i].name)
            return detail::kEmbeddedShaderFiles[i].text;
    }
    throw GpuError("no embedded shader file '" + std::string(name) +
                   "' (is it listed in render/CMakeLists.txt?)");
}

ExpandedShader expandShader(std::string_view stageFile, std::string_view defines) {
    ExpandedShader out;
    std::set<std::string> seen;
    expandInto(stageFile, out, seen, true);
    if (!defines.empty()) {
        // After the #version line; the #line that follows it keeps the numbering.
        const std::size_t version = out.text.find("#version");
        const std::size_t eol = version == std::string::npos ? 0 : out.text.find('\n', version) + 1;
        out.text.insert(eol, std::string(defines));
    }
    return out;
}

std::string describeSources(const ExpandedShader& shader) {
    std::ostringstream s;
    for (std::size_t i = 0; i < shader.files.size(); ++i) {
        s << (i ? ", " : "source ") << i << " = " << shader.files[i];
    }
    return s.str();
}

}  // namespace diaphane::render
