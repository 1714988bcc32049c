#pragma once
// Every GL program of the renderer, by name, with the stage files it is linked from, compiled
// on first use and kept. ShaderTest compiles all of them on the real context.

#include <map>
#include <string>
#include <vector>

#include "core/RenderSettings.h"
#include "render/GlProgram.h"

namespace diaphane::render {

struct GpuProgramSpec {
    std::string name;
    std::vector<std::string> stageFiles;
};

class GpuPrograms {
public:
    /// All programs: raycast_<method> for each method the table of methods gives the GPU, present
    /// and the lighting stages the GPU computes (transmittance_sweep, light_volume_build).
    static const std::vector<GpuProgramSpec>& specs();
    /// The program's name for a ray-casting method ("raycast_phong", "raycast_templates_cached").
    static std::string raycastName(Method method);

    /// The linked program, compiled now when it is not yet; throws GpuError for an unknown name
    /// or a shader that does not compile.
    const GlProgram& get(const std::string& name, const std::string& defines = {});
    /// The defines of the programs that render a label map (label.glsl).
    static constexpr const char* kLabelMapDefines = "#define DIAPHANE_LABEL_MAP 1\n";
    /// light_volume_build with global shadow: photons weighed by the transmittance grid.
    static constexpr const char* kShadowGridDefines = "#define DIAPHANE_SHADOW_GRID 1\n";
    void clear() { programs_.clear(); }

private:
    std::map<std::string, GlProgram> programs_;
};

}  // namespace diaphane::render
