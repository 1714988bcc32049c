// Out-of-core rendering (issue 21): the CPU ray caster streaming a brick store through a
// BrickCache within a memory budget, against the in-memory image of the same voxels.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "IoTestUtil.h"
#include "StoreTestUtil.h"
#include "core/CpuRayCaster.h"
#include "core/Error.h"
#include "core/Phantoms.h"
#include "core/PreparedScene.h"
#include "core/StreamedVolume.h"
#include "io/StoreBrickSource.h"
#include "io/StoreConversion.h"
#include "io/VolumeLoader.h"

namespace diaphane::test {
namespace {

constexpr int kImage = 48;

double rmse(const Image& a, const Image& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const glm::dvec4 d = glm::dvec4(a.pixels()[i]) - glm::dvec4(b.pixels()[i]);
        sum += glm::dot(d, d);
    }
    return std::sqrt(sum / double(a.pixels().size()));
}

double maxDiff(const Image& a, const Image& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const glm::vec4 d = glm::abs(a.pixels()[i] - b.pixels()[i]);
        m = std::max({m, double(d.x), double(d.y), double(d.z), double(d.w)});
    }
    return m;
}

class Stream : public TempDirTest, public ::testing::WithParamInterface<bool> {
protected:
    Stream() : TempDirTest("diaphane-stream") {}

    // The head phantom (96 voxels across, int16 or RGB8) as NRRD, converted to a store with
    // 16-voxel bricks; the scene renders the NRRD read back (the voxels and geometry the store
    // holds).
    void SetUp() override {
        TempDirTest::SetUp();
        PhantomOptions po;
        po.size = 96;
        po.color = GetParam();
        scene_ = makePhantom("head", po);
        const Volume& v = *scene_.volume;
        std::vector<std::uint8_t> bytes(v.bytes(), v.bytes() + v.byteCount());
        glm::dmat3 axes = v.direction();
        for (int a = 0; a < 3; ++a) axes[a] *= v.spacing()[a];
        writeNrrd(path("head.nrrd"), v.dims(), v.type(), bytes, axes, v.origin());
        convert("head.nrrd", "head.h5");
        io::LoadRequest lr;
        lr.path = path("head.nrrd");
        scene_.volume = io::loadVolume(lr).volume;
        settings_.method = Method::Phong;
        settings_.threads = 2;
    }

    // A store with 16-voxel bricks.
    void convert(const std::string& source, const std::string& store) const {
        io::ConvertRequest r;
        r.source.path = path(source);
        r.source.memoryBudgetBytes = std::size_t(4) << 20;
        r.output = path(store);
        r.brick = 16;
        io::convertToStore(r);
    }
    Image inMemory(const Camera& camera, const RenderSettings& s) const {
        const PreparedScene prepared(scene_, s);
        return CpuRayCaster(prepared).render(camera, kImage, kImage, s);
    }
    Image streamed(const StreamedFrame& f, const Camera& camera, const RenderSettings& s) const {
        return CpuRayCaster(f).render(camera, kImage, kImage, s);
    }
    // The level-0 floats (and colours) of the whole volume, bytes.
    std::size_t volumeBytes() const { return scene_.volume->voxelCount() * (GetParam() ? 16 : 4); }
    // Frames until the cache has loaded everything the plan asks for; every frame renders.
    std::shared_ptr<const StreamedFrame> converge(StreamedVolume& sv, const Camera& camera,
                                                  std::vector<double>* errors = nullptr,
                                                  const Image* reference = nullptr) {
        std::shared_ptr<const StreamedFrame> f;
        for (int frame = 0; frame < 200; ++frame) {
            f.reset();  // the cache may evict what the last frame held
            f = sv.frame(scene_, camera, kImage, kImage, settings_);
            if (errors) errors->push_back(rmse(streamed(*f, camera, settings_), *reference));
            if (f->complete) return f;
            sv.cache().waitIdle();
        }
        ADD_FAILURE() << "did not converge in 200 frames";
        return f;
    }

    Scene scene_;
    RenderSettings settings_;
};

TEST_P(Stream, EqualsTheInMemoryImageAtFullResolutionWhenEverythingFits) {
    StreamOptions o;
    o.budgetBytes = std::size_t(64) << 20;
    o.voxelPixels = 0.0;  // level 0 everywhere
    StreamedVolume sv(io::StoreBrickSource::open(path("head.h5")), o);
    for (Method m : {Method::Unlit, Method::Phong}) {
        settings_.method = m;
        const std::shared_ptr<const StreamedFrame> f = converge(sv, scene_.camera);
        ASSERT_TRUE(f->complete);
        EXPECT_EQ(f->shownAt[0], f->bricksInView);
        EXPECT_GT(f->bricksInView, 0);
        const Image a = inMemory(scene_.camera, settings_);
        const Image b = streamed(*f, scene_.camera, settings_);
        EXPECT_EQ(maxDiff(a, b), 0.0) << methodName(m);
    }
}

