#include "core/FluenceSolver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>

#include "core/CpuRayCaster.h"
#include "core/PathTracer.h"
#include "core/Phantoms.h"
#include "core/Scene.h"
#include "support/MediumScenes.h"
#include "support/Preparing.h"

// The solved fluence against the path tracer on the scenes the half-space gain gets wrong: a slab
// of optical thickness 1 at albedo 1, a one-voxel-thick sheet and a 3 mm finger, each rendered
// from the lit side (reflected) and from the far side (transmitted) with the ray caster's
// compositing. Path-traced values carry their standard error, required far below the tolerance.

namespace diaphane {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Voxels 1 inside the mask and 0 elsewhere, one hard-edged material of extinction sigma (per mm)
// and albedo rho, no light and no ambient yet.
Scene maskScene(glm::ivec3 dims, double spacing, double sigma, float rho,
                const std::function<bool(int, int, int)>& inside) {
    return test::maskedMedium(dims, spacing, sigma, rho, inside);
}

Light lightFrom(bool below) {
    Light l;
    l.direction = glm::dvec3(0.0, 0.0, below ? -1.0 : 1.0);
    return l;
}

// Orthographic, looking down (-z) at a patch around (0, 0, 0), mu = sin(elevation).
Camera topCamera(double patchMm, double elevationDeg = 90.0) {
    Camera c;
    c.projection = Projection::Orthographic;
    c.distance = 400.0;
    c.elevationDeg = elevationDeg;
    c.orthoHeight = patchMm;
    return c;
}

double meanRed(const Image& img) {
    double s = 0.0;
    for (const glm::vec4& p : img.pixels()) s += p.r;
    return s / double(img.pixels().size());
}

struct Measured {
    double pathTraced = 0.0, standardError = 0.0;
    double solved = 0.0;
    double halfSpaceGain = 0.0;  ///< templates-cached with <H>^2 (the light volume of today)
    double single = 0.0;         ///< the shadow method: single scattering only
    FluenceStats stats;
};

// The radiance over an 8x8 patch seen by `camera`, four ways.
Measured measure(const Scene& scene, const Camera& camera, int spp, std::uint64_t seed) {
    Measured m;
    test::PreparingTracer tracer(scene);
    PathTraceSettings ps;
    ps.seed = seed;
    ps.samplesPerPixel = spp;
    const Image pt = tracer.render(camera, 8, 8, ps);
    const Image se = tracer.standardError();
    double var = 0.0;
    for (const glm::vec4& p : se.pixels()) var += double(p.r) * p.r;
    m.pathTraced = meanRed(pt);
    m.standardError = std::sqrt(var) / 64.0;

    // The renderers' method fluence: PreparedScene solves, the CPU ray caster reads S = T + S_c.
    const test::PreparingCaster caster(scene);
    RenderSettings rs;
    rs.method = Method::Fluence;
    m.solved = meanRed(caster.render(camera, 8, 8, rs));
    EXPECT_TRUE(caster.lastPrepare().fluenceBuilt);
    m.stats = caster.lastPrepare().fluence;

    rs.method = Method::TemplatesCached;
    rs.lightVolume.downsample = 1;
    m.halfSpaceGain = meanRed(caster.render(camera, 8, 8, rs));
    rs.method = Method::Shadow;
    m.single = meanRed(caster.render(camera, 8, 8, rs));
    return m;
}

void report(const char* what, const Measured& m) {
    std::printf(
        "%-34s path traced %.5f +- %.5f | solved %.5f (%+.1f%%) | half-space gain %.5f "
        "(%+.1f%%) | single scattering %.5f (%+.1f%%)\n",
        what, m.pathTraced, m.standardError, m.solved, 100.0 * (m.solved / m.pathTraced - 1.0),
        m.halfSpaceGain, 100.0 * (m.halfSpaceGain / m.pathTraced - 1.0), m.single,
        100.0 * (m.single / m.pathTraced - 1.0));
    std::printf("  %s; %.0f ms\n", m.stats.plan.describe().c_str(), m.stats.msTotal);
}

TEST(FluenceSolverVsPathTracer, SlabOfOpticalThicknessOneAtAlbedoOne) {
    // 64 x 64 x 8 mm at 1 mm, sigma_t 1/8 per mm: tau = 1, 8 mean free paths wide. Normal
    // incidence; the radiance at mu = 1 and the flux (Gauss-Legendre in mu, 3 nodes), each side.
    const Scene base = maskScene({64, 64, 8}, 1.0, 0.125, 1.0f, [](int, int, int) { return true; });
    const double nodes[3] = {0.1127017, 0.5, 0.8872983},
                 weights[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
    for (bool transmitted : {false, true}) {
        Scene s = base;
        s.lighting.lights = {lightFrom(transmitted)};
        const Measured normal = measure(s, topCamera(4.0), 2048, 3);
        report(
            transmitted ? "slab tau 1 rho 1, transmitted mu=1" : "slab tau 1 rho 1, reflected mu=1",
            normal);
        EXPECT_LT(normal.standardError, 0.005 * normal.pathTraced);
        EXPECT_NEAR(normal.solved / normal.pathTraced, 1.0, 0.02);
        double fluxPt = 0.0, fluxSe = 0.0, fluxSolved = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double mu = nodes[k];
            const Measured m = measure(s, topCamera(4.0, std::asin(mu) * 180.0 / kPi), 1024, 5 + k);
            // F = 2 pi int_0^1 I(mu) mu dmu; over the irradiance E = 4 pi radiance() = 4 pi:
            // F / E = (1/2) int_0^1 I mu dmu.
            fluxPt += 0.5 * weights[k] * mu * m.pathTraced;
            fluxSe += std::pow(0.5 * weights[k] * mu * m.standardError, 2);
            fluxSolved += 0.5 * weights[k] * mu * m.solved;
        }
        fluxSe = std::sqrt(fluxSe);
        std::printf("  %s flux / E: path traced %.5f +- %.5f, solved %.5f (%+.2f%%)\n",
                    transmitted ? "transmitted" : "reflected", fluxPt, fluxSe, fluxSolved,
                    100.0 * (fluxSolved / fluxPt - 1.0));
        EXPECT_NEAR(fluxSolved / fluxPt, 1.0, 0.02);
    }
}

TEST(FluenceSolverVsPathTracer, OneVoxelSheetAndThreeMillimetreFinger) {
    // The sheet: 0.5 mm voxels, one voxel thick, tau 1 across; the finger: a cylinder of radius
    // 1.5 mm along x at 0.25 mm voxels, tau 6 across. Albedo 0.9, white, lit along z.
    const Scene sheet =
        maskScene({48, 48, 7}, 0.5, 2.0, 0.9f, [](int, int, int k) { return k == 3; });
    const Scene finger = maskScene({64, 24, 24}, 0.25, 2.0, 0.9f, [](int, int j, int k) {
        const double y = (j - 11.5) * 0.25, z = (k - 11.5) * 0.25;
        return y * y + z * z <= 1.5 * 1.5;
    });
    struct Case {
        const char* name;
        const Scene* scene;
        double patchMm;
    };
    for (const Case& c : {Case{"sheet", &sheet, 4.0}, Case{"finger", &finger, 1.0}}) {
        for (bool transmitted : {false, true}) {
            Scene s = *c.scene;
            s.lighting.lights = {lightFrom(transmitted)};
            const Measured m = measure(s, topCamera(c.patchMm), 2048, 11);
            char what[64];
            std::snprintf(what, sizeof what, "%s, %s", c.name,
                          transmitted ? "transmitted" : "reflected");
            report(what, m);
            EXPECT_LT(m.standardError, 0.01 * m.pathTraced) << what;
            EXPECT_NEAR(m.solved / m.pathTraced, 1.0, 0.05) << what;
        }
    }
}

// A small heterogeneous scene for the plan and the build's bookkeeping: the head phantom.
struct Built {
    Scene scene;
    std::unique_ptr<VolumeSampler> sampler;
    std::unique_ptr<Classification> classification;
};

Built headScene(int size) {
    Built b;
    b.scene = makePhantom("head", {false, size});
    b.scene.lighting.ambient = glm::vec3(0.0f);
    const Volume& v = *b.scene.volume;
    b.sampler = std::make_unique<VolumeSampler>(v);
    b.classification = std::make_unique<Classification>(b.scene.transferFunction, b.scene.materials,
                                                        v.valueRange(), b.scene.referenceStepMm());
    return b;
}

TEST(FluenceSolverPlan, LowAlbedoSkipsTheCollidedSolveAndLeavesTheTransmittance) {
    Built b = headScene(24);
    for (Material& m : b.scene.materials) m.albedo = 0.01f;
    const Classification cls(b.scene.transferFunction, b.scene.materials,
                             b.scene.volume->valueRange(), b.scene.referenceStepMm());
    FluenceSolver solver(*b.sampler, b.scene.volume->voxelFromWorld(), b.scene.referenceStepMm());
    const FluenceStats st = solver.build(cls, b.scene.lighting, {});
    std::printf("%s\n", st.plan.describe().c_str());
    EXPECT_FALSE(st.plan.collided);
    EXPECT_NE(st.plan.describe().find("single scattering only"), std::string::npos);
    EXPECT_EQ(solver.collided().lightCount(), 0);
    // S is the transmittance alone.
    const glm::vec3 v(12.0f, 5.0f, 14.0f);
    EXPECT_EQ(solver.sample(v, 0), glm::vec3(solver.transmittanceAt(v, 0)));
}

TEST(FluenceSolverPlan, CellsFollowTheMeanFreePathTheDiffusionLengthAndTheBudget) {
    // The rule in isolation: a thick medium gets cells of a mean free path, an optically thin one
    // the coarsest grid, and the budget caps the count.
    SceneOptics o;
    o.volumeDims = {80, 80, 80};
    o.spacingMm = glm::dvec3(0.5);
    o.sourcePower = 1.0;
    o.sigmaT = 0.5;  // mfp 2 mm
    o.albedo = glm::dvec3(0.5);
    o.maxAlbedo = 0.6f;
    o.litExtentMm = 40.0;
    FluenceRule rule;
    rule.maxCells = 96 * 96 * 96;  // the rule's own choice here; the budget comes last
    FluencePlan p = FluencePlan::choose(o, rule);
    std::printf("thick:  %s\n", p.describe().c_str());
    EXPECT_TRUE(p.collided);
    // L_d = 2 / sqrt(3 * 0.5) = 1.63 mm: cells of L_d / 2 = 0.82 mm, one voxel (floor).
    EXPECT_EQ(p.layout.cellVoxels, glm::ivec3(1));
    o.sigmaT = 0.005;  // optical size 0.5
    p = FluencePlan::choose(o, rule);
    std::printf("thin:   %s\n", p.describe().c_str());
    EXPECT_EQ(p.layout.dims, glm::ivec3(8));
    o.sigmaT = 0.5;
    rule.maxCells = 32 * 32 * 32;
    p = FluencePlan::choose(o, rule);
    std::printf("budget: %s\n", p.describe().c_str());
    EXPECT_LE(p.layout.cellCount(), rule.maxCells);
    EXPECT_NE(p.reason.find("budget"), std::string::npos);
}

TEST(FluenceSolverBuild, ProgressCancelAndWarmStart) {
    Built b = headScene(32);
    FluenceSolver solver(*b.sampler, b.scene.volume->voxelFromWorld(), b.scene.referenceStepMm());
    FluenceOptions o;
    o.averagedSweeps = 0;
    std::vector<double> fractions;
    o.progress = [&](double f, const std::string&) { fractions.push_back(f); };
    const FluenceStats first = solver.build(*b.classification, b.scene.lighting, o);
    ASSERT_TRUE(first.plan.collided);
    ASSERT_FALSE(fractions.empty());
    for (std::size_t k = 1; k < fractions.size(); ++k) EXPECT_GE(fractions[k], fractions[k - 1]);
    EXPECT_EQ(fractions.back(), 1.0);
    const std::vector<glm::vec3> cells = solver.collided().cells(0);
    std::printf("first build: %d iterations, %s\n", first.lights[0].iterations,
                first.plan.describe().c_str());

    // The same inputs again start from the last solution and need fewer iterations.
    o.progress = nullptr;
    const FluenceStats again = solver.build(*b.classification, b.scene.lighting, o);
    std::printf("warm start: %d iterations\n", again.lights[0].iterations);
    const std::vector<glm::vec3> againCells = solver.collided().cells(0);
    EXPECT_TRUE(again.warmStarted);
    EXPECT_LT(again.lights[0].iterations, first.lights[0].iterations);

    // A build cancelled midway leaves the last one in place.
    std::atomic<bool> cancel{false};
    o.cancel = &cancel;
    o.progress = [&](double, const std::string& stage) {
        if (stage.rfind("light", 0) == 0) cancel = true;  // during the first solve
    };
    Lighting other = b.scene.lighting;
    other.lights[0].direction = glm::normalize(glm::dvec3(1.0, -1.0, 0.2));
    const FluenceStats cancelled = solver.build(*b.classification, other, o);
    EXPECT_TRUE(cancelled.cancelled);
    const std::vector<glm::vec3>& kept = solver.collided().cells(0);
    ASSERT_EQ(kept.size(), againCells.size());
    EXPECT_EQ(std::memcmp(kept.data(), againCells.data(), kept.size() * sizeof(glm::vec3)), 0);
    EXPECT_EQ(solver.plan().layout, first.plan.layout);
}

TEST(FluenceSolverBuild, DoesNotDependOnTheThreadCount) {
    Built b = headScene(24);
    std::vector<glm::vec3> one;
    for (int threads : {1, 2, 3}) {
        FluenceSolver solver(*b.sampler, b.scene.volume->voxelFromWorld(),
                             b.scene.referenceStepMm());
        FluenceOptions o;
        o.threads = threads;
        o.averagedSweeps = 2;
        solver.build(*b.classification, b.scene.lighting, o);
        const std::vector<glm::vec3>& cells = solver.collided().cells(0);
        if (threads == 1) {
            one = cells;
            continue;
        }
        ASSERT_EQ(cells.size(), one.size());
        EXPECT_EQ(std::memcmp(cells.data(), one.data(), cells.size() * sizeof(glm::vec3)), 0)
            << threads << " threads";
    }
}

}  // namespace
}  // namespace diaphane
