#include "core/GradientVolume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/Volume.h"
#include "core/VolumeSampler.h"

namespace diaphane {
namespace {

// A smooth field with sharp steps, stored as `type`; `scale` stretches its values.
Volume bumpyField(glm::ivec3 dims, ScalarType type, float scale) {
    Volume v(dims, type);
    v.setSpacing({0.7, 0.9, 2.5});
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const float r = std::sqrt(float((i - 9) * (i - 9) + (j - 7) * (j - 7) + 4 * k * k));
                const float value =
                    (r < 6.0f ? 900.0f : -200.0f) + 40.0f * std::sin(0.7f * float(i));
                v.setScalar(i, j, k, std::round(value * scale));
            }
    return v;
}

// Compares with the sampler's own six-sample gradient at random points, inside and near edges,
// to relTol of the value plus quantisation steps (of the largest gradient per axis).
void expectSameAsSampler(const VolumeSampler& sampler, const GradientVolume& g, float relTol,
                         float quantisationSteps) {
    const glm::ivec3 d = sampler.dims();
    glm::vec3 largest(0.0f);  // at the voxels, where the stored differences are
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i)
                largest = glm::max(largest, glm::abs(sampler.gradient(glm::vec3(i, j, k))));
    const glm::vec3 quantum = quantisationSteps * largest / 32767.0f;
    std::mt19937 rng(7);
    const glm::vec3 hi = glm::vec3(sampler.dims() - 1);
    std::uniform_real_distribution<float> u(-0.5f, 1.0f);
    int compared = 0;
    for (int n = 0; n < 4000; ++n) {
        const glm::vec3 v = glm::vec3(u(rng), u(rng), u(rng)) * (hi + 1.0f);
        const glm::vec3 want = sampler.gradient(v), got = g.gradient(sampler, v);
        const glm::vec3 tol = relTol * (1.0f + glm::length(want)) + quantum;
        ASSERT_NEAR(got.x, want.x, tol.x) << v.x << " " << v.y << " " << v.z;
        ASSERT_NEAR(got.y, want.y, tol.y);
        ASSERT_NEAR(got.z, want.z, tol.z);
        ++compared;
    }
    EXPECT_EQ(compared, 4000);
}

TEST(GradientVolume, IntegerDataIsStoredExactlyAndMatchesTheSamplersGradient) {
    const Volume v = bumpyField({20, 16, 9}, ScalarType::Int16, 1.0f);
    const VolumeSampler sampler(v);
    const GradientVolume g(sampler, 2);
    EXPECT_TRUE(g.exact());
    EXPECT_EQ(g.bytes(), std::size_t(20 * 16 * 9) * 6);
    expectSameAsSampler(sampler, g, 1e-5f, 0.0f);
}

TEST(GradientVolume, LargeOrFractionalDifferencesAreQuantisedPerAxis) {
    // Differences up to ~2e5 do not fit int16: quantised to 1/32767 of the largest per axis.
    const Volume v = bumpyField({20, 16, 9}, ScalarType::Float32, 100.37f);
    const VolumeSampler sampler(v);
    const GradientVolume g(sampler, 1);
    EXPECT_FALSE(g.exact());
    expectSameAsSampler(sampler, g, 1e-5f, 0.5f);
}

TEST(GradientVolume, TheSameForAnyThreadCount) {
    const Volume v = bumpyField({20, 16, 9}, ScalarType::Float32, 3.3f);
    const VolumeSampler sampler(v);
    const GradientVolume one(sampler, 1), two(sampler, 2);
    for (float x : {1.2f, 5.5f, 17.9f}) {
        const glm::vec3 p(x, 0.6f * x, 0.3f * x);
        EXPECT_EQ(one.gradient(sampler, p), two.gradient(sampler, p));
    }
}

}  // namespace
}  // namespace diaphane
