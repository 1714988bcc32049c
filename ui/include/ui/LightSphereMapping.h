#pragma once
// Light direction from a point on a sphere seen face-on (the lighting panel's ball and a drag
// in the view): a point (u, v) of the unit disk, u right and v up, is the direction toward the
// light in view space; inside the disk it lies on the hemisphere facing the viewer, or on the
// far one for back lighting. View space is the camera's (x right, y up, z toward the viewer).

#include <QPointF>
#include <glm/glm.hpp>

#include "core/Camera.h"

namespace diaphane::ui {

class LightSphereMapping {
public:
    /// The world direction toward the light (unit) for a disk point; points outside the disk
    /// land on its rim (light from the side).
    static glm::dvec3 worldDirection(const Camera& camera, QPointF disk, bool back = false);
    /// Where a world direction toward the light appears on the disk, and whether it is on the
    /// far hemisphere.
    static QPointF diskPoint(const Camera& camera, glm::dvec3 worldDirection, bool* back = nullptr);
};

}  // namespace diaphane::ui
