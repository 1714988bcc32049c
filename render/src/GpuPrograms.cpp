#include "render/GpuPrograms.h"

#include <algorithm>

#include "render/GpuError.h"

namespace diaphane::render {

const std::vector<GpuProgramSpec>& GpuPrograms::specs() {
    static const std::vector<GpuProgramSpec> all = {
        {"raycast_unlit", {"fullscreen.vert", "raycast_unlit.frag"}},
        {"raycast_phong", {"fullscreen.vert", "raycast_phong.frag"}},
        {"raycast_shadow", {"fullscreen.vert", "raycast_shadow.frag"}},
        {"raycast_templates", {"fullscreen.vert", "raycast_templates.frag"}},
        {"raycast_templates_cached", {"fullscreen.vert", "raycast_templates_cached.frag"}},
        {"present", {"fullscreen.vert", "present.frag"}},
        {"block_ranges", {"block_ranges.comp"}},
        {"block_visibility", {"block_visibility.comp"}},
    };
    return all;
}

std::string GpuPrograms::raycastName(Method method) {
    std::string name = "raycast_" + std::string(methodName(method));
    std::replace(name.begin(), name.end(), '-', '_');  // templates-cached
    return name;
}

const GlProgram& GpuPrograms::get(const std::string& name) {
    if (auto it = programs_.find(name); it != programs_.end()) return it->second;
    for (const GpuProgramSpec& spec : specs()) {
        if (spec.name == name) {
            return programs_.emplace(name, GlProgram::fromFiles(spec.stageFiles)).first->second;
        }
    }
    throw GpuError("no GPU program '" + name + "'");
}

}  // namespace diaphane::render
