// The second GPU lighting stage: the light volume of templates-cached built on the GPU
// (GpuLightVolume::build: transmittance_sweep.comp for the global shadow, then
// light_volume_build.comp's template estimate per cell) against core's LightVolume cell by cell
// (premultiplied factors), on the phantoms (scalar and colour) at full, half and quarter
// resolution, with and without global shadow, a point light, a label map and the shipped real
// CT. Prints RMSE, the largest difference and the stage times of each. And the ray caster with
// lightingOnGpu: templates-cached from the GPU-built light volume against the CPU's image, built
// again only when the light or the classification changed.

#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>
#include <cstdio>
#include <glm/gtc/packing.hpp>
#include <string>

#include "GlTestSupport.h"
#include "core/CpuRayCaster.h"
#include "core/LightVolume.h"
#include "core/Phantoms.h"
#include "io/SceneBuilder.h"
#include "io/VolumeLoader.h"
#include "render/GpuLightVolume.h"
#include "render/GpuRayCaster.h"
#include "support/LabelScenes.h"
#include "support/Preparing.h"

namespace diaphane {
namespace {

// F is stored in RGBA16F on both paths (the CPU's is uploaded, the GPU's written): half floats
// round F near 1 by up to 4.9e-4; the GPU estimate sums photons in float against the CPU's
// double and reads the volume through the texture unit, so a photon right on a material
// boundary may land on the other side (refraction, the opacity ratio) on one of them. Measured
// on llvmpipe over the cases below: RMSE 1.5e-4 to 1.14e-3, the largest difference 2.9e-2 in
// a handful of cells; at most 0.3 % of the cells with material differ by more than 5e-3 on
// scalar data, 3 % on colour data (Mesa decodes the sRGB colour texture in 8 bits, and F is the
// estimate divided by the albedo, so a dark colour's rounding grows).
constexpr double kRmse = 2e-3;
constexpr double kMax = 6e-2;
constexpr double kOutlier = 5e-3;
constexpr double kScalarOutlierShare = 0.01;
constexpr double kColorOutlierShare = 0.05;

RenderSettings cached(int downsample, bool globalShadow) {
    RenderSettings s;
    s.method = Method::TemplatesCached;
    s.lightVolume.downsample = downsample;
    s.lightVolume.globalShadow = globalShadow;
    return s;
}

RenderSettings withTemplates() {
    RenderSettings s;
    s.method = Method::Templates;
    return s;
}

std::vector<glm::vec4> readCells(const render::GlTexture& t) {
    const glm::ivec3 d = t.size();
    std::vector<glm::vec4> cells(std::size_t(d.x) * d.y * d.z);
    glGetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(cells.size() * sizeof(glm::vec4)),
                      cells.data());
    return cells;
}

class GpuLightVolumeBuild : public test::GlTest {
protected:
    void check(const std::string& name, const Scene& scene, const RenderSettings& settings) {
        const test::PreparedHolder holder(scene, withTemplates());
        const PreparedScene& p = holder.prepared();
        LightVolume cpu(p.sampler(), p.voxelFromWorld(), p.referenceStepMm(), settings.lightVolume);
        const LightVolumeStats cpuStats =
            cpu.build(p.classification(), p.templates(), scene.lighting, settings);

        render::GpuVolume volume(p.volume(), p.blocks().blockSize());
        render::GpuClassification classification;
        classification.upload(p.classification(), p.volume().valueRange());
        render::GpuTemplates templates;
        templates.upload(p.templates(), p.classification(), p.referenceStepMm());
        render::GpuPrograms programs;
        render::GpuLightVolume gpu;
        render::GpuLightVolumeInputs inputs;
        inputs.voxelFromWorld = p.voxelFromWorld();
        inputs.referenceStepMm = p.referenceStepMm();
        inputs.labelMap = p.sampler().isLabelMap();
        const render::GpuLightVolumeBuildStats stats = gpu.build(
            programs, volume, classification, templates, scene.lighting, settings, inputs, true);
        ASSERT_EQ(stats.cells, cpu.dims());
        for (int l = 0; l < int(scene.lighting.lights.size()); ++l) {
            const std::vector<glm::vec4> g = readCells(gpu.texture(l));
            const std::vector<glm::vec4> c = cpu.premultipliedFactors(l);
            ASSERT_EQ(g.size(), c.size());
            double sum = 0.0, worst = 0.0, mean = 0.0;
            int material = 0, validMismatch = 0, outliers = 0;
            for (std::size_t i = 0; i < c.size(); ++i) {
                if ((g[i].a > 0.5f) != (c[i].a > 0.5f)) ++validMismatch;
                if (c[i].a > 0.5f) {
                    ++material;
                    mean += c[i].r;
                }
                double cellWorst = 0.0;
                for (int ch = 0; ch < 4; ++ch) {
                    // The CPU's factors go to the GPU as half floats too.
                    const double e =
                        double(g[i][ch]) - double(glm::unpackHalf1x16(glm::packHalf1x16(c[i][ch])));
                    sum += e * e;
                    cellWorst = std::max(cellWorst, std::abs(e));
                }
                worst = std::max(worst, cellWorst);
                if (cellWorst > kOutlier) ++outliers;
            }
            const double rmse = std::sqrt(sum / double(4 * c.size()));
            std::printf(
                "%-26s light %d, cells %dx%dx%d (%d with material, mean F.r %.3f): "
                "RMSE %.2e, max %.2e, %d over %.0e; GPU sweep %.1f ms, estimate %.1f ms; CPU "
                "%.1f ms\n",
                name.c_str(), l, stats.cells.x, stats.cells.y, stats.cells.z, material,
                material ? mean / material : 0.0, rmse, worst, outliers, kOutlier,
                stats.sweepMilliseconds, stats.estimateMilliseconds, cpuStats.milliseconds);
            EXPECT_GT(material, 0) << name;
            EXPECT_EQ(validMismatch, 0) << name << ": cells with material differ";
            EXPECT_LT(rmse, kRmse) << name;
            EXPECT_LT(worst, kMax) << name;
            EXPECT_LE(
                outliers,
                (p.sampler().hasColor() ? kColorOutlierShare : kScalarOutlierShare) * material)
                << name;
        }
    }
};

TEST_F(GpuLightVolumeBuild, MatchesTheCpuLightVolumeOnThePhantoms) {
    for (const char* phantom : {"head", "hand"}) {
        for (bool color : {false, true}) {
            const Scene scene = makePhantom(phantom, {color, 32});
            const std::string base = std::string(phantom) + (color ? "-color" : "-scalar");
            for (int ds : {1, 2, 4}) {
                check(base + "-ds" + std::to_string(ds), scene, cached(ds, true));
            }
            check(base + "-local-shadow", scene, cached(2, false));
        }
    }
}

TEST_F(GpuLightVolumeBuild, MatchesTheCpuWithAPointLightAndTwoLights) {
    Scene scene = makePhantom("head", {false, 32});
    glm::dvec3 lo, hi;
    scene.worldBounds(lo, hi);
    Light point = scene.lighting.lights.at(0);
    point.type = LightType::Point;
    point.position = 0.5 * (lo + hi) + 1.5 * glm::length(hi - lo) * glm::normalize(point.direction);
    Light second = scene.lighting.lights.at(0);
    second.direction = glm::normalize(glm::dvec3(-0.5, 0.3, 0.8));
    scene.lighting.lights = {point, second};
    check("head-point-and-directional", scene, cached(2, true));
}

TEST_F(GpuLightVolumeBuild, MatchesTheCpuOnALabelMap) {
    check("labels", test::labelPhantom(32, 8.0, 0.6f), cached(2, true));
}

TEST_F(GpuLightVolumeBuild, MatchesTheCpuOnTheShippedRealCt) {
    io::LoadRequest request;
    request.path = std::string(DIAPHANE_SOURCE_DIR) + "/resources/examples/lidc-chest-ct.nrrd";
    const io::BuiltScene built = io::buildScene(io::loadVolume(request));
    check("lidc-quarter", built.scene, cached(4, true));
}

// The image from the GPU-built light volume: the cells differ from the CPU's by the RMSE above,
// so the image tolerances are GpuLightVolumeTest's (scalar 3e-4, colour 1e-3, max 4e-3) with
// room for that: measured on llvmpipe RMSE 2.0e-4 (scalar), 5.9e-4 (colour), max 3.4e-3.
constexpr double kImageScalarRmse = 5e-4;
constexpr double kImageColorRmse = 1.5e-3;
constexpr double kImageMax = 4e-3;
constexpr double kImageOutliers = 0.0;

TEST_F(GpuLightVolumeBuild, TheRayCasterRendersFromTheGpuLightVolume) {
    for (bool color : {false, true}) {
        Scene scene = makePhantom("head", {color, 32});
        const RenderSettings settings = cached(2, true);
        // The CPU reference: templates-cached with its own light volume.
        const test::PreparedHolder reference(scene, settings);
        // The GPU: prepared for templates (no light volume on the CPU), lit on the GPU.
        PreparedScene prepared;
        prepared.prepare(scene, withTemplates());
        render::GpuRayCasterOptions options;
        options.lightingOnGpu = true;
        render::GpuRayCaster gpu(options);
        gpu.upload(prepared, settings);
        ASSERT_TRUE(gpu.uploaded(prepared, settings));
        gpu.render(scene.camera, 48, 48, settings);
        const std::string name = std::string("gpu-lit-head") + (color ? "-color" : "-scalar");
        test::expectImagesClose(
            name, gpu.readImage(),
            CpuRayCaster(reference.prepared()).render(scene.camera, 48, 48, settings),
            color ? kImageColorRmse : kImageScalarRmse, kImageMax, kImageOutliers);
        EXPECT_EQ(gpu.lightVolumeBuilds(), 1);
        EXPECT_EQ(gpu.uploads().lightVolumeUploads, 0) << "nothing of the CPU's light volume";

        // A camera move builds nothing; a light change builds again.
        Camera moved = scene.camera;
        moved.orbit(30.0, 10.0);
        gpu.upload(prepared, settings);
        gpu.render(moved, 48, 48, settings);
        EXPECT_EQ(gpu.lightVolumeBuilds(), 1);
        scene.lighting.lights.at(0).direction =
            glm::normalize(scene.lighting.lights.at(0).direction + glm::dvec3(0.5, 0.0, 0.3));
        prepared.prepare(scene, withTemplates());
        EXPECT_FALSE(gpu.uploaded(prepared, settings));
        gpu.upload(prepared, settings);
        gpu.render(scene.camera, 48, 48, settings);
        EXPECT_EQ(gpu.lightVolumeBuilds(), 2);
        const test::PreparedHolder relit(scene, settings);
        test::expectImagesClose(
            name + "-relit", gpu.readImage(),
            CpuRayCaster(relit.prepared()).render(scene.camera, 48, 48, settings),
            color ? kImageColorRmse : kImageScalarRmse, kImageMax, kImageOutliers);
    }
}

}  // namespace
}  // namespace diaphane
