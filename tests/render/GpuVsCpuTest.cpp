// The GPU ray caster against the CPU reference, image for image: every method on every phantom,
// scalar and colour, and a label map, at 64x64 on 48-voxel phantoms (llvmpipe is slow). Templates
// also with the paper's 32-bit packed photons and with the template options switched away from
// defaults.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <tuple>

#include "GlTestSupport.h"
#include "PreparingGpu.h"
#include "core/CpuRayCaster.h"
#include "core/CutMask.h"
#include "core/Phantoms.h"
#include "render/GpuRayCaster.h"
#include "support/LabelScenes.h"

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
// Templates: a sample's estimate has thresholds in it (early photon termination compares
// energy x ray transmittance with 0.02; a photon's material decides whether its energy is
// scaled by an opacity ratio up to 18), and the GPU's float transmittance and positions sit a
// few ulps from the CPU's doubles. Where a front sample straddles one of them the pixel differs
// visibly (0.24 seen with packed photons, whose quantized energies tie). So, as Filament's
// render diffs allow: at most 1% of the pixels beyond 1e-2, the others as tight as above.
constexpr double kTemplatesScalarRmse = 2e-4;
constexpr double kTemplatesMax = 1e-2;
constexpr double kTemplatesOutliers = 0.01;
constexpr int kImageSize = 64;
constexpr int kPhantomSize = 48;

using Case = std::tuple<std::string, bool, Method>;

class GpuMatchesCpu : public test::GlTest, public ::testing::WithParamInterface<Case> {};

// Renders the scene with the method on both and compares them with the tolerances of its data.
void expectGpuMatchesCpu(const Scene& scene, Method method, const std::string& name) {
    RenderSettings settings;
    settings.method = method;
    const test::PreparingCaster cpu(scene);
    const Image expected = cpu.render(scene.camera, kImageSize, kImageSize, settings);
    test::PreparingGpu gpu(scene);
    const Image actual = gpu.renderImage(scene.camera, kImageSize, kImageSize, settings);
    const bool color = scene.volume->isColor();
    const bool templates = method == Method::Templates;
    const double rmseTolerance =
        color ? kColorRmse : (templates ? kTemplatesScalarRmse : kScalarRmse);
    const double maxTolerance = templates ? kTemplatesMax : (color ? kColorMax : kScalarMax);
    test::expectImagesClose(name, actual, expected, rmseTolerance, maxTolerance,
                            templates ? kTemplatesOutliers : 0.0);
}

TEST_P(GpuMatchesCpu, WithinTolerance) {
    const auto& [phantom, color, method] = GetParam();
    expectGpuMatchesCpu(
        makePhantom(phantom, {color, kPhantomSize}), method,
        "gpu-" + phantom + (color ? "-color-" : "-scalar-") + std::string(methodName(method)));
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    const auto& [phantom, color, method] = info.param;
    return phantom + (color ? "Color" : "Scalar") + std::string(methodName(method));
}

INSTANTIATE_TEST_SUITE_P(Phantoms, GpuMatchesCpu,
                         ::testing::Combine(::testing::Values("head", "hand", "slab"),
                                            ::testing::Bool(),
                                            ::testing::Values(Method::Unlit, Method::Phong,
                                                              Method::Shadow, Method::Templates)),
                         caseName);

// Label maps: per-label indicator classification and indicator-gradient shading (label.glsl
// against core/LabelOptics.h) on the label phantom, whose translucent cube shows the sphere and
// the shell where label 1 touches label 3.
class GpuLabelsMatchCpu : public test::GlTest, public ::testing::WithParamInterface<Method> {};

