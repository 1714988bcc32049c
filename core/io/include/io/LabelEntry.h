#pragma once

#include <glm/glm.hpp>
#include <string>

namespace diaphane::io {

/// One row of a label table: a label index, its name and its colour (sRGB bytes).
struct LabelEntry {
    int label = 0;
    std::string name;
    glm::u8vec3 color{255};
    bool operator==(const LabelEntry&) const = default;
};

}  // namespace diaphane::io
