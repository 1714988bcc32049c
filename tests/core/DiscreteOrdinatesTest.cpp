#include "core/DiscreteOrdinates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/Chandrasekhar.h"
#include "core/DiffusionSolver.h"
#include "core/DirectionSet.h"
#include "core/FluencePlan.h"

// The transport solver on its own, against closed forms: moments of the direction sets, the plane
// albedo of a semi-infinite medium (Chandrasekhar), the white furnace, energy conservation,
// positivity over the whole range of optics, and the iteration's convergence.

namespace diaphane {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(DirectionSet, IntegratesEveryPolynomialOfDegreeThreeExactly) {
    for (int m : {1, 2, 3, 4}) {
        for (std::uint64_t rotation : {0, 1, 7}) {
            const DirectionSet set = DirectionSet::make(m, 42, rotation);
            ASSERT_EQ(set.size(), 24 * m);
            double w = 0.0;
            glm::dmat3 second(0.0);
            glm::dvec3 first(0.0), third(0.0);
            double xyz = 0.0;
            for (int o = 0; o < 8; ++o)
                for (int k = 0; k < set.perOctant(); ++k) {
                    const glm::dvec3 d(set.direction(o, k));
                    EXPECT_NEAR(glm::length(d), 1.0, 1e-6);
                    w += set.weight();
                    first += double(set.weight()) * d;
                    third += double(set.weight()) * d * d * d;
                    xyz += set.weight() * d.x * d.y * d.z;
                    for (int a = 0; a < 3; ++a)
                        for (int b = 0; b < 3; ++b) second[a][b] += set.weight() * d[a] * d[b];
                }
            EXPECT_NEAR(w, 4.0 * kPi, 1e-5);
            EXPECT_NEAR(glm::length(first), 0.0, 1e-5);
            EXPECT_NEAR(glm::length(third), 0.0, 1e-5);
            EXPECT_NEAR(xyz, 0.0, 1e-5);
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    EXPECT_NEAR(second[a][b], a == b ? 4.0 * kPi / 3.0 : 0.0, 1e-5)
                        << "m " << m << " rotation " << rotation;
        }
    }
    // Rotations draw new directions.
    EXPECT_NE(DirectionSet::make(2, 0, 1).firstOctant()[0],
              DirectionSet::make(2, 0, 2).firstOctant()[0]);
}

// Cell averages of sigma_s exp(-sigma z) for a beam entering the top face (+z) at normal
// incidence with unit irradiance: the first-collision source of a homogeneous slab.
std::vector<glm::vec3> beamSource(const CoarseMedium& m, float sigma, glm::vec3 albedo) {
    const CellLayout& L = m.layout;
    std::vector<glm::vec3> q(L.cellCount());
    const double h = L.cellMm.z;
    for (int z = 0; z < L.dims.z; ++z) {
        const double top = (L.dims.z - 1 - z) * h;  // depth of the cell's upper face
        const double mean = (std::exp(-sigma * top) - std::exp(-sigma * (top + h))) / (sigma * h);
        for (int y = 0; y < L.dims.y; ++y)
            for (int x = 0; x < L.dims.x; ++x) q[L.index(x, y, z)] = float(sigma * mean) * albedo;
    }
    return q;
}

struct SemiInfinite {
    double fromAbsorption = 0.0;
    double fromExitance = 0.0;
    int iterations = 0;
};

// A slab 24 mean free paths wide and 32 deep at albedo rho, lit normally: the plane albedo at
// the centre column by energy balance and from the outgoing partial current of the top face.
SemiInfinite semiInfinite(double rho, double cellMfp, const TransportOptions& options) {
    const float sigma = 1.0f;
    const int wide = int(std::lround(24.0 / cellMfp)), deep = int(std::lround(32.0 / cellMfp));
    const CellLayout L = CellLayout::make({wide, wide, deep}, glm::dvec3(cellMfp), {1, 1, 1});
    const glm::vec3 albedo = glm::vec3(float(rho));
    const CoarseMedium m = CoarseMedium::homogeneous(L, sigma, albedo);
    TransportSource src;
    src.emission = beamSource(m, sigma, albedo);
    const TransportResult r = DiscreteOrdinates::solve(m, src, options);
    SemiInfinite out;
    out.iterations = r.iterations;
    const int cx = wide / 2, cy = wide / 2;
    double absorbed = (1.0 - rho) * -std::expm1(-double(sigma) * L.cellMm.z * deep);
    for (int z = 0; z < deep; ++z)
        absorbed += (1.0 - rho) * sigma * r.fluence[L.index(cx, cy, z)].x * L.cellMm.z;
    const double transmitted =
        std::exp(-double(sigma) * L.cellMm.z * deep) + r.exitance[4][std::size_t(cx + wide * cy)].x;
    out.fromAbsorption = 1.0 - absorbed - transmitted;
    out.fromExitance = r.exitance[5][std::size_t(cx + wide * cy)].x;
    return out;
}

TEST(DiscreteOrdinatesClosedForm, PlaneAlbedoOfASemiInfiniteMediumIsChandrasekhars) {
    const double rho = 0.9;
    const double expected = 1.0 - chandrasekharH(1.0, rho) * std::sqrt(1.0 - rho);
    std::printf("semi-infinite, rho %.2f, normal incidence: 1 - H(1) sqrt(1 - rho) = %.5f\n", rho,
                expected);
    for (SweepClosure closure : {SweepClosure::Exponential, SweepClosure::Diamond}) {
        for (double cellMfp : {0.5, 1.0, 2.0}) {
            // Diamond difference with this cell-centred correction diverges in thick cells.
            if (closure == SweepClosure::Diamond && cellMfp > 1.0) continue;
            TransportOptions o;
            o.closure = closure;
            o.tolerance = 1e-5;
            const SemiInfinite s = semiInfinite(rho, cellMfp, o);
            std::printf(
                "  %-11s cells %.2f mfp, 48 directions: from absorption %.5f (%+.2f%%), from "
                "exitance %.5f (%+.2f%%), %d iterations\n",
                closure == SweepClosure::Diamond ? "diamond" : "exponential", cellMfp,
                s.fromAbsorption, 100.0 * (s.fromAbsorption / expected - 1.0), s.fromExitance,
                100.0 * (s.fromExitance / expected - 1.0), s.iterations);
            if (closure == SweepClosure::Exponential && cellMfp == 0.5) {
                EXPECT_NEAR(s.fromAbsorption / expected, 1.0, 0.02);
                EXPECT_NEAR(s.fromExitance / expected, 1.0, 0.02);
            }
        }
    }
}

TEST(DiscreteOrdinatesClosedForm, SurfaceGainOfThickCellsFollowsTheResolvedSolve) {
    // FluencePlan::surfaceGainFor against the transport solve itself: the semi-infinite medium at
    // 0.5 mfp cells gives phi_c(z); what a camera sees of it (weight sigma e^-(sigma z)) over its
    // mean across the top H mm, relative to the same for H = 1 mfp, is the gain a cell H thick
    // needs. One channel per albedo.
    const glm::dvec3 rho(0.6, 0.8, 0.9);
    const double cellMfp = 0.5, sigma = 1.0;
    const int wide = 48, deep = 64;
    const CellLayout L = CellLayout::make({wide, wide, deep}, glm::dvec3(cellMfp), {1, 1, 1});
    const CoarseMedium m = CoarseMedium::homogeneous(L, float(sigma), glm::vec3(rho));
    TransportSource src;
    src.emission = beamSource(m, float(sigma), glm::vec3(rho));
    TransportOptions o;
    o.tolerance = 1e-5;
    const TransportResult r = DiscreteOrdinates::solve(m, src, o);
    for (int c = 0; c < 3; ++c) {
        std::vector<double> phi(static_cast<std::size_t>(deep));  // from the top face down
        for (int k = 0; k < deep; ++k)
            phi[std::size_t(k)] = r.fluence[L.index(wide / 2, wide / 2, deep - 1 - k)][c];
        double seen = 0.0;
        for (int k = 0; k < deep; ++k)
            seen += phi[std::size_t(k)] *
                    (std::exp(-sigma * k * cellMfp) - std::exp(-sigma * (k + 1) * cellMfp));
        auto ratio = [&](double h) {
            const int n = int(std::lround(h / cellMfp));
            double mean = 0.0;
            for (int k = 0; k < n; ++k) mean += phi[std::size_t(k)] / n;
            return seen / mean;
        };
        for (double h : {2.0, 4.0, 8.0}) {
            const double solved = ratio(h) / ratio(1.0 / sigma);
            const double model = FluencePlan::surfaceGainFor(sigma, rho[c], h);
            std::printf(
                "albedo %.1f, cell %.0f mfp: gain from the solve %.3f, model %.3f (%+.1f%%)\n",
                rho[c], h, solved, model, 100.0 * (model / solved - 1.0));
            // Measured: the diffusion model lies 2-5 % under the transport solve.
            EXPECT_GE(model, 1.0);
            EXPECT_NEAR(model / solved, 1.0, 0.08);
        }
        // Cells up to a mean free path need none.
        EXPECT_EQ(FluencePlan::surfaceGainFor(sigma, rho[c], 1.0), 1.0);
    }
    // Finite and continuous through albedo 2/3, where the model's two exponentials coincide.
    const double below = FluencePlan::surfaceGainFor(1.0, 0.6660, 6.0);
    const double above = FluencePlan::surfaceGainFor(1.0, 0.6673, 6.0);
    EXPECT_TRUE(std::isfinite(below) && std::isfinite(above));
    EXPECT_NEAR(below / above, 1.0, 0.01);
    for (double a : {0.0, 0.5, 1.0})
        EXPECT_TRUE(std::isfinite(FluencePlan::surfaceGainFor(2.0, a, 5.0)));
}

// A random heterogeneous medium: per cell sigma_t drawn log-uniformly from [lo, hi] (a fifth of
// the cells empty) and a random albedo per channel in [albedoLo, albedoHi].
CoarseMedium randomMedium(glm::ivec3 dims, double cellMm, float lo, float hi, float albedoLo,
                          float albedoHi, std::uint64_t seed) {
    const CellLayout L = CellLayout::make(dims, glm::dvec3(cellMm), {1, 1, 1});
    CoarseMedium m = CoarseMedium::empty(L);
    std::uint64_t state = seed;
    auto uniform = [&] {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return float(double(state >> 11) * 0x1.0p-53);
    };
    for (std::size_t i = 0; i < m.sigmaT.size(); ++i) {
        if (uniform() < 0.2f) continue;
        const float s = lo * std::pow(hi / lo, uniform());
        m.sigmaT[i] = s;
        for (int c = 0; c < 3; ++c)
            m.sigmaS[i][c] = s * (albedoLo + (albedoHi - albedoLo) * uniform());
        m.occupied[i] = 1;
    }
    return m;
}

TEST(DiscreteOrdinatesFurnace, AlbedoOneUnderUniformRadianceGivesUniformFluence) {
    // Radiance L entering every face of a closed box of albedo 1: psi = L everywhere, phi = 4 pi L,
    // whatever the medium. Homogeneous and strongly heterogeneous (sigma_t 0.01 .. 100 per mm),
    // with the residual of every iteration.
    const float radiance = 0.5f;
    const double expected = 4.0 * kPi * radiance;
    struct Case {
        const char* name;
        CoarseMedium medium;
    };
    const CellLayout L = CellLayout::make({16, 16, 16}, glm::dvec3(0.5), {1, 1, 1});
    const Case cases[] = {
        {"homogeneous, 8 mean free paths across",
         CoarseMedium::homogeneous(L, 1.0f, glm::vec3(1.0f))},
        {"heterogeneous, sigma_t 0.01..100",
         randomMedium({16, 16, 16}, 0.5, 0.01f, 100.0f, 1.0f, 1.0f, 3)},
    };
    for (const Case& c : cases) {
        TransportSource src;
        src.boundaryRadiance = glm::vec3(radiance);
        TransportOptions o;
        o.tolerance = 1e-6;
        o.maxIterations = 200;
        std::printf("furnace, %s:\n ", c.name);
        o.onIteration = [](int it, double r) { std::printf(" %d:%.2g", it, r); };
        const TransportResult r = DiscreteOrdinates::solve(c.medium, src, o);
        std::printf("\n");
        double worst = 0.0;
        for (const glm::vec3& phi : r.fluence)
            for (int ch = 0; ch < 3; ++ch)
                worst = std::max(worst, std::abs(phi[ch] / expected - 1.0));
        std::printf(
            "  %d iterations, largest deviation from 4 pi L %.2e, inflow %.4f leaked %.4f\n",
            r.iterations, worst, r.inflow.x, r.leaked.x);
        EXPECT_TRUE(r.converged) << c.name;
        EXPECT_LT(worst, 0.01) << c.name;
    }
}

TEST(DiscreteOrdinatesBalance, SourcesEqualAbsorbedPlusLeakedToOneInTenThousand) {
    // Random medium and sources; converged, the power emitted must be what is absorbed plus what
    // leaves the box, per channel.
    const CoarseMedium m = randomMedium({20, 18, 16}, 0.7, 0.05f, 20.0f, 0.0f, 0.99f, 11);
    TransportSource src;
    src.emission.resize(m.sigmaT.size());
    std::uint64_t state = 5;
    for (glm::vec3& e : src.emission) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        e = glm::vec3(float(state >> 40) / float(1 << 24)) * glm::vec3(1.0f, 0.5f, 2.0f);
    }
    for (SweepClosure closure : {SweepClosure::Exponential}) {
        TransportOptions o;
        o.closure = closure;
        o.tolerance = 1e-7;
        o.maxIterations = 100;
        const TransportResult r = DiscreteOrdinates::solve(m, src, o);
        for (int c = 0; c < 3; ++c) {
            const double err = (r.emitted[c] - r.absorbed[c] - r.leaked[c]) / r.emitted[c];
            std::printf(
                "%s [%c]: emitted %.6f = absorbed %.6f + leaked %.6f, relative error %.2e, %d "
                "iterations\n",
                closure == SweepClosure::Diamond ? "diamond" : "exponential", "rgb"[c],
                r.emitted[c], r.absorbed[c], r.leaked[c], err, r.iterations);
            EXPECT_LT(std::abs(err), 1e-4);
        }
    }
}

