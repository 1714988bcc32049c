#include "core/Phantoms.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/Classification.h"
#include "core/Error.h"

namespace diaphane {
namespace {

// Length (mm) along a line through p0 in direction n over which the scalar exceeds a threshold.
double thicknessAlong(const Volume& v, glm::dvec3 p0, glm::dvec3 n, float threshold, double reach) {
    const double step = 0.05;
    double inside = 0.0;
    for (double t = -reach; t <= reach; t += step) {
        if (v.sampleLinearWorld(p0 + t * n) > threshold) inside += step;
    }
    return inside;
}

TEST(Phantom, EarIsAThinPartOfTheHead) {
    const Scene s = makePhantom("head");
    const Volume& v = *s.volume;
    EXPECT_EQ(v.dims(), glm::ivec3(128));
    EXPECT_DOUBLE_EQ(v.spacing().x, 1.75);
    // The left ear: a plate 3.5 mm thick around (81, 12, 13) with normal (1, 0.5, 0).
    const glm::dvec3 earCentre(81.0, 12.0, 13.0);
    const glm::dvec3 n = glm::normalize(glm::dvec3(1.0, 0.5, 0.0));
    const float halfway = 0.5f * (phantom_hu::kAir + phantom_hu::kSkin);
    const double ear = thicknessAlong(v, earCentre, n, halfway, 5.0);
    const double earVoxels = ear / v.spacing().x;
    EXPECT_GT(earVoxels, 1.5);
    EXPECT_LT(earVoxels, 2.6);
    // Air on both sides of the ear.
    EXPECT_EQ(v.sampleNearestWorld(earCentre + 4.5 * n), phantom_hu::kAir);
    EXPECT_EQ(v.sampleNearestWorld(earCentre - 4.5 * n), phantom_hu::kAir);
    // The head itself is far thicker along the same axis.
    EXPECT_GT(thicknessAlong(v, {0.0, 0.0, 8.0}, {1.0, 0.0, 0.0}, halfway, 60.0), 100.0);
    // The brain sits inside the skull.
    EXPECT_NEAR(v.sampleNearestWorld({0.0, 0.0, 8.0}), phantom_hu::kBrain, 1.0);
    EXPECT_NEAR(v.sampleNearestWorld({0.0, 0.0, 8.0 + 100.0 - 10.0}), phantom_hu::kBone, 1.0);
}

TEST(Phantom, FingersAreSeparatedByAir) {
    const Scene s = makePhantom("hand");
    const Volume& v = *s.volume;
    for (double x : {-19.0, 0.0, 19.0}) {
        EXPECT_EQ(v.sampleNearestWorld({x, 0.0, 20.0}), phantom_hu::kAir) << "gap at x=" << x;
    }
    for (double x : {-28.5, -9.5, 9.5, 28.5}) {
        EXPECT_NEAR(v.sampleNearestWorld({x, 0.0, 20.0}), phantom_hu::kBone, 1.0) << x;
    }
}

TEST(Phantom, SlabIsHomogeneous) {
    const Scene s = makePhantom("slab", {false, 96});
    const Volume& v = *s.volume;
    EXPECT_EQ(v.dims(), glm::ivec3(96, 96, 24));
    EXPECT_EQ(v.valueRange(), glm::dvec2(phantom_hu::kSlab, phantom_hu::kSlab));
    ASSERT_EQ(s.materials.size(), 1u);
}

TEST(Phantom, ColourPhantomsClassifyByLuminance) {
    const Scene s = makePhantom("head", {true, 64});
    ASSERT_TRUE(s.volume->isColor());
    const Classification c(s.transferFunction, s.materials, s.volume->valueRange(),
                           s.referenceStepMm());
    auto materialAt = [&](glm::dvec3 p) {
        const int m = c.evaluate(s.volume->sampleNearestWorld(p)).material;
        return m < 0 ? std::string("none") : s.materials[std::size_t(m)].name;
    };
    EXPECT_EQ(materialAt({0.0, 0.0, 8.0}), "brain");
    EXPECT_EQ(materialAt({0.0, 0.0, 8.0 + 100.0 - 10.0}), "bone");
    EXPECT_EQ(materialAt({0.0, -200.0, 0.0}), "none");
}

TEST(Phantom, IsDeterministicAndRejectsUnknownNames) {
    const Scene a = makePhantom("hand", {true, 48});
    const Scene b = makePhantom("hand", {true, 48});
    ASSERT_EQ(a.volume->byteCount(), b.volume->byteCount());
    EXPECT_EQ(std::memcmp(a.volume->bytes(), b.volume->bytes(), a.volume->byteCount()), 0);
    EXPECT_THROW(makePhantom("foot"), Error);
    EXPECT_THROW(makePhantom("head", {false, 2}), Error);
}

}  // namespace
}  // namespace diaphane
