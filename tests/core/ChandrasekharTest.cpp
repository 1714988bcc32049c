#include "core/Chandrasekhar.h"

#include <gtest/gtest.h>

namespace diaphane {
namespace {

TEST(Chandrasekhar, HFunctionMatchesTabulatedValues) {
    EXPECT_NEAR(chandrasekharH(1.0, 0.9), 1.85010, 2e-5);  // Chandrasekhar (1960), Table
    EXPECT_NEAR(chandrasekharH(0.5, 0.0), 1.0, 1e-12);
}

TEST(Chandrasekhar, MeanHIsTheZerothMoment) {
    for (double albedo : {0.1, 0.5, 0.9, 0.99}) {
        double integral = 0.0;
        const int n = 2000;
        for (int i = 0; i < n; ++i) integral += chandrasekharH((i + 0.5) / n, albedo) / n;
        EXPECT_NEAR(meanH(albedo), integral, 1e-5) << albedo;
    }
    EXPECT_FLOAT_EQ(multipleScatteringGain(0.0f), 1.0f);
    EXPECT_NEAR(multipleScatteringGain(1.0f), 4.0f, 1e-6f);
    EXPECT_NEAR(multipleScatteringGain(0.9f), 2.3094f, 1e-3f);
}

}  // namespace
}  // namespace diaphane