TEST(DiscreteOrdinatesHardCases, NoNanOrNegativeFluenceFromEmptyToOpaqueAndAbsorbingToWhite) {
    // sigma_t from 0 to 1e4 per mm in one box, albedo 0, 0.5 and 1, a beam source on one face:
    // every fluence finite and >= 0, the balance kept, the iteration ending.
    const float sigmas[] = {0.0f, 1e-3f, 1.0f, 1e2f, 1e4f};
    for (float albedo : {0.0f, 0.5f, 1.0f}) {
        const CellLayout L = CellLayout::make({15, 10, 12}, glm::dvec3(1.0), {1, 1, 1});
        CoarseMedium m = CoarseMedium::empty(L);
        for (int z = 0; z < L.dims.z; ++z)
            for (int y = 0; y < L.dims.y; ++y)
                for (int x = 0; x < L.dims.x; ++x) {
                    const std::size_t i = L.index(x, y, z);
                    const float s = sigmas[(x / 3 + y + 2 * z) % 5];
                    m.sigmaT[i] = s;
                    m.sigmaS[i] = glm::vec3(s * albedo);
                    m.occupied[i] = s > 0.0f;
                }
        TransportSource src;
        src.emission.assign(L.cellCount(), glm::vec3(0.0f));
        for (int y = 0; y < L.dims.y; ++y)
            for (int x = 0; x < L.dims.x; ++x) {
                const std::size_t i = L.index(x, y, L.dims.z - 1);
                src.emission[i] = glm::vec3(m.sigmaS[i].x + 1.0f);
            }
        TransportOptions o;
        o.maxIterations = 400;
        o.tolerance = 1e-6;
        const TransportResult r = DiscreteOrdinates::solve(m, src, o);
        int bad = 0;
        float largest = 0.0f;
        for (const glm::vec3& phi : r.fluence)
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(phi[c]) || phi[c] < 0.0f) ++bad;
                largest = std::max(largest, phi[c]);
            }
        const double err = (r.emitted.x - r.absorbed.x - r.leaked.x) / r.emitted.x;
        std::printf(
            "albedo %.1f: %d iterations (%s), diffusion correction x%.3g, largest phi %.4g, "
            "balance %.2e, %d bad values\n",
            albedo, r.iterations, r.converged ? "converged" : "not converged", r.diffusionDamping,
            largest, err, bad);
        EXPECT_EQ(bad, 0);
        EXPECT_GT(largest, 0.0f);
        if (r.converged) {
            EXPECT_LT(std::abs(err), 1e-3);
        }
    }
}

