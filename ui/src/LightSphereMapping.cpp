#include "ui/LightSphereMapping.h"

#include <cmath>

#include "ui/ViewProjection.h"

namespace diaphane::ui {

glm::dvec3 LightSphereMapping::worldDirection(const Camera& camera, QPointF disk, bool back) {
    double u = disk.x(), v = disk.y();
    const double r2 = u * u + v * v;
    if (r2 > 1.0) {
        const double r = std::sqrt(r2);
        u /= r;
        v /= r;
    }
    const double z = std::sqrt(std::max(0.0, 1.0 - u * u - v * v)) * (back ? -1.0 : 1.0);
    const ViewProjection view(camera, 1, 1);
    return glm::normalize(view.worldFromViewDirection({u, v, z}));
}

QPointF LightSphereMapping::diskPoint(const Camera& camera, glm::dvec3 worldDirection, bool* back) {
    const ViewProjection view(camera, 1, 1);
    const glm::dvec3 d = glm::normalize(view.viewFromWorldDirection(worldDirection));
    if (back) *back = d.z < 0.0;
    return QPointF(d.x, d.y);
}

}  // namespace diaphane::ui
