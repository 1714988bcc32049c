#include "render/GpuPrograms.h"

#include <algorithm>

#include "render/GpuError.h"

namespace diaphane::render {

const std::vector<GpuProgramSpec>& GpuPrograms::specs() {
    static const std::vector<GpuProgramSpec> all = [] {
        // One ray-casting program per method the table says the GPU renders:
        // raycast_<name>.frag, with '-' in the name written '_'.
        std::vector<GpuProgramSpec> specs;
        for (const MethodInfo& m : methods()) {
            if (!m.gpu) continue;
            const std::string name = raycastName(m.method);
            specs.push_back({name, {"fullscreen.vert", name + ".frag"}});
        }
        specs.push_back({"present", {"fullscreen.vert", "present.frag"}});
        // The lighting stages computed on the GPU.
        specs.push_back({"transmittance_sweep", {"transmittance_sweep.comp"}});
        specs.push_back({"light_volume_build", {"light_volume_build.comp"}});
        return specs;
    }();
    return all;
}

std::string GpuPrograms::raycastName(Method method) {
    std::string name = "raycast_" + std::string(methodName(method));
    std::replace(name.begin(), name.end(), '-', '_');  // templates-cached
    return name;
}

const GlProgram& GpuPrograms::get(const std::string& name, const std::string& defines) {
    const std::string key = name + "\n" + defines;
    if (auto it = programs_.find(key); it != programs_.end()) return it->second;
    for (const GpuProgramSpec& spec : specs()) {
        if (spec.name == name) {
            return programs_.emplace(key, GlProgram::fromFiles(spec.stageFiles, defines))
                .first->second;
        }
    }
    throw GpuError("no GPU program '" + name + "'");
}

}  // namespace diaphane::render
