// diaphane-cli templates: one scatterer template as a table like the paper's Tables 1-3, its
// statistics, and how they compare with the paper's figures (METHOD.md §6).

#include <cstdio>
#include <nlohmann/json.hpp>

#include "Args.h"
#include "Commands.h"
#include "core/TemplateGenerator.h"

namespace diaphane::cli {
namespace {

// The paper's figures at opacity 0.5 and threshold 0.01.
constexpr int kPaperPhotonsMin = 56, kPaperPhotonsMax = 63;
constexpr double kPaperShareOneLight = 0.728, kPaperShareFourLights = 0.181;
constexpr int kPaperTemplateBytes = 240, kPaperSceneBytes = 7680;

TemplateParams paramsFrom(const Args& args) {
    TemplateParams p;
    p.opacity = float(args.getDouble("opacity", p.opacity, 0.0, 1.0));
    p.albedo = float(args.getDouble("albedo", p.albedo, 0.0, 1.0));
    p.initialLights = args.getInt("lights", p.initialLights, 1, 64);
    p.threshold = float(args.getDouble("threshold", p.threshold, 0.0, 1.0));
    p.seed = std::uint32_t(args.getInt("seed", int(p.seed), 0, 1 << 30));
    p.refractiveIndex = float(args.getDouble("refractive-index", p.refractiveIndex, 1.0, 4.0));
    p.mergeGrid = float(args.getDouble("merge-grid", p.mergeGrid, 1e-3, 10.0));
    p.maxPhotons = args.getInt("max-photons", p.maxPhotons, 1, 1 << 20);
    return p;
}

}  // namespace

int runTemplates(const ArgList& argv) {
    const Args args(argv,
                    {"opacity", "albedo", "lights", "threshold", "seed", "refractive-index",
                     "merge-grid", "max-photons"},
                    {"json"});
    const TemplateParams params = paramsFrom(args);
    const ScatterTemplate t = generateTemplate(params);
    const PackedTemplate packed = packTemplate(t);
    // The other light count, for the paper's one-versus-four comparison.
    TemplateParams other = params;
    other.initialLights = params.initialLights == 1 ? 4 : 1;
    const ScatterTemplate o = generateTemplate(other);
    const double shareOne = params.initialLights == 1 ? t.largestShare() : o.largestShare();
    const double shareFour = params.initialLights == 4  ? t.largestShare()
                             : other.initialLights == 4 ? o.largestShare()
                                                        : -1.0;
    const std::size_t sceneBytes = 4 * 8 * packed.bytes();

    if (args.flag("json")) {
        nlohmann::json j;
        j["photons"] = nlohmann::json::array();
        for (const Photon& p : t.photons) {
            j["photons"].push_back({p.offset.x, p.offset.y, p.offset.z, p.energy});
        }
        j["count"] = t.photons.size();
        j["energy_sum"] = t.energySum();
        j["dropped_energy"] = t.droppedEnergy;
        j["capped_energy"] = t.cappedEnergy;
        j["bytes_packed"] = packed.bytes();
        j["bytes_float"] = floatBytes(t);
        j["largest_share"] = t.largestShare();
        j["mean_distance"] = t.meanDistance();
        j["absorption"] = params.absorption();
        std::printf("%s\n", j.dump(2).c_str());
        return 0;
    }
    std::printf(
        "template: opacity %g, albedo %g (absorbed per interaction %g), n %g, %d initial "
        "light(s), threshold %g, seed %u\n\n",
        params.opacity, params.albedo, params.absorption(), params.refractiveIndex,
        params.initialLights, params.threshold, params.seed);
    std::printf("%5s %10s %10s %10s %10s\n", "#", "x", "y", "z", "energy");
    for (std::size_t i = 0; i < t.photons.size(); ++i) {
        const Photon& p = t.photons[i];
        std::printf("%5zu %10.4f %10.4f %10.4f %10.5f\n", i + 1, p.offset.x, p.offset.y, p.offset.z,
                    p.energy);
    }
    std::printf(
        "\nphotons %zu, energy sum %.9f, dropped by caps %.3g, deposited early by caps "
        "%.3g, mean distance %.3f mean free paths\n",
        t.photons.size(), t.energySum(), t.droppedEnergy, t.cappedEnergy, t.meanDistance());
    std::printf("\n%-44s %14s %14s\n", "compared with the paper", "Diaphane", "paper");
    std::printf("%-44s %14zu %8d to %d\n", "photons per template", t.photons.size(),
                kPaperPhotonsMin, kPaperPhotonsMax);
    std::printf("%-44s %14.3f %14.3f\n", "largest photon's share, 1 initial light", shareOne,
                kPaperShareOneLight);
    if (shareFour >= 0.0) {
        std::printf("%-44s %14.3f %14.3f\n", "largest photon's share, 4 initial lights", shareFour,
                    kPaperShareFourLights);
    }
    std::printf("%-44s %14zu %14d\n", "bytes per template (32-bit photons)", packed.bytes(),
                kPaperTemplateBytes);
    std::printf("%-44s %14zu %14d\n", "bytes for 4 materials x 8 templates", sceneBytes,
                kPaperSceneBytes);
    std::printf(
        "(the paper's figures are for opacity 0.5, threshold 0.01; this template's "
        "parameters are above)\n");
    return 0;
}

}  // namespace diaphane::cli
