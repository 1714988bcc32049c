// The GPU ray caster against the CPU reference, image for image: every method on every phantom,
// scalar and colour, at 64x64 on 48-voxel phantoms (llvmpipe is slow).

#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "GlTestSupport.h"
#include "core/CpuRayCaster.h"
#include "core/Phantoms.h"
#include "render/GpuRayCaster.h"

namespace diaphane {
namespace {

using render::GpuRayCaster;

// Tolerances, linear RGBA. Scalar data: float on the GPU against double on the CPU and the
// texture unit's trilinear filter against VolumeSampler's leave differences around 1e-5, so
// RMSE 1e-4 and max 2e-3 (half an 8-bit level) catch any real mismatch. Colour data: the
// sRGB8 texture is decoded by the texture unit (Mesa's approximation of the sRGB curve) where
// the CPU uses the exact curve, worth up to about 1e-3; RMSE 1e-3 and max 4e-3 (one 8-bit level).
constexpr double kScalarRmse = 1e-4;
constexpr double kScalarMax = 2e-3;
constexpr double kColorRmse = 1e-3;
constexpr double kColorMax = 4e-3;
constexpr int kImageSize = 64;
constexpr int kPhantomSize = 48;

using Case = std::tuple<std::string, bool, Method>;

class GpuMatchesCpu : public test::GlTest, public ::testing::WithParamInterface<Case> {};

TEST_P(GpuMatchesCpu, WithinTolerance) {
    const auto& [phantom, color, method] = GetParam();
    const Scene scene = makePhantom(phantom, {color, kPhantomSize});
    RenderSettings settings;
    settings.method = method;
    const CpuRayCaster cpu(scene);
    const Image expected = cpu.render(scene.camera, kImageSize, kImageSize, settings);
    GpuRayCaster gpu(scene);
    const Image actual = gpu.renderImage(scene.camera, kImageSize, kImageSize, settings);
    const std::string name =
        "gpu-" + phantom + (color ? "-color-" : "-scalar-") + std::string(methodName(method));
    test::expectImagesClose(name, actual, expected, color ? kColorRmse : kScalarRmse,
                            color ? kColorMax : kScalarMax);
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    const auto& [phantom, color, method] = info.param;
    return phantom + (color ? "Color" : "Scalar") + std::string(methodName(method));
}

INSTANTIATE_TEST_SUITE_P(
    Phantoms, GpuMatchesCpu,
    ::testing::Combine(::testing::Values("head", "hand", "slab"), ::testing::Bool(),
                       ::testing::Values(Method::Unlit, Method::Phong, Method::Shadow)),
    caseName);

}  // namespace
}  // namespace diaphane
