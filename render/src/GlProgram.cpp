#include "render/GlProgram.h"

#include <algorithm>
#include <cstring>

#include "render/GpuError.h"
#include "render/ShaderSource.h"

namespace diaphane::render {
namespace {

struct GlShaderTraits {
    static constexpr GlObjectKind kKind = GlObjectKind::Shader;
    static void destroy(GLuint id) { glDeleteShader(id); }
};
using GlShader = GlHandle<GlShaderTraits>;

bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string shaderLog(GLuint shader) {
    GLint n = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &n);
    std::string log(std::size_t(std::max(n, 1)), '\0');
    glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
}

std::string programLog(GLuint program) {
    GLint n = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &n);
    std::string log(std::size_t(std::max(n, 1)), '\0');
    glGetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
}

GlShader compile(const std::string& file, const std::string& defines) {
    const GLenum stage = shaderStageOf(file);
    if (stage == 0) throw GpuError(file + ": not a .vert, .frag or .comp shader stage");
    const ExpandedShader src = expandShader(file, defines);
    GlShader shader(glCreateShader(stage));
    const char* text = src.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
        throw GpuError(file + " does not compile (" + describeSources(src) + "):\n" +
                       shaderLog(shader.id()));
    }
    return shader;
}

}  // namespace

GLenum shaderStageOf(std::string_view file) {
    if (endsWith(file, ".vert")) return GL_VERTEX_SHADER;
    if (endsWith(file, ".frag")) return GL_FRAGMENT_SHADER;
    if (endsWith(file, ".comp")) return GL_COMPUTE_SHADER;
    return 0;
}

GlProgram GlProgram::fromFiles(const std::vector<std::string>& stageFiles,
                               const std::string& defines) {
    std::vector<GlShader> shaders;
    for (const std::string& f : stageFiles) shaders.push_back(compile(f, defines));
    GlProgram program(glCreateProgram(), stageFiles);
    for (const GlShader& s : shaders) glAttachShader(program.id(), s.id());
    glLinkProgram(program.id());
    for (const GlShader& s : shaders) glDetachShader(program.id(), s.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string names;
        for (const std::string& f : stageFiles) names += (names.empty() ? "" : " + ") + f;
        throw GpuError(names + " do not link:\n" + programLog(program.id()));
    }
    return program;
}

int GlProgram::blockSize(GLenum interface, const char* blockName) const {
    const GLuint index = glGetProgramResourceIndex(id(), interface, blockName);
    if (index == GL_INVALID_INDEX) return -1;
    const GLenum prop = GL_BUFFER_DATA_SIZE;
    GLint size = -1;
    glGetProgramResourceiv(id(), interface, index, 1, &prop, 1, nullptr, &size);
    return size;
}

void GlProgram::localSize(int size[3]) const {
    GLint s[3] = {0, 0, 0};
    glGetProgramiv(id(), GL_COMPUTE_WORK_GROUP_SIZE, s);
    for (int i = 0; i < 3; ++i) size[i] = s[i];
}

}  // namespace diaphane::render