TEST_P(GpuLabelsMatchCpu, WithinTolerance) {
    expectGpuMatchesCpu(test::labelPhantom(kPhantomSize, 14.0, 0.08f), GetParam(),
                        "gpu-labels-" + std::string(methodName(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(LabelPhantom, GpuLabelsMatchCpu,
                         ::testing::Values(Method::Unlit, Method::Phong, Method::Shadow,
                                           Method::Templates),
                         [](const ::testing::TestParamInfo<Method>& info) {
                             return std::string(methodName(info.param));
                         });

// Methods mip and minip, and the scissors' cut with them and with compositing methods: the head
// seen from the front with the image's left third cut away (the cut changes the image: the
// test also checks that).
class GpuCutAndProjectionsMatchCpu
    : public test::GlTest,
      public ::testing::WithParamInterface<std::tuple<Method, bool>> {};

TEST_P(GpuCutAndProjectionsMatchCpu, WithinTolerance) {
    const auto& [method, withCut] = GetParam();
    Scene scene = makePhantom("head", {false, kPhantomSize});
    if (method == Method::MinIntensity) {
        // The phantom's air is invisible and is every ray's minimum: make every value visible.
        const glm::dvec2 range = scene.volume->valueRange();
        scene.materials.clear();
        scene.transferFunction.setOpacityPoints({{range.x, 0.8f}, {range.y, 0.8f}});
    }
    if (withCut) {
        ScissorsShape shape;
        shape.camera = scene.camera;
        shape.width = shape.height = kImageSize;
        shape.polygon = {{-10, -10},
                         {kImageSize / 3.0, -10},
                         {kImageSize / 3.0, kImageSize + 10},
                         {-10, kImageSize + 10}};
        scene.cut = std::make_shared<const CutMask>(cutWithShape(nullptr, *scene.volume, shape));
        ASSERT_GT(scene.cut->cutCount(), 0u);
    }
    RenderSettings settings;
    settings.method = method;
    const test::PreparingCaster cpu(scene);
    const Image expected = cpu.render(scene.camera, kImageSize, kImageSize, settings);
    test::PreparingGpu gpu(scene);
    const Image actual = gpu.renderImage(scene.camera, kImageSize, kImageSize, settings);
    const std::string name =
        std::string("gpu-head-") + (withCut ? "cut-" : "") + std::string(methodName(method));
    test::expectImagesClose(name, actual, expected, kScalarRmse, kScalarMax);
    if (withCut) {
        Scene whole = scene;
        whole.cut = nullptr;
        const Image uncut =
            test::PreparingCaster(whole).render(whole.camera, kImageSize, kImageSize, settings);
        double left = 0.0, leftUncut = 0.0;
        for (int y = 0; y < kImageSize; ++y) {
            for (int x = 0; x < kImageSize / 3 - 2; ++x) {
                left = std::max(left, double(actual.at(x, y).a));
                leftUncut = std::max(leftUncut, double(uncut.at(x, y).a));
            }
        }
        EXPECT_EQ(left, 0.0) << "the GPU shows nothing where the scissors cut";
        EXPECT_GT(leftUncut, 0.1) << "there was something there to cut";
    }
}

std::string cutCaseName(const ::testing::TestParamInfo<std::tuple<Method, bool>>& info) {
    std::string n(methodName(std::get<0>(info.param)));
    n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
    return n + (std::get<1>(info.param) ? "Cut" : "Whole");
}

INSTANTIATE_TEST_SUITE_P(Head, GpuCutAndProjectionsMatchCpu,
                         ::testing::Values(std::tuple{Method::MaxIntensity, false},
                                           std::tuple{Method::MinIntensity, false},
                                           std::tuple{Method::MaxIntensity, true},
                                           std::tuple{Method::MinIntensity, true},
                                           std::tuple{Method::Unlit, true},
                                           std::tuple{Method::Phong, true}),
                         cutCaseName);

class GpuTemplatesMatchCpu : public test::GlTest {};

TEST_F(GpuTemplatesMatchCpu, WithPackedPhotonsAndOtherOptions) {
    struct Variant {
        const char* name;
        void (*change)(RenderSettings&);
    };
    const Variant variants[] = {
        {"packed", [](RenderSettings& s) { s.packedTemplates = true; }},
        {"one-template-no-thin-part",
         [](RenderSettings& s) {
             s.templatesPerSample = 1;
             s.thinPartMultiple = 1.0f;
         }},
        {"single-scattering", [](RenderSettings& s) { s.multipleScattering = false; }},
        {"every-photon-no-boundaries",
         [](RenderSettings& s) {
             s.earlyPhotonThreshold = 0.0f;
             s.templateBoundaries = false;
         }},
    };
    for (const char* phantom : {"head", "hand"}) {
        const Scene scene = makePhantom(phantom, {false, 40});
        const test::PreparingCaster cpu(scene);
        test::PreparingGpu gpu(scene);
        for (const Variant& v : variants) {
            RenderSettings settings;
            settings.method = Method::Templates;
            v.change(settings);
            RayCastStats cpuStats;
            render::GpuFrameStats gpuStats;
            const Image expected = cpu.render(scene.camera, 48, 48, settings, &cpuStats);
            const Image actual = gpu.renderImage(scene.camera, 48, 48, settings,
                                                 render::RenderQuality::Full, &gpuStats);
            test::expectImagesClose(std::string("gpu-") + phantom + "-templates-" + v.name, actual,
                                    expected, kTemplatesScalarRmse, kTemplatesMax,
                                    kTemplatesOutliers);
            // The same photons are read, up to the few samples whose template choice differs.
            EXPECT_NEAR(double(gpuStats.photonsRead), double(cpuStats.templates.photonsRead),
                        1e-3 * double(cpuStats.templates.photonsRead))
                << v.name;
        }
    }
}

}  // namespace
}  // namespace diaphane
