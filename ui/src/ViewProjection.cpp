#include "ui/ViewProjection.h"

#include <algorithm>
#include <cmath>

namespace diaphane::ui {

ViewProjection::ViewProjection(const Camera& camera, int width, int height)
    : camera_(camera),
      width_(std::max(width, 1)),
      height_(std::max(height, 1)),
      eye_(camera.eye()),
      right_(camera.right()),
      up_(camera.up()),
      forward_(-camera.backward()) {}

bool ViewProjection::toView(glm::dvec3 world, QPointF& pixel) const {
    const glm::dvec3 v = world - eye_;
    const double x = glm::dot(v, right_), y = glm::dot(v, up_), z = glm::dot(v, forward_);
    const double aspect = double(width_) / double(height_);
    double u, w;
    if (camera_.projection == Projection::Perspective) {
        if (z <= 1e-6) return false;
        const double t = std::tan(0.5 * camera_.fovYDeg * 3.14159265358979323846 / 180.0);
        u = x / (z * t * aspect);
        w = y / (z * t);
    } else {
        const double h = 0.5 * camera_.orthoHeight;
        u = x / (h * aspect);
        w = y / h;
    }
    pixel = QPointF(0.5 * (u + 1.0) * width_, 0.5 * (1.0 - w) * height_);
    return true;
}

glm::dvec3 ViewProjection::viewFromWorldDirection(glm::dvec3 d) const {
    return {glm::dot(d, right_), glm::dot(d, up_), -glm::dot(d, forward_)};
}

glm::dvec3 ViewProjection::worldFromViewDirection(glm::dvec3 v) const {
    return v.x * right_ + v.y * up_ - v.z * forward_;
}

}  // namespace diaphane::ui
