#pragma once
// What of the volume a renderer shows: an axis-aligned crop box and one clipping plane, both in
// world space (LPS, millimetres). They cut the primary rays only: shadow rays, templates and the
// path tracer's light still see the whole volume, so a cut face keeps the shading it had inside
// the body (the GPU renderer follows the same rule).

#include <algorithm>
#include <glm/glm.hpp>
#include <limits>
#include <utility>

namespace diaphane {

struct Clipping {
    /// Keep only world points inside [cropMin, cropMax] (mm, LPS).
    bool cropEnabled = false;
    glm::dvec3 cropMin{-std::numeric_limits<double>::infinity()};
    glm::dvec3 cropMax{std::numeric_limits<double>::infinity()};
    /// Keep only world points p with dot(p - planePoint, planeNormal) >= 0: the side the normal
    /// points to. planeNormal need not be normalized but must not be zero.
    bool planeEnabled = false;
    glm::dvec3 planePoint{0.0};
    glm::dvec3 planeNormal{0.0, 0.0, 1.0};

    bool active() const { return cropEnabled || planeEnabled; }

    /// Whether a world point survives the crop box and the plane.
    bool keeps(glm::dvec3 world) const {
        if (cropEnabled) {
            for (int a = 0; a < 3; ++a) {
                if (world[a] < cropMin[a] || world[a] > cropMax[a]) return false;
            }
        }
        return !planeEnabled || glm::dot(world - planePoint, planeNormal) >= 0.0;
    }

    /// Narrows [t0, t1] (mm along origin + t * direction, world space) to the kept part of the
    /// ray; false when nothing of it is kept. One convex region, so the result is one interval.
    bool clipRay(glm::dvec3 origin, glm::dvec3 direction, double& t0, double& t1) const {
        if (cropEnabled) {
            for (int a = 0; a < 3; ++a) {
                if (direction[a] == 0.0) {
                    if (origin[a] < cropMin[a] || origin[a] > cropMax[a]) return false;
                    continue;
                }
                double ta = (cropMin[a] - origin[a]) / direction[a];
                double tb = (cropMax[a] - origin[a]) / direction[a];
                if (ta > tb) std::swap(ta, tb);
                t0 = std::max(t0, ta);
                t1 = std::min(t1, tb);
            }
        }
        if (planeEnabled) {
            const double side = glm::dot(origin - planePoint, planeNormal);
            const double rate = glm::dot(direction, planeNormal);
            if (rate == 0.0) {
                if (side < 0.0) return false;
            } else if (rate > 0.0) {
                t0 = std::max(t0, -side / rate);
            } else {
                t1 = std::min(t1, -side / rate);
            }
        }
        return t0 < t1;
    }

    bool operator==(const Clipping&) const = default;
};

}  // namespace diaphane
