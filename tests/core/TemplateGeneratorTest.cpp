#include "core/TemplateGenerator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

namespace diaphane {
namespace {

void expectConserved(const TemplateParams& p, const ScatterTemplate& t) {
    const double total = t.energySum() + t.droppedEnergy;
    EXPECT_NEAR(total, 1.0, 1e-6) << "opacity " << p.opacity << " albedo " << p.albedo
                                  << " threshold " << p.threshold << " lights " << p.initialLights
                                  << " n " << p.refractiveIndex;
    EXPECT_LE(int(t.photons.size()), p.maxPhotons);
    EXPECT_LE(t.interactions, p.maxInteractions);
    for (std::size_t i = 0; i < t.photons.size(); ++i) {
        const Photon& ph = t.photons[i];
        ASSERT_TRUE(std::isfinite(ph.energy) && std::isfinite(ph.offset.x) &&
                    std::isfinite(ph.offset.y) && std::isfinite(ph.offset.z));
        EXPECT_GT(ph.energy, 0.0f);
        EXPECT_LE(glm::length(ph.offset), p.maxExtent + 1e-4f);
        if (i > 0) {
            EXPECT_GE(t.photons[i - 1].energy, ph.energy) << "not sorted";
        }
    }
}

// Every hard case of METHOD.md §9 that generation meets: opacity -> 0 and -> 1, albedo 0 and 1,
// threshold -> 0, refractive index 1 (no critical angle) to large.
TEST(TemplateGenerator, ConservesEnergyOverAParameterSweep) {
    int combinations = 0;
    for (float opacity : {1e-5f, 0.01f, 0.5f, 0.99f, 1.0f})
        for (float albedo : {0.0f, 0.5f, 0.95f, 1.0f})
            for (float threshold : {0.2f, 0.01f, 1e-5f, 0.0f})
                for (int lights : {1, 4, 16})
                    for (float n : {1.0f, 1.4f, 2.5f}) {
                        TemplateParams p;
                        p.opacity = opacity;
                        p.albedo = albedo;
                        p.threshold = threshold;
                        p.initialLights = lights;
                        p.refractiveIndex = n;
                        expectConserved(p, generateTemplate(p));
                        ++combinations;
                    }
    EXPECT_EQ(combinations, 720);
}

TEST(TemplateGenerator, CapsAreReportedWhenTheyStopWork) {
    TemplateParams p;
    p.albedo = 1.0f;     // nothing absorbed
    p.threshold = 0.0f;  // nothing stops by threshold
    const ScatterTemplate t = generateTemplate(p);
    EXPECT_GT(t.cappedEnergy + t.droppedEnergy, 0.0) << "the caps must have stopped this";
    EXPECT_LE(t.interactions, p.maxInteractions);
    // The paper's setting needs no cap.
    const ScatterTemplate paper = generateTemplate(TemplateParams{});
    EXPECT_EQ(paper.droppedEnergy, 0.0);
    EXPECT_EQ(paper.cappedEnergy, 0.0);
}

TEST(TemplateGenerator, IsBitIdenticalForASeedOnAnyThread) {
    TemplateParams p;
    p.seed = 77;
    const ScatterTemplate a = generateTemplate(p);
    std::vector<ScatterTemplate> fromThreads(4);
    std::vector<std::thread> threads;
    for (auto& slot : fromThreads) threads.emplace_back([&slot, p] { slot = generateTemplate(p); });
    for (auto& t : threads) t.join();
    for (const auto& b : fromThreads) {
        ASSERT_EQ(a.photons.size(), b.photons.size());
        EXPECT_EQ(
            std::memcmp(a.photons.data(), b.photons.data(), a.photons.size() * sizeof(Photon)), 0);
    }
    p.seed = 78;
    EXPECT_NE(generateTemplate(p).photons, a.photons);
}

TEST(TemplateGenerator, StatisticsFollowThePhysics) {
    // Four initial lights share the energy: the largest photon holds less than with one.
    TemplateParams one, four;
    one.initialLights = 1;
    four.initialLights = 4;
    const double shareOne = generateTemplate(one).largestShare();
    const double shareFour = generateTemplate(four).largestShare();
    EXPECT_LT(shareFour, 0.5 * shareOne);
    // Less absorption per interaction: light travels further before it is absorbed.
    double previous = 0.0;
    for (float opacity : {0.9f, 0.5f, 0.2f, 0.05f}) {
        TemplateParams p;
        p.opacity = opacity;
        const double d = generateTemplate(p).meanDistance();
        EXPECT_GT(d, previous) << opacity;
        previous = d;
    }
}

TEST(TemplateGenerator, PackingKeepsPhotonsWithinItsQuantization) {
    const ScatterTemplate t = generateTemplate(TemplateParams{});
    const PackedTemplate packed = packTemplate(t);
    EXPECT_EQ(packed.bytes(), 4 * t.photons.size() + 8);
    for (std::size_t i = 0; i < t.photons.size(); ++i) {
        const Photon q = packed.photon(i);
        for (int a = 0; a < 3; ++a) {
            EXPECT_LE(std::abs(q.offset[a] - t.photons[i].offset[a]),
                      0.5f * packed.positionScale / 127.0f + 1e-6f);
        }
        // sqrt-coded energy: the error bound grows with sqrt(energy).
        const float step = std::sqrt(t.photons[i].energy / packed.energyScale);
        EXPECT_LE(std::abs(q.energy - t.photons[i].energy),
                  packed.energyScale * (step / 255.0f + 0.25f / 65025.0f) + 1e-7f);
    }
}

}  // namespace
}  // namespace diaphane