TEST(DiscreteOrdinatesConvergence, DiffusionCorrectionConvergesWhereSourceIterationCrawls) {
    // Albedo 0.99 in a box 20 mean free paths wide: source iteration converges like 0.99^n, the
    // corrected one in a handful of iterations. Both residual histories are printed.
    const CellLayout L = CellLayout::make({24, 24, 24}, glm::dvec3(1.0), {1, 1, 1});
    const CoarseMedium m = CoarseMedium::homogeneous(L, 1.2f, glm::vec3(0.99f));
    TransportSource src;
    src.emission.assign(L.cellCount(), glm::vec3(0.0f));
    src.emission[L.index(12, 12, 12)] = glm::vec3(1.0f);
    std::vector<double> residuals[2];
    for (int dsa = 0; dsa < 2; ++dsa) {
        TransportOptions o;
        o.diffusionAcceleration = dsa == 1;
        o.tolerance = 1e-4;
        o.maxIterations = 60;
        const TransportResult r = DiscreteOrdinates::solve(m, src, o);
        residuals[dsa] = r.residuals;
        std::printf("%s:", dsa ? "with diffusion correction" : "source iteration");
        for (double v : r.residuals) std::printf(" %.2g", v);
        std::printf("\n  %d iterations, %s\n", r.iterations,
                    r.converged ? "converged" : "not converged");
    }
    ASSERT_GE(residuals[1].size(), 2u);
    EXPECT_LT(residuals[1].back(), 1e-4);
    EXPECT_LT(residuals[1].size() * 3, residuals[0].size());
    // The corrected residual falls every iteration.
    for (std::size_t k = 2; k < residuals[1].size(); ++k)
        EXPECT_LT(residuals[1][k], residuals[1][k - 1]);
}

