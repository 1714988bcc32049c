#include "core/Classification.h"

#include <gtest/gtest.h>

#include <cmath>

namespace diaphane {
namespace {

TEST(TransferFunction, IsPiecewiseLinearAndConstantBeyondItsEnds) {
    TransferFunction tf;
    EXPECT_FLOAT_EQ(tf.opacityAt(123.0), 1.0f);
    EXPECT_EQ(tf.colorAt(0.0), glm::vec3(1.0f));
    tf.setOpacityPoints({{100.0, 0.8f}, {0.0, 0.0f}, {200.0, 0.2f}});
    EXPECT_FLOAT_EQ(tf.opacityAt(-50.0), 0.0f);
    EXPECT_FLOAT_EQ(tf.opacityAt(50.0), 0.4f);
    EXPECT_FLOAT_EQ(tf.opacityAt(150.0), 0.5f);
    EXPECT_FLOAT_EQ(tf.opacityAt(500.0), 0.2f);
    const int i = tf.addOpacityPoint({50.0, 1.0f});
    EXPECT_EQ(i, 1);
    EXPECT_FLOAT_EQ(tf.opacityAt(50.0), 1.0f);
    tf.removeOpacityPoint(i);
    EXPECT_FLOAT_EQ(tf.opacityAt(50.0), 0.4f);
    tf.setColorStops({{0.0, {1, 0, 0}}, {10.0, {0, 0, 1}}});
    EXPECT_EQ(tf.colorAt(5.0), glm::vec3(0.5f, 0.0f, 0.5f));
}

TEST(Material, SoftEdgesRampLinearlyAroundTheNominalInterval) {
    Material m;
    m.lower = 100.0;
    m.upper = 200.0;
    m.edge = 20.0;
    EXPECT_FLOAT_EQ(m.membership(89.0), 0.0f);
    EXPECT_FLOAT_EQ(m.membership(100.0), 0.5f);
    EXPECT_FLOAT_EQ(m.membership(110.0), 1.0f);
    EXPECT_FLOAT_EQ(m.membership(150.0), 1.0f);
    EXPECT_FLOAT_EQ(m.membership(205.0), 0.25f);
    EXPECT_FLOAT_EQ(m.membership(std::nan("")), 0.0f);
    m.edge = 0.0;
    EXPECT_FLOAT_EQ(m.membership(100.0), 1.0f);
    EXPECT_FLOAT_EQ(m.membership(99.999), 0.0f);
}

TEST(Classification, OpacityBecomesExtinctionPerReferenceStep) {
    Material m;
    m.lower = 0.0;
    m.upper = 10.0;
    m.opacity = 0.5f;
    m.albedo = 0.8f;
    m.color = {1.0f, 0.5f, 0.25f};
    const double ds = 2.0;
    const Classification c(TransferFunction(), {m}, {-10.0, 20.0}, ds);
    const Optics o = c.evaluate(5.0);
    EXPECT_NEAR(o.sigmaT, std::log(2.0) / ds, 1e-6);
    EXPECT_EQ(o.material, 0);
    EXPECT_NEAR(o.color.g, 0.5f * 0.8f, 1e-6f);  // scattering albedo = colour x albedo
    // A step of ds has the material's opacity; two half steps compose to it (opacity correction).
    EXPECT_NEAR(Classification::opacityOfStep(o.sigmaT, float(ds)), 0.5f, 1e-6f);
    const float half = Classification::opacityOfStep(o.sigmaT, float(ds / 2));
    EXPECT_NEAR(1.0f - (1.0f - half) * (1.0f - half), 0.5f, 1e-6f);
    EXPECT_EQ(c.evaluate(-5.0).sigmaT, 0.0f);
    EXPECT_EQ(c.evaluate(-5.0).material, -1);
    // Opacity 1 is clamped: extinction stays finite.
    EXPECT_TRUE(std::isfinite(Classification::sigmaTFromOpacity(1.0f, 1.0)));
}

TEST(Classification, TableMatchesExactEvaluation) {
    Material a, b;
    a.lower = -100.0;
    a.upper = 50.0;
    a.edge = 30.0;
    a.opacity = 0.3f;
    b.lower = 300.0;
    b.upper = 1000.0;
    b.edge = 100.0;
    b.opacity = 0.9f;
    TransferFunction tf;
    tf.setOpacityPoints({{-1000.0, 0.0f}, {0.0, 1.0f}, {1000.0, 0.5f}});
    const Classification c(tf, {a, b}, {-1000.0, 1000.0}, 1.0);
    double worst = 0.0;
    for (double s = -1000.0; s <= 1000.0; s += 0.37) {
        worst = std::max(worst, double(std::abs(c.lookup(float(s)).sigmaT - c.evaluate(s).sigmaT)));
    }
    // Entries are 0.49 HU apart; the steepest ramp changes sigma_t by < 0.02 per HU.
    EXPECT_LT(worst, 0.01);
    EXPECT_EQ(c.maxSigmaT(-1000.0f, -400.0f), 0.0f);
    EXPECT_GT(c.maxSigmaT(-1000.0f, 400.0f), 0.0f);
}

TEST(Classification, StepTableAndVisibilityAgreeWithTheExactForms) {
    Material bone;
    bone.lower = 300.0;
    bone.upper = 1000.0;
    bone.edge = 100.0;
    bone.opacity = 0.9f;
    TransferFunction tf;
    tf.setOpacityPoints({{-1000.0, 0.0f}, {0.0, 1.0f}, {1000.0, 0.5f}});
    Classification c(tf, {bone}, {-1000.0, 1000.0}, 1.0);
    const double ds = 0.4;
    c.tabulateStep(ds);
    EXPECT_EQ(c.tabulatedStepMm(), ds);
    double worst = 0.0;
    for (double s = -1000.0; s <= 1000.0; s += 0.37) {
        const StepOptics o = c.lookupStep(float(s));
        EXPECT_EQ(o.sigmaT, c.lookup(float(s)).sigmaT);
        worst = std::max(worst, std::abs(double(o.alpha) - (-std::expm1(-o.sigmaT * ds))));
    }
    // Interpolating 1 - exp(-sigma_t ds) between entries instead of sigma_t errs to second
    // order in the entries' spacing (0.49 HU here; sigma_t moves < 0.05 per entry).
    EXPECT_LT(worst, 1e-4);
    // The constant-time visibility is maxSigmaT > 0 on every range, empty or not.
    for (float lo = -1000.0f; lo <= 1000.0f; lo += 47.0f) {
        for (float hi = lo; hi <= 1000.0f; hi += 61.0f) {
            EXPECT_EQ(c.anyVisible(lo, hi), c.maxSigmaT(lo, hi) > 0.0f) << lo << " " << hi;
        }
    }
    EXPECT_FALSE(c.anyVisible(-1000.0f, 150.0f));
    EXPECT_TRUE(c.anyVisible(150.0f, 400.0f));
}

TEST(Classification, OverlappingMaterialsNormalizeAndPickTheDominantOne) {
    Material a, b;
    a.lower = 0.0;
    a.upper = 10.0;
    a.opacity = 0.2f;
    b.lower = 5.0;
    b.upper = 20.0;
    b.opacity = 0.6f;
    b.edge = 4.0;
    const Classification c(TransferFunction(), {a, b}, {0.0, 20.0}, 1.0);
    // At 6: a has weight 1, b 0.75: normalized by 1.75.
    const float alpha = (1.0f * 0.2f + 0.75f * 0.6f) / 1.75f;
    EXPECT_NEAR(c.evaluate(6.0).sigmaT, Classification::sigmaTFromOpacity(alpha, 1.0), 1e-6);
    EXPECT_EQ(c.evaluate(6.0).material, 0);
    EXPECT_EQ(c.evaluate(15.0).material, 1);
}

}  // namespace
}  // namespace diaphane
