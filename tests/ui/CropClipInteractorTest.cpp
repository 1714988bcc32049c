#include "ui/CropClipInteractor.h"

#include <gtest/gtest.h>

#include "ui/CameraController.h"

namespace diaphane::ui {
namespace {

struct Fixture {
    glm::dvec3 lo{-50.0, -40.0, -30.0}, hi{50.0, 40.0, 30.0};
    CropClipInteractor interactor{lo, hi};
    Camera camera;
    Fixture() {
        camera.target = glm::dvec3(0.0);
        camera.distance = 400.0;
        camera = CameraController::standardView(camera, StandardView::Anterior);
    }
};

TEST(CropClipInteractor, DraggingTheLeftFaceHandleToTheRightGrowsTheBoxTowardLeft) {
    Fixture f;
    Clipping c;
    c.cropEnabled = true;
    c.cropMin = f.lo;
    c.cropMax = {20.0, 40.0, 30.0};
    const ViewProjection view(f.camera, 400, 300);
    // Handle 1: the +x (patient left) face, which the anterior view shows on the right.
    const auto handles = f.interactor.handles(c, view);
    const auto it = std::find_if(handles.begin(), handles.end(), [](auto& h) { return h.id == 1; });
    ASSERT_NE(it, handles.end());
    EXPECT_GT(it->pixel.x(), 200.0);
    EXPECT_EQ(f.interactor.handleAt(c, view, it->pixel + QPointF(2, 1)), 1);
    const Clipping moved = f.interactor.drag(c, view, 1, it->pixel, it->pixel + QPointF(40, 0));
    EXPECT_GT(moved.cropMax.x, 20.0);
    EXPECT_LE(moved.cropMax.x, f.hi.x);
    EXPECT_EQ(moved.cropMin, c.cropMin);
    // Far past the volume: clamped to its bounds; the other way: never inside out.
    EXPECT_DOUBLE_EQ(
        f.interactor.drag(c, view, 1, it->pixel, it->pixel + QPointF(5000, 0)).cropMax.x, f.hi.x);
    const Clipping collapsed =
        f.interactor.drag(c, view, 1, it->pixel, it->pixel - QPointF(5000, 0));
    EXPECT_GT(collapsed.cropMax.x, collapsed.cropMin.x);
}

TEST(CropClipInteractor, ThePlaneHandleMovesThePlaneAlongItsNormal) {
    Fixture f;
    Clipping c;
    c.planeEnabled = true;
    c.planePoint = glm::dvec3(0.0);
    c.planeNormal = {0.0, 0.0, 1.0};
    const ViewProjection view(f.camera, 400, 300);
    const int id = CropClipInteractor::kPlaneHandle;
    QPointF at;
    ASSERT_TRUE(view.toView(glm::dvec3(0.0), at));
    EXPECT_EQ(f.interactor.handleAt(c, view, at), id);
    const Clipping up = f.interactor.drag(c, view, id, at, at - QPointF(0, 30));  // drag up
    EXPECT_GT(up.planePoint.z, 0.0) << "superior is up in the anterior view";
    EXPECT_NEAR(up.planePoint.x, 0.0, 1e-9);
    const auto outline = f.interactor.planeOutline(c);
    ASSERT_EQ(outline.size(), 4u);
    for (const auto& p : outline) EXPECT_NEAR(p.z, 0.0, 1e-9);
}

}  // namespace
}  // namespace diaphane::ui
