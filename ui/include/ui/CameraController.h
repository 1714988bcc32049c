#pragma once
// Mouse navigation and standard views of the orbit camera, in pixels of a view of a given
// height, so the viewport and tests share one mapping. Dragging moves the surface with the
// mouse: drag right and the subject turns right, drag down and its top comes toward the viewer.

#include "core/Camera.h"
#include "core/Scene.h"
#include "ui/StandardView.h"

namespace diaphane::ui {

class CameraController {
public:
    /// Degrees of orbit per pixel of drag.
    static constexpr double kDegreesPerPixel = 0.4;
    /// Zoom factor per wheel notch (120 eighths of a degree).
    static constexpr double kZoomPerNotch = 1.12;

    /// The view from a standard direction, keeping target and distance.
    static Camera standardView(const Camera& camera, StandardView view);
    /// Frames the whole volume from the anterior view.
    static Camera reset(const Scene& scene);
    static Camera orbit(const Camera& camera, double dxPixels, double dyPixels);
    static Camera pan(const Camera& camera, double dxPixels, double dyPixels, int viewHeight);
    /// notches > 0 moves closer.
    static Camera zoom(const Camera& camera, double notches);
};

}  // namespace diaphane::ui
