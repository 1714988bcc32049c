// GPU and CPU classify identically: the table the GPU fetches gives Classification::lookup's
// answer bit for bit, and the GPU's block grid and visibility equal core's BlockGrid.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "GlTestSupport.h"
#include "core/BlockGrid.h"
#include "core/Phantoms.h"
#include "core/VolumeSampler.h"
#include "render/ClassificationTable.h"
#include "render/GpuClassification.h"
#include "render/GpuPrograms.h"
#include "render/GpuVolume.h"

namespace diaphane {
namespace {

using render::ClassificationTable;

Classification classificationOf(const Scene& s) {
    return Classification(s.transferFunction, s.materials, s.volume->valueRange(),
                          s.referenceStepMm());
}

TEST(ClassificationTable, LookupEqualsTheCpuLookupExactly) {
    for (bool color : {false, true}) {
        const Scene s = makePhantom("head", {color, 16});
        const Classification c = classificationOf(s);
        const glm::dvec2 range = s.volume->valueRange();
        const ClassificationTable t = ClassificationTable::of(c, range);
        std::mt19937 rng(7);
        const double span = range.y - range.x;
        std::uniform_real_distribution<double> pick(range.x - 0.1 * span, range.y + 0.1 * span);
        for (int i = 0; i < 20000; ++i) {
            const float scalar = float(pick(rng));
            const Optics a = t.lookup(scalar), b = c.lookup(scalar);
            ASSERT_EQ(a.sigmaT, b.sigmaT) << "scalar " << scalar;
            ASSERT_EQ(a.color, b.color) << "scalar " << scalar;
            ASSERT_EQ(a.material, b.material) << "scalar " << scalar;
        }
    }
}

TEST(ClassificationTable, AnyVisibleEqualsMaxSigmaT) {
    const Scene s = makePhantom("hand", {false, 16});
    const Classification c = classificationOf(s);
    const ClassificationTable t = ClassificationTable::of(c, s.volume->valueRange());
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> pick(-1200.0f, 1200.0f);
    for (int i = 0; i < 20000; ++i) {
        float lo = pick(rng), hi = pick(rng);
        if (lo > hi) std::swap(lo, hi);
        ASSERT_EQ(t.anyVisible(lo, hi), c.maxSigmaT(lo, hi) > 0.0f) << lo << ".." << hi;
    }
}

class GpuBlockGrid : public test::GlTest {};

TEST_F(GpuBlockGrid, RangesAndVisibilityEqualCoreBlockGrid) {
    for (bool color : {false, true}) {
        Scene s = makePhantom("head", {color, 40});
        // A window that hides most tissue, so visibility is neither all nor nothing.
        s.materials.resize(1);
        const Classification c = classificationOf(s);
        render::GpuPrograms programs;
        render::GpuVolume volume(*s.volume);
        volume.computeBlockRanges(programs.get("block_ranges"));
        render::GpuClassification classification;
        classification.upload(c, s.volume->valueRange());
        classification.computeBlockVisibility(programs.get("block_visibility"), volume);

        const VolumeSampler sampler(*s.volume);
        const BlockGrid grid(sampler);
        ASSERT_EQ(volume.blockDims(), grid.blockDims());
        const int n = grid.blockCount();
        // Reading a texture back after shaders wrote it needs this barrier (fetches do not),
        // and rows of 5 one-byte texels need byte alignment.
        glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        std::vector<glm::vec2> ranges(static_cast<std::size_t>(n));
        glGetTextureImage(volume.blockRanges().id(), 0, GL_RG, GL_FLOAT,
                          GLsizei(ranges.size() * sizeof(glm::vec2)), ranges.data());
        std::vector<std::uint8_t> visible(static_cast<std::size_t>(n));
        glGetTextureImage(volume.blockVisible().id(), 0, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                          GLsizei(visible.size()), visible.data());
        const std::vector<std::uint8_t> expected = grid.visibility(c);
        int visibleBlocks = 0;
        for (int b = 0; b < n; ++b) {
            // 16-bit normalized texels decode to within a few thousandths of a scalar unit.
            EXPECT_NEAR(ranges[std::size_t(b)].x, grid.range(b).x, 1e-2) << "block " << b;
            EXPECT_NEAR(ranges[std::size_t(b)].y, grid.range(b).y, 1e-2) << "block " << b;
            EXPECT_EQ(visible[std::size_t(b)], expected[std::size_t(b)]) << "block " << b;
            visibleBlocks += expected[std::size_t(b)];
        }
        EXPECT_GT(visibleBlocks, 0);
        EXPECT_LT(visibleBlocks, n);
    }
}

}  // namespace
}  // namespace diaphane