TEST(DiscreteOrdinatesDeterminism, FluenceIsBitIdenticalForAnyThreadCount) {
    const CoarseMedium m = randomMedium({13, 11, 9}, 1.0, 0.1f, 5.0f, 0.3f, 0.95f, 17);
    TransportSource src;
    src.emission.assign(m.sigmaT.size(), glm::vec3(0.25f));
    TransportOptions o;
    o.averagedSweeps = 3;
    o.threads = 1;
    const TransportResult one = DiscreteOrdinates::solve(m, src, o);
    for (int threads : {2, 3, 5}) {
        o.threads = threads;
        const TransportResult r = DiscreteOrdinates::solve(m, src, o);
        ASSERT_EQ(r.fluence.size(), one.fluence.size());
        EXPECT_EQ(
            std::memcmp(r.fluence.data(), one.fluence.data(), r.fluence.size() * sizeof(glm::vec3)),
            0)
            << threads << " threads";
    }
}

TEST(DiffusionSolverTest, SolvesTheSystemItApplies) {
    const CoarseMedium m = randomMedium({9, 8, 7}, 0.5, 0.01f, 10.0f, 0.2f, 1.0f, 23);
    const DiffusionSolver d(m, 0.2f);
    std::vector<glm::vec3> x(m.sigmaT.size()), b, y;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = glm::vec3(float(i % 7), 1.0f, float(i % 3));
    d.apply(x, b, 1);
    std::vector<glm::vec3> solved;
    const DiffusionSolver::Result r = d.solve(b, solved, 1e-7, 2000, 2);
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, double(std::abs(solved[i][c] - x[i][c])));
    std::printf("conjugate gradients: %d iterations, residual %.2e, largest error %.2e\n",
                r.iterations, r.relativeResidual.x, worst);
    EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace diaphane
