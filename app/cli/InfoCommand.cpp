#include <cstdio>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "SceneSource.h"

namespace diaphane::cli {

int runInfo(const ArgList& argv) {
    std::set<std::string> valued = kSceneValued;
    std::set<std::string> flags = kSceneFlags;
    flags.insert("json");
    const Args args(argv, valued, flags);
    const Scene scene = loadScene(args);
    const Volume& v = *scene.volume;
    const glm::ivec3 d = v.dims();
    const glm::dvec3 s = v.spacing();
    const glm::dvec2 r = v.valueRange();
    if (args.flag("json")) {
        nlohmann::json j;
        j["dims"] = {d.x, d.y, d.z};
        j["spacing"] = {s.x, s.y, s.z};
        j["type"] = std::string(scalarTypeName(v.type()));
        j["range"] = {r.x, r.y};
        j["description"] = v.description;
        std::printf("%s\n", j.dump(2).c_str());
        return 0;
    }
    std::printf("%s\n", v.description.c_str());
    std::printf("dimensions  %d x %d x %d\n", d.x, d.y, d.z);
    std::printf("spacing     %g x %g x %g mm\n", s.x, s.y, s.z);
    std::printf("type        %s\n", std::string(scalarTypeName(v.type())).c_str());
    std::printf("range       %g .. %g\n", r.x, r.y);
    std::printf("materials  ");
    for (const Material& m : scene.materials) std::printf(" %s", m.name.c_str());
    std::printf("\n");
    return 0;
}

}  // namespace diaphane::cli
