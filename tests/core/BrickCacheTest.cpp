// BrickCache with a source in memory: the coarsest level read up front, the budget never
// exceeded (measured), eviction of what no request wants and no frame holds, and a brick that
// cannot be read reported on the caller's thread.

#include "core/BrickCache.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <set>

#include "core/Error.h"

namespace diaphane {
namespace {

// 64^3 uint8 in 16-voxel bricks, then 32^3 and 16^3 (one brick); every voxel of a brick holds
// level * 50 + brick % 50.
class MemorySource : public BrickSource {
public:
    ScalarType type() const override { return ScalarType::UInt8; }
    int levelCount() const override { return 3; }
    BrickLevel level(int l) const override {
        BrickLevel b;
        b.dims = glm::ivec3(64 >> l);
        b.brickSize = glm::ivec3(16);
        b.brickCount = (b.dims + 15) / 16;
        b.factor = glm::ivec3(1 << l);
        return b;
    }
    glm::dvec3 spacing() const override { return glm::dvec3(1.0); }
    glm::dmat4 worldFromVoxel() const override { return glm::dmat4(1.0); }
    std::optional<glm::dvec2> valueRange() const override { return glm::dvec2(0, 255); }
    std::optional<glm::vec2> brickRange(int, glm::ivec3) const override { return std::nullopt; }
    void readBrick(int l, glm::ivec3 b, void* dst) const override {
        ++reads;
        const BrickLevel g = level(l);
        if (l == 0 && b == failing) throw Error("memory", "level 0 brick (1, 2, 3) is unreadable");
        const glm::ivec3 e = g.brickExtent(b);
        std::memset(dst, l * 50 + g.brickIndex(b) % 50, std::size_t(e.x) * e.y * e.z);
    }
    mutable std::atomic<int> reads{0};
    glm::ivec3 failing{-1};
};

constexpr std::size_t kBrick = 16 * 16 * 16 * sizeof(float);  // one resident brick
constexpr std::size_t kRaw = 16 * 16 * 16;                    // its read buffer

TEST(BrickCache, ReadsTheCoarsestLevelUpFrontAndConvertsToFloat) {
    auto source = std::make_shared<MemorySource>();
    BrickCache cache(source, 4 * kBrick + kRaw);
    EXPECT_EQ(source->reads, 1);
    const auto resident = cache.snapshot();
    ASSERT_EQ(resident.size(), 1u);
    EXPECT_EQ(resident[0].first.level, 2);
    EXPECT_EQ(resident[0].second->scalars.size(), 16u * 16 * 16);
    EXPECT_EQ(resident[0].second->scalars[123], 100.0f);
    EXPECT_EQ(cache.stats().bytes, kBrick);
}

TEST(BrickCache, NeverPassesTheBudgetAndEvictsWhatNoRequestWantsNorFrameHolds) {
    auto source = std::make_shared<MemorySource>();
    const std::size_t budget = 4 * kBrick + kRaw;  // the coarsest brick and three more
    BrickCache cache(source, budget);
    cache.request({{0, 0}, {0, 1}, {0, 2}});
    cache.waitIdle();
    EXPECT_EQ(cache.snapshot().size(), 4u);
    EXPECT_EQ(cache.snapshot()[0].second->scalars[0], 0.0f);

    // Three others: the first three make room (nothing holds them).
    cache.request({{0, 10}, {0, 11}, {0, 12}});
    cache.waitIdle();
    std::set<int> held;
    for (const auto& [key, brick] : cache.snapshot()) {
        if (key.level == 0) held.insert(key.brick);
    }
    EXPECT_EQ(held, (std::set<int>{10, 11, 12}));
    EXPECT_EQ(cache.stats().evictions, 3u);

    // A frame holds them: a new request waits rather than pass the budget...
    auto frame = cache.snapshot();
    cache.request({{0, 20}});
    cache.waitIdle();
    EXPECT_EQ(cache.snapshot().size(), 4u);
    // ...and loads once the frame lets go and asks again.
    frame.clear();
    cache.request({{0, 20}});
    cache.waitIdle();
    bool has20 = false;
    for (const auto& [key, brick] : cache.snapshot()) has20 = has20 || key.brick == 20;
    EXPECT_TRUE(has20);
    EXPECT_LE(cache.stats().peakBytes, budget);
    EXPECT_EQ(cache.stats().loads, 8u);  // the coarsest, 0..2, 10..12, 20
}

TEST(BrickCache, ABrickThatCannotBeReadIsReportedOnTheCallersThread) {
    auto source = std::make_shared<MemorySource>();
    source->failing = {1, 2, 3};
    BrickCache cache(source, 8 * kBrick + kRaw);
    cache.rethrowLoadError();  // nothing yet
    cache.request({{0, source->level(0).brickIndex({1, 2, 3})}});
    cache.waitIdle();
    try {
        cache.rethrowLoadError();
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), "memory");
        EXPECT_NE(e.reason().find("level 0 brick (1, 2, 3)"), std::string::npos);
    }
    EXPECT_LE(cache.stats().bytes, kBrick);  // the failed load's buffers were freed
}

TEST(BrickCache, ABudgetBelowTheCoarsestLevelIsAnError) {
    EXPECT_THROW(BrickCache(std::make_shared<MemorySource>(), kBrick), Error);
}

}  // namespace
}  // namespace diaphane
