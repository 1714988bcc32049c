// Memory budget (downsampling, cropping, refusing), regions of interest, progress and
// cancellation, overflow checks, and label grids.

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <filesystem>

#include "IoTestUtil.h"
#include "VolumeAssembler.h"
#include "core/Error.h"
#include "io/LabelVolume.h"
#include "io/LoadCancelled.h"
#include "io/VolumeLoader.h"
#include "support/TestSupport.h"

namespace diaphane::test {
namespace {

// Found by fuzz_nrrd: an ASCII NRRD of a few hundred bytes declaring 4 x 30000000 x 2 voxels.
// Under a 64 MiB budget the volume would be downsampled, but reading one 480 MB source slice
// was not budgeted; it is now refused before any slice buffer exists.
TEST(Budget, ASliceLargerThanTheBudgetIsRefused) {
    io::LoadRequest r;
    r.path = DIAPHANE_SOURCE_DIR "/tests/io/data/fuzz-nrrd-huge-slice.nrrd";
    r.memoryBudgetBytes = std::size_t(64) << 20;
    const std::string e = errorOf(r);
    EXPECT_TRUE(contains(e, "fuzz-nrrd-huge-slice.nrrd")) << e;
    EXPECT_TRUE(contains(e,
                         "one 4x30000000 slice needs 458 MiB to read, more than the 64 MiB "
                         "memory budget"))
        << e;
}

TEST(Budget, LidcDownsampledByABoxFilterToFit) {
    REQUIRE_DATA(dir, "lidc_idri_0314_ct_subset");
    const io::LoadedVolume full = load(dir);
    io::LoadRequest r;
    r.path = dir;
    r.memoryBudgetBytes = 4 << 20;  // the full volume needs 24 MiB
    const io::LoadedVolume small = load(r);
    const glm::ivec3 f = small.metadata.downsample;
    // In-plane first (0.78 mm is finer than 1 mm), then z: 1.56 x 1.56 x 2 mm.
    EXPECT_EQ(f, glm::ivec3(2, 2, 2));
    EXPECT_EQ(small.volume->dims(), (glm::ivec3(512, 512, 48) + f - 1) / f);
    EXPECT_LE(small.volume->byteCount(), r.memoryBudgetBytes);
    EXPECT_EQ(small.volume->spacing(), full.volume->spacing() * glm::dvec3(f));
    ASSERT_FALSE(small.metadata.warnings.empty());
    EXPECT_TRUE(contains(small.metadata.warnings.back(), "downsampled by 2x2x2 (box filter)"));
    EXPECT_TRUE(contains(small.metadata.warnings.back(), "more than the 4 MiB memory budget"));
    // Each voxel is the rounded mean of its box, and sits at the box's centre.
    for (const glm::ivec3 v :
         {glm::ivec3(40, 60, 3), glm::ivec3(85, 85, 12), glm::ivec3(100, 30, 20)}) {
        double sum = 0.0;
        for (int k = 0; k < f.z; ++k)
            for (int j = 0; j < f.y; ++j)
                for (int i = 0; i < f.x; ++i)
                    sum += full.volume->scalar(v.x * f.x + i, v.y * f.y + j, v.z * f.z + k);
        EXPECT_NEAR(small.volume->scalar(v.x, v.y, v.z), sum / (f.x * f.y * f.z), 0.5 + 1e-3);
        const glm::dvec3 centre =
            full.volume->worldFromVoxel(glm::dvec3(v * f) + 0.5 * glm::dvec3(f - 1));
        EXPECT_LT(glm::length(small.volume->worldFromVoxel(glm::dvec3(v)) - centre), 1e-9);
    }
}

TEST(Budget, CropRefuseAndRegionOfInterest) {
    REQUIRE_DATA(dir, "lidc_idri_0314_ct_subset");
    const io::LoadedVolume full = load(dir);
    io::LoadRequest r;
    r.path = dir;
    r.memoryBudgetBytes = 4 << 20;
    r.overBudget = io::OverBudget::Crop;
    const io::LoadedVolume crop = load(r);
    EXPECT_EQ(crop.metadata.downsample, glm::ivec3(1));
    EXPECT_LE(crop.volume->byteCount(), r.memoryBudgetBytes);
    const glm::ivec3 b = crop.metadata.roi.begin;
    EXPECT_EQ(crop.volume->scalar(10, 20, 5), full.volume->scalar(b.x + 10, b.y + 20, b.z + 5));
    EXPECT_LT(glm::length(crop.volume->origin() - full.volume->worldFromVoxel(glm::dvec3(b))),
              1e-9);
    EXPECT_TRUE(contains(crop.metadata.warnings.back(), "cropped to the centred"));

    r.overBudget = io::OverBudget::Refuse;
    const std::string e = errorOf(r);
    EXPECT_TRUE(
        contains(e, "the 512x512x48 int16 volume needs 24 MiB, more than the 4 MiB memory budget"))
        << e;

    io::LoadRequest roi;
    roi.path = dir;
    roi.roi = io::VoxelBox{{100, 150, 10}, {300, 350, 20}};
    const io::LoadedVolume part = load(roi);
    EXPECT_EQ(part.volume->dims(), glm::ivec3(200, 200, 10));
    EXPECT_EQ(part.volume->scalar(7, 9, 3), full.volume->scalar(107, 159, 13));
    roi.roi = io::VoxelBox{{0, 0, 0}, {600, 10, 10}};
    EXPECT_TRUE(contains(errorOf(roi), "outside the 512x512x48 volume")) << errorOf(roi);
}

TEST(Progress, ReportsAndCancels) {
    REQUIRE_DATA(dir, "lidc_idri_0314_ct_subset");
    io::LoadRequest r;
    r.path = dir;
    std::vector<double> seen;
    r.progress = [&](double f, const std::string&) {
        seen.push_back(f);
        return true;
    };
    load(r);
    ASSERT_GT(seen.size(), 10u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);

    // Cancel while decoding (after the headers): the load stops with LoadCancelled.
    std::atomic<int> calls{0};
    std::string lastStage;
    r.progress = [&](double, const std::string& stage) {
        lastStage = stage;
        return ++calls < 60;
    };
    EXPECT_THROW(io::loadVolume(r), io::LoadCancelled);
    EXPECT_EQ(calls.load(), 60);
    EXPECT_EQ(lastStage, "decoding DICOM slices");
    try {
        io::loadVolume(r);
    } catch (const io::LoadCancelled& e) {
        EXPECT_EQ(e.subject(), dir);
        EXPECT_EQ(e.reason(), "loading cancelled");
    }
}

TEST(Overflow, HugeDeclaredSizesFailBeforeAllocating) {
    const std::string dir = makeTempDir("diaphane-overflow");
    // 2^31-1 cubed overflows 64 bits.
    writeText(dir + "/a.nrrd",
              "NRRD0004\ntype: short\ndimension: 3\nsizes: 2147483647 2147483647 2147483647\n"
              "endian: little\nencoding: raw\n\n");
    io::LoadRequest r;
    r.path = dir + "/a.nrrd";
    EXPECT_TRUE(contains(errorOf(r), "overflow")) << errorOf(r);
    // A DICOM file whose header claims 65535x65535 pixels in a few kilobytes.
    REQUIRE_PYDICOM(pd);
    std::vector<std::uint8_t> mr = readBytes(pd + "/MR_small.dcm");
    const std::uint8_t rowsTag[] = {0x28, 0x00, 0x10, 0x00, 'U', 'S', 0x02, 0x00};
    const std::uint8_t colsTag[] = {0x28, 0x00, 0x11, 0x00, 'U', 'S', 0x02, 0x00};
    for (const std::uint8_t* tag : {rowsTag, colsTag}) {
        auto it = std::search(mr.begin(), mr.end(), tag, tag + 8);
        ASSERT_NE(it, mr.end());
        it[8] = 0xFF;
        it[9] = 0xFF;
    }
    writeBytes(dir + "/huge.dcm", mr);
    r.path = dir + "/huge.dcm";
    const std::string e = errorOf(r);
    EXPECT_TRUE(contains(e, "65535x65535")) << e;
    EXPECT_TRUE(contains(e, "memory budget") || contains(e, "pixel data holds")) << e;
    std::filesystem::remove_all(dir);
}

Volume grid(glm::ivec3 dims, glm::dvec3 spacing, glm::dvec3 origin,
            glm::dmat3 dir = glm::dmat3(1.0)) {
    Volume v(dims, ScalarType::UInt8);
    v.setSpacing(spacing);
    v.setOrigin(origin);
    v.setDirection(dir);
    return v;
}

io::LoadedVolume asLoaded(const Volume& v) {
    io::LoadedVolume l;
    l.volume = std::make_shared<Volume>(v);
    l.metadata.sourceDims = v.dims();
    l.metadata.sourceWorldFromVoxel = v.worldFromVoxel();
    l.metadata.roi = {glm::ivec3(0), v.dims()};
    return l;
}

TEST(LabelGrid, SameVoxelCentresUpToAxisOrderAreAccepted) {
    const Volume image = grid({4, 3, 2}, {1, 2, 3}, {10, 20, 30});
    // The same grid with i flipped and i/j swapped: labels land on the right voxels.
    const glm::dmat3 d(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
    Volume labels = grid({3, 4, 2}, {2, 1, 3}, {13, 20, 30}, d);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 3; ++i) labels.setScalar(i, j, k, float(1 + i + 3 * j + 12 * k));
    const auto aligned = io::alignLabels(labels, asLoaded(image), "labels.nrrd");
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i) {
                const glm::dvec3 w = image.worldFromVoxel(glm::dvec3(i, j, k));
                EXPECT_EQ(aligned->scalar(i, j, k), labels.sampleNearestWorld(w));
            }
    // Half a voxel off, a different spacing, or a smaller grid: rejected.
    for (const Volume& bad :
         {grid({4, 3, 2}, {1, 2, 3}, {10.5, 20, 30}), grid({4, 3, 2}, {1, 2, 2.9}, {10, 20, 30}),
          grid({4, 3, 1}, {1, 2, 3}, {10, 20, 30})}) {
        try {
            io::alignLabels(bad, asLoaded(image), "labels.nrrd");
            ADD_FAILURE() << "mismatched grid accepted";
        } catch (const Error& e) {
            EXPECT_EQ(e.subject(), "labels.nrrd");
            EXPECT_TRUE(contains(e.reason(), "does not match")) << e.what();
        }
    }
    Volume fractional(glm::ivec3(4, 3, 2), ScalarType::Float32);
    fractional.setSpacing({1, 2, 3});
    fractional.setOrigin({10, 20, 30});
    fractional.setScalar(1, 1, 1, 2.5f);
    EXPECT_THROW(io::alignLabels(fractional, asLoaded(image), "x"), Error);
}

TEST(Assembly, PlansAreCheckedAndIsotropic) {
    io::SourceGrid g;
    g.dims = {1000, 1000, 100};
    g.spacing = {0.5, 0.5, 2.0};
    io::AssemblyOptions o;
    o.budgetBytes = 20 << 20;
    const io::AssemblyPlan p = io::planAssembly(g, ScalarType::Int16, o, "x");
    auto bytes = [&](glm::ivec3 f) {
        const glm::ivec3 d = (g.dims + f - 1) / f;
        return std::size_t(d.x) * std::size_t(d.y) * std::size_t(d.z) * 2;
    };
    EXPECT_LE(bytes(p.factor), o.budgetBytes);
    EXPECT_EQ(p.targetDims, (g.dims + p.factor - 1) / p.factor);
    // 0.5 mm in-plane is coarsened towards the 2 mm slices; z is left alone.
    EXPECT_EQ(p.factor.z, 1);
    const glm::dvec3 s = g.spacing * glm::dvec3(p.factor);
    EXPECT_LE(std::max({s.x, s.y, s.z}) / std::min({s.x, s.y, s.z}), 1.5);
    // Minimal: one step less on any axis would not fit.
    for (int a = 0; a < 3; ++a) {
        glm::ivec3 less = p.factor;
        if (--less[a] < 1) continue;
        EXPECT_GT(bytes(less), o.budgetBytes) << a;
    }
    o.policy = io::OverBudget::Refuse;
    EXPECT_THROW(io::planAssembly(g, ScalarType::Int16, o, "x"), Error);
}

}  // namespace
}  // namespace diaphane::test
