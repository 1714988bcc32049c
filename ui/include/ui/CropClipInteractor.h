#pragma once
// Dragging the crop box and the clipping plane in the view: handles at the six face centres of
// the crop box and one at the plane's centre, each moving along its world axis (the plane along
// its normal) by the part of the mouse motion along that axis's image on screen. Pure geometry
// on a ViewProjection, so tests drive it without a window.

#include <QPointF>
#include <glm/glm.hpp>
#include <vector>

#include "core/Clipping.h"
#include "ui/ViewProjection.h"

namespace diaphane::ui {

class CropClipInteractor {
public:
    /// Handle 0..5: crop face (axis = h / 2, max side when h is odd); 6: the clipping plane.
    static constexpr int kPlaneHandle = 6;
    static constexpr double kPickRadiusPixels = 9.0;

    struct Handle {
        int id = -1;
        glm::dvec3 world{0.0};
        QPointF pixel;
    };

    /// boundsMin/Max: the volume's world box, which the crop box and plane stay inside.
    CropClipInteractor(glm::dvec3 boundsMin, glm::dvec3 boundsMax);

    /// The crop box with infinite sides replaced by the volume bounds.
    void effectiveCrop(const Clipping& c, glm::dvec3& lo, glm::dvec3& hi) const;
    /// Handles of the enabled parts that are in front of the eye.
    std::vector<Handle> handles(const Clipping& clipping, const ViewProjection& view) const;
    /// The handle under a pixel, -1 when none.
    int handleAt(const Clipping& clipping, const ViewProjection& view, QPointF pixel) const;
    /// The clipping after dragging handle `id`, grabbed at `from`, to `to` (pixels).
    Clipping drag(const Clipping& start, const ViewProjection& view, int id, QPointF from,
                  QPointF to) const;
    /// The corners of the plane's cut through the volume box, in order (for the outline).
    std::vector<glm::dvec3> planeOutline(const Clipping& clipping) const;

private:
    glm::dvec3 lo_, hi_;
};

}  // namespace diaphane::ui
