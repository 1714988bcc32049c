#pragma once
// The shader files of resources/shaders/, compiled into the library by
// cmake/EmbedShaders.cmake (the generated EmbeddedShaders.cpp defines these).

namespace diaphane::render::detail {

struct EmbeddedShaderFile {
    const char* name;  ///< file name inside resources/shaders/
    const char* text;
};

extern const EmbeddedShaderFile kEmbeddedShaderFiles[];
extern const int kEmbeddedShaderFileCount;

}  // namespace diaphane::render::detail
