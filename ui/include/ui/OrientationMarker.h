#pragma once
// The orientation marker: where the six anatomical directions (A/P, L/R, S/I of LPS patient
// space) point on screen for a camera, and a painter for the corner triad.

#include <QPainter>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <vector>

#include "core/Camera.h"

namespace diaphane::ui {

class OrientationMarker {
public:
    struct Axis {
        QChar letter;      ///< A, P, L, R, S or I
        QPointF screen;    ///< unit-length-or-less screen direction, x right, y down
        double depth = 0;  ///< toward the viewer > 0
    };

    /// The six directions for a camera, in L, R, P, A, S, I order.
    static std::vector<Axis> axes(const Camera& camera);
    /// The letter of the direction that points most nearly along a screen direction (x right,
    /// y down): letterToward(camera, {1, 0}) is what the right edge of the view shows.
    static QChar letterToward(const Camera& camera, QPointF screenDirection);
    /// Paints the triad (and letters) into a square area of the view.
    static void paint(QPainter& painter, const QRectF& area, const Camera& camera);
};

}  // namespace diaphane::ui
