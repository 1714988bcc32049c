#include "GlTestSupport.h"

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
                                  double rmseTolerance, double maxTolerance) {
    ImageDifference d;
    EXPECT_EQ(gpu.width(), cpu.width()) << name;
    EXPECT_EQ(gpu.height(), cpu.height()) << name;
    if (gpu.width() != cpu.width() || gpu.height() != cpu.height()) return d;
    d.rmse = rmse(gpu, cpu);
    d.maxDifference = maxDifference(gpu, cpu);
    std::printf(
        "[ image    ] %-28s RMSE %.2e (tolerance %.0e), max channel difference %.2e "
        "(tolerance %.0e)\n",
        name.c_str(), d.rmse, rmseTolerance, d.maxDifference, maxTolerance);
    const bool ok = d.rmse <= rmseTolerance && d.maxDifference <= maxTolerance;
    EXPECT_LE(d.rmse, rmseTolerance) << name;
    EXPECT_LE(d.maxDifference, maxTolerance) << name;
    if (!ok) writeFailureImages(name, gpu, cpu);
    return d;
}

}  // namespace diaphane::test
