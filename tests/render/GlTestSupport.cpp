#include "GlTestSupport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/GpuError.h"
#include "support/TestSupport.h"

namespace diaphane::test {

void GlTest::SetUp() {
    try {
        context_ = std::make_unique<render::EglOffscreenContext>();
    } catch (const render::GpuError& e) {
        GTEST_SKIP() << "no headless OpenGL 4.5 core context on this machine: " << e.what();
    }
}

ImageDifference expectImagesClose(const std::string& name, const Image& gpu, const Image& cpu,
                                  double rmseTolerance, double maxTolerance,
                                  double outlierFraction) {
    ImageDifference d;
    EXPECT_EQ(gpu.width(), cpu.width()) << name;
    EXPECT_EQ(gpu.height(), cpu.height()) << name;
    if (gpu.width() != cpu.width() || gpu.height() != cpu.height()) return d;
    double sum = 0.0, sumAll = 0.0;
    int inliers = 0;
    for (std::size_t i = 0; i < gpu.pixels().size(); ++i) {
        const glm::dvec4 e = glm::abs(glm::dvec4(gpu.pixels()[i]) - glm::dvec4(cpu.pixels()[i]));
        const double worst = std::max(std::max(e.r, e.g), std::max(e.b, e.a));
        d.maxDifference = std::max(d.maxDifference, worst);
        sumAll += glm::dot(e, e);
        if (worst > maxTolerance) {
            ++d.outliers;
        } else {
            sum += glm::dot(e, e);
            ++inliers;
        }
    }
    d.rmse = std::sqrt(sum / (4.0 * std::max(inliers, 1)));
    d.allRmse = std::sqrt(sumAll / (4.0 * double(std::max<std::size_t>(gpu.pixels().size(), 1))));
    const int allowed = int(outlierFraction * double(gpu.pixels().size()));
    std::printf(
        "[ image    ] %-34s RMSE %.2e (tolerance %.0e), max channel difference %.2e "
        "(tolerance %.0e, %d pixels beyond, %d allowed; RMSE with them %.2e)\n",
        name.c_str(), d.rmse, rmseTolerance, d.maxDifference, maxTolerance, d.outliers, allowed,
        d.allRmse);
    const bool ok = d.rmse <= rmseTolerance && d.outliers <= allowed;
    EXPECT_LE(d.rmse, rmseTolerance) << name;
    EXPECT_LE(d.outliers, allowed) << name << ": max channel difference " << d.maxDifference;
    if (!ok) writeFailureImages(name, gpu, cpu);
    return d;
}

}  // namespace diaphane::test
