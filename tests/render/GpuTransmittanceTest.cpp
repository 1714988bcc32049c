// The first GPU lighting stage: GpuTransmittanceSweep (transmittance_sweep.comp) against core's
// sweepTransmittance (without the source), cell by cell, on the phantoms (scalar and colour),
// a label map and the shipped real CT, for directional lights along each voxel axis and both
// signs, oblique ones, a point light, and light-volume cell sizes 1 and 2. Prints RMSE, the
// largest difference and the GPU time (timer query) of each; on failure writes both grids'
// middle slices as PNG.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "GlTestSupport.h"
#include "core/Image.h"
#include "core/Phantoms.h"
#include "core/TransmittanceSweep.h"
#include "io/SceneBuilder.h"
#include "io/VolumeLoader.h"
#include "render/GpuTransmittanceSweep.h"
#include "support/LabelScenes.h"
#include "support/Preparing.h"

namespace diaphane {
namespace {

// Float on the GPU against double on the CPU, and the texture unit's trilinear filter against
// VolumeSampler's: measured on llvmpipe, RMSE up to 3.5e-6 and the largest difference 8.1e-5
// (point light, scalar head) over every case below; 5x that.
constexpr double kRmse = 2e-5;
constexpr double kMax = 4e-4;

struct Difference {
    double rmse = 0.0, max = 0.0;
};

Difference compare(const std::vector<float>& gpu, const TransmittanceGrid& cpu) {
    Difference d;
    const std::vector<float>& c = cpu.values();
    double sum = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const double e = double(gpu[i]) - double(c[i]);
        sum += e * e;
        d.max = std::max(d.max, std::abs(e));
    }
    d.rmse = c.empty() ? 0.0 : std::sqrt(sum / double(c.size()));
    return d;
}

/// The middle slice (z) of a grid as a grey image.
Image middleSlice(const std::vector<float>& cells, glm::ivec3 dims) {
    Image img(dims.x, dims.y);
    const int z = dims.z / 2;
    for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x) {
            const float t = cells[(std::size_t(z) * dims.y + y) * dims.x + x];
            img.at(x, y) = glm::vec4(t, t, t, 1.0f);
        }
    return img;
}

class GpuTransmittance : public test::GlTest {
protected:
    /// Sweeps `light` over the prepared scene on both and compares; returns the difference.
    Difference check(const std::string& name, const test::PreparedHolder& holder,
                     const Light& light, int cellVoxels) {
        const PreparedScene& p = holder.prepared();
        render::GpuVolume volume(p.volume(), p.blocks().blockSize());
        render::GpuClassification classification;
        classification.upload(p.classification(), p.volume().valueRange());
        const render::GpuSweepRequest request = render::sweepRequest(p, light, cellVoxels);
        const render::GlTexture target =
            render::GpuTransmittanceSweep::allocate(volume.dims(), cellVoxels);
        render::GpuPrograms programs;
        render::GpuTransmittanceSweep sweep;
        const render::GpuSweepStats stats =
            sweep.sweep(programs, volume, classification, request, target, true);
        const std::vector<float> gpu = render::GpuTransmittanceSweep::read(target);
        const TransmittanceGrid cpu =
            sweepTransmittance(p.sampler(), p.classification(), p.voxelFromWorld(), light,
                               cellVoxels, p.referenceStepMm());
        EXPECT_EQ(target.size(), cpu.dims());
        const Difference d = compare(gpu, cpu);
        double lowest = 1.0;
        for (float t : cpu.values()) lowest = std::min(lowest, double(t));
        std::printf(
            "%-28s cells %dx%dx%d: RMSE %.2e, max %.2e, lowest T %.3f, %d dispatches, "
            "GPU %.1f ms, wall %.1f ms\n",
            name.c_str(), cpu.dims().x, cpu.dims().y, cpu.dims().z, d.rmse, d.max, lowest,
            stats.dispatches, stats.gpuMilliseconds, stats.wallMilliseconds);
        EXPECT_LT(d.rmse, kRmse) << name;
        EXPECT_LT(d.max, kMax) << name;
        EXPECT_LT(lowest, 0.5) << name << ": the light must be shadowed somewhere";
        if (::testing::Test::HasFailure()) {
            writePng("sweep-" + name + "-gpu.png", middleSlice(gpu, cpu.dims()));
            writePng("sweep-" + name + "-cpu.png", middleSlice(cpu.values(), cpu.dims()));
        }
        return d;
    }
};

Light directional(glm::dvec3 towardLight) {
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(towardLight);
    return l;
}

TEST_F(GpuTransmittance, MatchesTheCpuSweepOnThePhantoms) {
    for (const char* phantom : {"head", "hand"}) {
        for (bool color : {false, true}) {
            const test::PreparedHolder holder(makePhantom(phantom, {color, 40}));
            const std::string base = std::string(phantom) + (color ? "-color" : "-scalar");
            // The scene's own light, then each axis both ways and an oblique light.
            check(base + "-scene", holder, holder.prepared().lighting().lights.at(0), 1);
            const glm::dvec3 axes[] = {{1, 0.2, 0.1},   {-1, 0.3, -0.2}, {0.1, 1, 0.3},
                                       {0.2, -1, 0.1},  {0.3, 0.1, 1},   {-0.2, 0.2, -1},
                                       {0.6, 0.7, -0.5}};
            for (int i = 0; i < 7; ++i) {
                check(base + "-dir" + std::to_string(i), holder, directional(axes[i]), 1);
            }
            check(base + "-cells2", holder, directional({0.6, -0.5, 0.7}), 2);
        }
    }
}

TEST_F(GpuTransmittance, MatchesTheCpuForAPointLight) {
    const Scene scene = makePhantom("head", {false, 32});
    const test::PreparedHolder holder(scene);
    glm::dvec3 lo, hi;
    scene.worldBounds(lo, hi);
    Light l;
    l.type = LightType::Point;
    l.position = 0.5 * (lo + hi) + glm::dvec3(0.9, 0.4, 0.6) * glm::length(hi - lo);
    check("head-point", holder, l, 1);
    check("head-point-cells2", holder, l, 2);
}

TEST_F(GpuTransmittance, MatchesTheCpuOnALabelMap) {
    const test::PreparedHolder holder(test::labelPhantom(32, 8.0, 0.6f));
    ASSERT_TRUE(holder.prepared().sampler().isLabelMap());
    check("labels", holder, directional({0.4, -0.8, 0.3}), 1);
}

TEST_F(GpuTransmittance, MatchesTheCpuOnTheShippedRealCt) {
    io::LoadRequest request;
    request.path = std::string(DIAPHANE_SOURCE_DIR) + "/resources/examples/lidc-chest-ct.nrrd";
    const io::LoadedVolume loaded = io::loadVolume(request);
    const io::BuiltScene built = io::buildScene(loaded);
    const test::PreparedHolder holder(built.scene);
    check("lidc-scene", holder, holder.prepared().lighting().lights.at(0), 1);
    check("lidc-oblique-cells2", holder, directional({-0.3, 0.8, 0.5}), 2);
}

}  // namespace
}  // namespace diaphane
