#include "core/Material.h"

#include <algorithm>
#include <utility>

namespace diaphane {

float Material::membership(double s) const {
    if (!(s == s)) return 0.0f;
    if (edge <= 0.0) return (s >= lower && s <= upper) ? 1.0f : 0.0f;
    const double half = 0.5 * edge;
    const double rise = std::clamp((s - (lower - half)) / edge, 0.0, 1.0);
    const double fall = std::clamp(((upper + half) - s) / edge, 0.0, 1.0);
    return float(std::min(rise, fall));
}

Material makeMaterial(std::string name, double lower, double upper, double edge, float opacity,
                      glm::vec3 color, float albedo, float refractiveIndex) {
    Material m;
    m.name = std::move(name);
    m.lower = lower;
    m.upper = upper;
    m.edge = edge;
    m.opacity = opacity;
    m.color = color;
    m.albedo = albedo;
    m.refractiveIndex = refractiveIndex;
    return m;
}

}  // namespace diaphane
