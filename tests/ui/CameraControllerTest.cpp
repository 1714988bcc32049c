#include "ui/CameraController.h"

#include <gtest/gtest.h>

#include "ui/LightSphereMapping.h"
#include "ui/OrientationMarker.h"

namespace diaphane::ui {
namespace {

QChar rightOf(StandardView v) {
    return OrientationMarker::letterToward(CameraController::standardView(Camera{}, v), {1, 0});
}
QChar upOf(StandardView v) {
    return OrientationMarker::letterToward(CameraController::standardView(Camera{}, v), {0, -1});
}
QChar towardViewer(StandardView v) {
    const Camera c = CameraController::standardView(Camera{}, v);
    QChar best;
    double depth = -2.0;
    for (const auto& a : OrientationMarker::axes(c)) {
        if (a.depth > depth) {
            depth = a.depth;
            best = a.letter;
        }
    }
    return best;
}

// What a radiologist expects at the edges of each standard view (LPS patient space).
TEST(StandardViews, ShowThePatientFromTheNamedSide) {
    EXPECT_EQ(towardViewer(StandardView::Anterior), 'A');
    EXPECT_EQ(rightOf(StandardView::Anterior), 'L');  // facing the patient
    EXPECT_EQ(upOf(StandardView::Anterior), 'S');
    EXPECT_EQ(towardViewer(StandardView::Posterior), 'P');
    EXPECT_EQ(rightOf(StandardView::Posterior), 'R');
    EXPECT_EQ(upOf(StandardView::Posterior), 'S');
    EXPECT_EQ(towardViewer(StandardView::Left), 'L');
    EXPECT_EQ(rightOf(StandardView::Left), 'P');
    EXPECT_EQ(towardViewer(StandardView::Right), 'R');
    EXPECT_EQ(rightOf(StandardView::Right), 'A');
    EXPECT_EQ(towardViewer(StandardView::Superior), 'S');
    EXPECT_EQ(upOf(StandardView::Superior), 'P');
    EXPECT_EQ(towardViewer(StandardView::Inferior), 'I');
    EXPECT_EQ(upOf(StandardView::Inferior), 'A');
    EXPECT_EQ(rightOf(StandardView::Inferior), 'L');  // as axial CT is shown
}

TEST(CameraController, DraggingMovesTheSurfaceWithTheMouse) {
    const Camera front = CameraController::standardView(Camera{}, StandardView::Anterior);
    // Drag right by 90 / 0.4 pixels: the subject turns right, so its left side faces the viewer.
    const Camera turned =
        CameraController::orbit(front, 90.0 / CameraController::kDegreesPerPixel, 0);
    double depthR = 0.0;
    for (const auto& a : OrientationMarker::axes(turned)) {
        if (a.letter == 'R') depthR = a.depth;
    }
    EXPECT_NEAR(depthR, 1.0, 1e-9) << "dragging right brings the patient's right to the viewer";
    // Pan right by a tenth of the view: the target moves left (the volume follows the mouse).
    const Camera panned = CameraController::pan(front, 50, 0, 500);
    EXPECT_LT(panned.target.x, front.target.x);
    // Wheel up: closer.
    EXPECT_LT(CameraController::zoom(front, 1).distance, front.distance);
}

TEST(CameraController, ResetFramesTheVolumeFromTheFront) {
    Scene s;
    auto v = std::make_shared<Volume>(glm::ivec3(10, 20, 30), ScalarType::UInt8);
    v->setSpacing({1.0, 1.0, 2.0});
    s.volume = v;
    s.camera.azimuthDeg = 123;
    s.camera.elevationDeg = 45;
    const Camera c = CameraController::reset(s);
    EXPECT_EQ(c.azimuthDeg, 0.0);
    EXPECT_EQ(c.elevationDeg, 0.0);
    glm::dvec3 lo, hi;
    s.worldBounds(lo, hi);
    EXPECT_NEAR(glm::length(c.target - 0.5 * (lo + hi)), 0.0, 1e-9);
}

TEST(LightSphereMapping, TheCentreOfTheBallIsTheViewerAndEdgesAreTheSides) {
    Camera c = CameraController::standardView(Camera{}, StandardView::Anterior);
    const glm::dvec3 centre = LightSphereMapping::worldDirection(c, {0, 0});
    EXPECT_NEAR(glm::distance(centre, c.backward()), 0.0, 1e-9) << "light from the camera";
    EXPECT_NEAR(glm::distance(LightSphereMapping::worldDirection(c, {1, 0}), c.right()), 0.0, 1e-9);
    EXPECT_NEAR(glm::distance(LightSphereMapping::worldDirection(c, {0, 0}, true), -c.backward()),
                0.0, 1e-9);
    bool back = true;
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, -0.8, 0.5));
    const QPointF p = LightSphereMapping::diskPoint(c, d, &back);
    EXPECT_FALSE(back);
    EXPECT_NEAR(glm::distance(LightSphereMapping::worldDirection(c, p, back), d), 0.0, 1e-9);
}

}  // namespace
}  // namespace diaphane::ui
