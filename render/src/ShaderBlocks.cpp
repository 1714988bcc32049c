#include "render/ShaderBlocks.h"

#include <algorithm>

namespace diaphane::render {

LightingBlock lightingBlock(const Lighting& lighting) {
    LightingBlock block;
    const std::size_t n = std::min(lighting.lights.size(), std::size_t(kMaxLights));
    block.ambient = glm::vec4(lighting.ambient, 0.0f);
    block.lightCount = glm::ivec4(int(n), 0, 0, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const Light& l = lighting.lights[i];
        const bool point = l.type == LightType::Point;
        block.lights[i].direction = glm::vec4(glm::vec3(l.direction), point ? 1.0f : 0.0f);
        block.lights[i].position = glm::vec4(glm::vec3(l.position), 1.0f);
        block.lights[i].radiance = glm::vec4(l.radiance(), 0.0f);
    }
    return block;
}

}  // namespace diaphane::render
