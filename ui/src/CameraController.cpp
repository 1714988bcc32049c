#include "ui/CameraController.h"

#include <algorithm>
#include <cmath>

namespace diaphane::ui {

Camera CameraController::standardView(const Camera& camera, StandardView view) {
    Camera c = camera;
    // Camera: azimuth 0 looks from anterior (eye on -y), azimuth 90 from the left (+x);
    // elevation 90 from superior (+z).
    switch (view) {
        case StandardView::Anterior:
            c.azimuthDeg = 0.0, c.elevationDeg = 0.0;
            break;
        case StandardView::Posterior:
            c.azimuthDeg = 180.0, c.elevationDeg = 0.0;
            break;
        case StandardView::Left:
            c.azimuthDeg = 90.0, c.elevationDeg = 0.0;
            break;
        case StandardView::Right:
            c.azimuthDeg = -90.0, c.elevationDeg = 0.0;
            break;
        case StandardView::Superior:
            c.azimuthDeg = 0.0, c.elevationDeg = 90.0;
            break;
        case StandardView::Inferior:
            c.azimuthDeg = 0.0, c.elevationDeg = -90.0;
            break;
    }
    return c;
}

Camera CameraController::reset(const Scene& scene) {
    Camera c = scene.camera;
    c.azimuthDeg = 0.0;
    c.elevationDeg = 0.0;
    if (scene.volume && !scene.volume->empty()) {
        glm::dvec3 lo, hi;
        scene.worldBounds(lo, hi);
        c.frame(lo, hi);
    }
    return c;
}

Camera CameraController::orbit(const Camera& camera, double dxPixels, double dyPixels) {
    Camera c = camera;
    c.orbit(-dxPixels * kDegreesPerPixel, dyPixels * kDegreesPerPixel);
    return c;
}

Camera CameraController::pan(const Camera& camera, double dxPixels, double dyPixels,
                             int viewHeight) {
    Camera c = camera;
    const double h = std::max(viewHeight, 1);
    c.pan(-dxPixels / h, dyPixels / h);
    return c;
}

Camera CameraController::zoom(const Camera& camera, double notches) {
    Camera c = camera;
    c.zoom(std::pow(kZoomPerNotch, notches));
    return c;
}

}  // namespace diaphane::ui
