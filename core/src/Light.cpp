#include "core/Light.h"

#include <algorithm>
#include <limits>

namespace diaphane {

double Light::distanceFrom(glm::dvec3 p) const {
    if (type == LightType::Directional) return std::numeric_limits<double>::infinity();
    return glm::length(position - p);
}

glm::vec3 Light::radianceAt(glm::dvec3 p) const {
    if (type == LightType::Directional) return radiance();
    const double d2 = std::max(glm::dot(position - p, position - p), 1e-6);
    return radiance() * float(kPointReferenceMm * kPointReferenceMm / d2);
}

}  // namespace diaphane
