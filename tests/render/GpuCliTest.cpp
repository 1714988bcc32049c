// diaphane-cli render --gpu as a user runs it: the PNG matches the CPU's, and without a 4.5
// context the CLI says so in one line and renders on the CPU.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/Image.h"
#include "support/TestSupport.h"

namespace {

using Result = diaphane::test::CommandResult;  // output: stdout and stderr

Result run(const std::string& env, const std::string& args) {
    return diaphane::test::runCommand(env + " " + std::string(DIAPHANE_CLI) + " " + args + " 2>&1");
}

int count(const std::string& s, const std::string& what) {
    int n = 0;
    for (std::size_t p = 0; (p = s.find(what, p)) != std::string::npos; p += what.size()) ++n;
    return n;
}

int largestDifference(const diaphane::Rgba8Image& a, const diaphane::Rgba8Image& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    }
    return worst;
}

const char* kScene = "render --phantom hand --method phong --size 48x40 --resolution 48";

TEST(GpuCli, RendersOnTheGpuLikeTheCpu) {
    const std::string dir = diaphane::test::makeTempDir("diaphane-gpu-cli");
    const Result gpu = run("", std::string(kScene) + " --gpu --out " + dir + "/gpu.png");
    ASSERT_EQ(gpu.exitCode, 0) << gpu.output;
    if (gpu.output.find("GPU renderer unavailable") != std::string::npos) {
        GTEST_SKIP() << "no OpenGL 4.5 context here: " << gpu.output;
    }
    EXPECT_NE(gpu.output.find("on the GPU"), std::string::npos) << gpu.output;
    const Result cpu = run("", std::string(kScene) + " --out " + dir + "/cpu.png");
    ASSERT_EQ(cpu.exitCode, 0) << cpu.output;
    const diaphane::Rgba8Image a = diaphane::readPng(dir + "/gpu.png");
    const diaphane::Rgba8Image b = diaphane::readPng(dir + "/cpu.png");
    ASSERT_EQ(a.width, 48);
    ASSERT_EQ(a.height, 40);
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    EXPECT_LE(largestDifference(a, b), 1);
}

// templates-cached on the GPU: the light volume from core's LightVolume, at each resolution and
// without global shadow, rendered on the GPU (no CPU fallback) and matching the CPU's PNG.
TEST(GpuCli, RendersTemplatesCachedOnTheGpu) {
    const std::string dir = diaphane::test::makeTempDir("diaphane-gpu-cli");
    const std::string scene =
        "render --phantom head --method templates-cached --size 40x40 --resolution 40";
    for (const char* options : {"", " --light-volume-resolution quarter --no-global-shadow"}) {
        const std::string args = scene + options;
        const Result gpu = run("", args + " --gpu --out " + dir + "/cached-gpu.png");
        ASSERT_EQ(gpu.exitCode, 0) << gpu.output;
        if (gpu.output.find("GPU renderer unavailable") != std::string::npos) {
            GTEST_SKIP() << "no OpenGL 4.5 context here: " << gpu.output;
        }
        EXPECT_NE(gpu.output.find("with templates-cached on the GPU ("), std::string::npos)
            << gpu.output;
        EXPECT_EQ(gpu.output.find("rendering on the CPU"), std::string::npos) << gpu.output;
        const Result cpu = run("", args + " --out " + dir + "/cached-cpu.png");
        ASSERT_EQ(cpu.exitCode, 0) << cpu.output;
        const diaphane::Rgba8Image a = diaphane::readPng(dir + "/cached-gpu.png");
        const diaphane::Rgba8Image b = diaphane::readPng(dir + "/cached-cpu.png");
        ASSERT_EQ(a.width, 40);
        ASSERT_EQ(a.height, 40);
        ASSERT_EQ(a.rgba.size(), b.rgba.size());
        // The half-float light volume moves a pixel by at most about 2e-3 linear: one 8-bit level.
        EXPECT_LE(largestDifference(a, b), 1) << options;
    }
}

TEST(GpuCli, FallsBackToTheCpuWithOneLineWhenThereIsNo45Context) {
    const std::string dir = diaphane::test::makeTempDir("diaphane-gpu-cli");
    // Mesa then refuses every 4.5 context, as an old driver would.
    const Result r = run("MESA_GL_VERSION_OVERRIDE=3.3",
                         std::string(kScene) + " --gpu --out " + dir + "/fallback.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(count(r.output, "GPU renderer unavailable"), 1) << r.output;
    EXPECT_EQ(count(r.output, "rendering on the CPU"), 1) << r.output;
    EXPECT_EQ(r.output.find("on the GPU ("), std::string::npos) << r.output;
    const Result cpu = run("", std::string(kScene) + " --out " + dir + "/cpu.png");
    ASSERT_EQ(cpu.exitCode, 0) << cpu.output;
    const diaphane::Rgba8Image a = diaphane::readPng(dir + "/fallback.png");
    const diaphane::Rgba8Image b = diaphane::readPng(dir + "/cpu.png");
    EXPECT_EQ(a.rgba, b.rgba) << "the fallback is the CPU image";
}

}  // namespace
