// The first view of a volume by its shape (io::frameAndLight): a slab thin along any world axis
// is never seen edge-on, and a volume that is no slab is seen from the front.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/Scene.h"
#include "core/Volume.h"
#include "io/SceneBuilder.h"

namespace diaphane::test {
namespace {

Scene sceneOf(glm::ivec3 dims) {
    auto v = std::make_shared<Volume>(dims, ScalarType::UInt8);
    Scene s;
    s.volume = v;
    io::frameAndLight(s);
    return s;
}

// |cos| of the angle between the view direction and the slab's normal (world axis `axis`).
double facing(const Scene& s, int axis) { return std::abs(s.camera.backward()[axis]); }

TEST(SceneFraming, ASlabThinAlongAnyAxisIsSeenFromItsFaceSide) {
    // 48 axial slices of a chest, 6 sagittal MR slices, 5 coronal ones (1 mm voxels).
    const Scene axial = sceneOf({200, 200, 20});
    const Scene sagittal = sceneOf({6, 200, 200});
    const Scene coronal = sceneOf({200, 5, 200});
    const double cos60 = 0.5;
    EXPECT_GE(facing(axial, 2), cos60) << "axial slab from above";
    EXPECT_GE(facing(sagittal, 0), cos60) << "was edge-on: azimuth 0 looks along y";
    EXPECT_GE(facing(coronal, 1), cos60) << "the front view faces a coronal slab";
    // Still from the patient's front half and upright: nothing upside-down or from behind.
    for (const Scene* s : {&axial, &sagittal, &coronal}) {
        EXPECT_LT(s->camera.backward().y, 0.0) << "eye on the anterior side (-y in LPS)";
        EXPECT_GT(s->camera.up().z, 0.0) << "superior up";
    }
}

TEST(SceneFraming, AVolumeThatIsNoSlabIsSeenFromTheFront) {
    const Scene cube = sceneOf({64, 64, 64});
    EXPECT_EQ(cube.camera.azimuthDeg, 0.0);
    EXPECT_EQ(cube.camera.elevationDeg, 0.0);
    EXPECT_FALSE(cube.lighting.lights.empty()) << "a key light for the view";
}

}  // namespace
}  // namespace diaphane::test
