#pragma once
// Where world points (LPS, mm) land in a width x height view of a camera: the inverse of
// Camera::rayThrough, for overlays (crop box, clipping plane) and their handles.

#include <QPointF>
#include <glm/glm.hpp>

#include "core/Camera.h"

namespace diaphane::ui {

class ViewProjection {
public:
    ViewProjection(const Camera& camera, int width, int height);

    /// Pixel position (top-left origin, as Camera::rayThrough); false behind the eye.
    bool toView(glm::dvec3 world, QPointF& pixel) const;
    /// The view-space direction (x right, y up, z toward the viewer) of a world direction.
    glm::dvec3 viewFromWorldDirection(glm::dvec3 world) const;
    glm::dvec3 worldFromViewDirection(glm::dvec3 view) const;
    int width() const { return width_; }
    int height() const { return height_; }
    const Camera& camera() const { return camera_; }

private:
    Camera camera_;
    int width_;
    int height_;
    glm::dvec3 eye_, right_, up_, forward_;
};

}  // namespace diaphane::ui
