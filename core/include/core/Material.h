#pragma once
// A material: a named scalar interval with soft edges and the optics the renderers share
// (METHOD.md §7), plus the parameters of its scatterer templates.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>

namespace diaphane {

/// How a material's scatterer templates are generated (METHOD.md §2-§3).
struct TemplateSettings {
    int count = 8;          ///< templates per material, from seeds seed, seed + 1, ...
    int initialLights = 4;  ///< initial lights splitting the initial energy
    float threshold = 0.01f;
    std::uint32_t seed = 1;
    float mergeGrid = 0.25f;  ///< mean free paths
    bool operator==(const TemplateSettings&) const = default;
};

struct Material {
    std::string name;
    double lower = 0.0;  ///< nominal interval, scalar units; membership is 1/2 at the ends
    double upper = 1.0;
    double edge = 0.0;      ///< width of the linear ramp centred on each end (0: hard edge)
    float opacity = 0.5f;   ///< per reference step, 0..1
    glm::vec3 color{1.0f};  ///< linear RGB; for colour data a tint multiplying the data colour
    float albedo = 0.9f;    ///< single-scattering albedo (scattering / extinction)
    float refractiveIndex = 1.4f;
    bool visible = true;
    TemplateSettings templates;

    /// Membership of a scalar in [0, 1].
    float membership(double scalar) const;
    bool operator==(const Material&) const = default;
};

/// A material band with default templates: the one way presets, phantoms and the benchmark
/// spell their materials.
Material makeMaterial(std::string name, double lower, double upper, double edge, float opacity,
                      glm::vec3 color, float albedo, float refractiveIndex);

}  // namespace diaphane