TEST_P(Stream, WithAnEighthOfTheVolumeEveryFrameCompletesWithinTheBudgetAndConverges) {
    const std::size_t budget = volumeBytes() / 8;
    StreamOptions o;
    o.budgetBytes = budget;
    o.voxelPixels = 0.0;
    StreamedVolume sv(io::StoreBrickSource::open(path("head.h5")), o);
    const Image reference = inMemory(scene_.camera, settings_);
    // The coarsest level alone: what the first frame could show.
    StreamOptions coarse = o;
    coarse.budgetBytes =
        StreamedVolume(io::StoreBrickSource::open(path("head.h5")), o).cache().coarsestBytes() +
        std::size_t(16 * 16 * 16 * 3);
    StreamedVolume coarsest(io::StoreBrickSource::open(path("head.h5")), coarse);
    const double coarsestError =
        rmse(streamed(*converge(coarsest, scene_.camera), scene_.camera, settings_), reference);

    // The whole head in view: every brick refined as far as the budget allows, nearest finest.
    std::vector<double> errors;
    std::shared_ptr<const StreamedFrame> f = converge(sv, scene_.camera, &errors, &reference);
    ASSERT_TRUE(f->complete);
    EXPECT_LT(errors.back(), 0.5 * coarsestError);
    EXPECT_LE(errors.back(), errors.front());
    EXPECT_LT(f->shownAt[0], f->bricksInView);          // not all of them fit at full resolution
    EXPECT_LT(f->shownAt.back(), f->bricksInView / 2);  // but most are finer than the coarsest
    EXPECT_LE(sv.cache().stats().peakBytes, budget);    // measured, never more
    EXPECT_GT(sv.cache().stats().loads, 1u);
    f.reset();

    // A narrow view (a telephoto lens) sees bricks that fit: the image becomes the in-memory one.
    Camera close = scene_.camera;
    close.fovYDeg = 6.0;
    const Image closeReference = inMemory(close, settings_);
    errors.clear();
    f = converge(sv, close, &errors, &closeReference);
    ASSERT_TRUE(f->complete);
    EXPECT_EQ(f->shownAt[0], f->bricksInView);
    EXPECT_EQ(errors.back(), 0.0);
    EXPECT_GT(sv.cache().stats().evictions, 0u);  // the far view's bricks made room
    EXPECT_LE(sv.cache().stats().peakBytes, budget);
}

TEST_P(Stream, ChoosesCoarserLevelsForASmallImage) {
    StreamOptions o;
    o.budgetBytes = std::size_t(64) << 20;
    StreamedVolume sv(io::StoreBrickSource::open(path("head.h5")), o);  // a voxel per pixel
    const std::shared_ptr<const StreamedFrame> f =
        sv.frame(scene_, scene_.camera, 24, 24, settings_);
    // 96 voxels across 24 pixels: level 2 (4 voxels a pixel) is fine enough.
    EXPECT_EQ(f->plannedAt[0], 0);
    EXPECT_EQ(f->plannedAt[1], 0);
    EXPECT_GT(f->plannedAt[2], 0);
}

TEST_P(Stream, EmptyBricksAreNeverRead) {
    // A ball in an empty box: only the bricks around it can show.
    const glm::ivec3 dims(96);
    const bool color = GetParam();
    const ScalarType type = color ? ScalarType::RGB8 : ScalarType::Int16;
    const std::size_t bpv = bytesPerVoxel(type);
    std::vector<std::uint8_t> voxels(std::size_t(dims.x) * dims.y * dims.z * bpv, 0);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                if (glm::length(glm::vec3(i, j, k) - glm::vec3(47.5f)) > 12.0f) continue;
                std::uint8_t* p =
                    voxels.data() + ((std::size_t(k) * dims.y + j) * dims.x + i) * bpv;
                if (color) {
                    p[0] = p[1] = p[2] = 255;
                } else {
                    const std::int16_t v = 1000;
                    std::memcpy(p, &v, 2);
                }
            }
    writeNrrd(path("ball.nrrd"), dims, type, voxels, glm::dmat3(1.0), glm::dvec3(0.0));
    convert("ball.nrrd", "ball.h5");
    const float top = color ? 255.0f : 1000.0f;
    scene_.transferFunction.setOpacityPoints({{0.5 * top, 0.0f}, {top, 1.0f}});
    scene_.camera.frame(glm::dvec3(-0.5), glm::dvec3(95.5));

    StreamOptions o;
    o.budgetBytes = std::size_t(64) << 20;
    o.voxelPixels = 0.0;
    StreamedVolume sv(io::StoreBrickSource::open(path("ball.h5")), o);
    const std::shared_ptr<const StreamedFrame> f = converge(sv, scene_.camera);
    // The ball spans bricks 2 and 3 on each axis; with their neighbours 1..4: 4^3 bricks of
    // level 0 and the coarsest level's one brick, never the other 152 of level 0.
    EXPECT_EQ(f->bricksInView, 64);
    EXPECT_EQ(sv.cache().stats().loads, 64u + 1u);
}

TEST_P(Stream, ACorruptBrickGivesAnErrorNamingItWhileStreaming) {
    // Brick (2, 2, 2) of level 0 is inside the head, so it is visible and wanted.
    ASSERT_TRUE(corruptChunk(path("head.h5"), 0, {32, 32, 32}));
    StreamOptions o;
    o.budgetBytes = std::size_t(64) << 20;
    o.voxelPixels = 0.0;
    StreamedVolume sv(io::StoreBrickSource::open(path("head.h5")), o);
    try {
        for (int i = 0; i < 200; ++i) {
            sv.frame(scene_, scene_.camera, kImage, kImage, settings_);
            sv.cache().waitIdle();
        }
        ADD_FAILURE() << "streamed a corrupt brick";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), path("head.h5"));
        EXPECT_TRUE(contains(e.reason(), "level 0 brick (2, 2, 2)")) << e.what();
    }
}

TEST_P(Stream, ABudgetBelowTheCoarsestLevelIsAnError) {
    StreamOptions o;
    o.budgetBytes = 1024;
    try {
        StreamedVolume sv(io::StoreBrickSource::open(path("head.h5")), o);
        ADD_FAILURE() << "streamed within 1 KiB";
    } catch (const Error& e) {
        EXPECT_TRUE(contains(e.what(), "coarsest level")) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Types, Stream, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Colour" : "Scalar"; });

}  // namespace
}  // namespace diaphane::test
