#pragma once
// What the collided-fluence solve needs for a scene (METHOD.md §10, §11): the rule that turns the
// lit medium's optics into a grid, a direction count and an iteration budget, and the one-line
// account of what it chose.
//
// The collided fluence varies over a diffusion length L_d = 1 / sqrt(3 sigma_a sigma_t) inside a
// medium, over a mean free path 1 / sigma_t near its surfaces, and across thin parts over their
// thickness. The rule measures the first two where the light first collides (sigma_t and albedo
// averaged with weight sigma_s phi_0) and the third as the medium's mean chord 4 V / A, and takes
// cells of min(L_d / cellsPerDiffusionLength, meanFreePathsPerCell / sigma_t, chord /
// cellsPerChord), never finer than the voxels, never coarser than minCellsAcross over the lit
// extent, within the cell budget. An
// optically thin scene (sigma_t x extent < 1) gets the coarsest grid: its collided light is weak
// and smooth. A scene whose albedo stays below skipAlbedo everywhere gets no collided solve at
// all: its multiple scattering is below a few percent of the single scattering.

#include <cstddef>
#include <glm/glm.hpp>
#include <string>

#include "core/CellLayout.h"

namespace diaphane {

/// The lit medium, as the rule sees it; every mean is weighted by the first-collision source.
struct SceneOptics {
    glm::ivec3 volumeDims{0};
    glm::dvec3 spacingMm{1.0};
    double sourcePower = 0.0;  ///< sum of sigma_s phi_0 over the samples (0: nothing lit)
    double sigmaT = 0.0;       ///< per mm
    glm::dvec3 albedo{0.0};    ///< per channel
    float maxAlbedo = 0.0f;    ///< largest single-scattering albedo of any sample, any channel
    double litExtentMm = 0.0;  ///< largest extent of the box around the lit medium
    /// Mean chord of the medium, 4 V / A (Cauchy): twice the thickness of a sheet, the
    /// diameter of a cylinder; 0 when unknown.
    double meanChordMm = 0.0;
};

struct FluenceRule {
    double cellMm = 0.0;      ///< > 0: this cell size instead of the rule's
    int basePerOctant = 0;    ///< > 0: 24 x this directions instead of the rule's
    int maxIterations = 0;    ///< > 0: instead of the rule's
    double tolerance = 1e-3;  ///< relative change of the fluence per iteration
    double cellsPerDiffusionLength = 2.0;
    double meanFreePathsPerCell = 1.0;
    double cellsPerChord = 8.0;
    int minCellsAcross = 8;
    /// 64^3: the 2 s build of a 256^3 volume on two cores. With the surface gain, cells of two
    /// voxels (3.6 mfp) on the benchmark's heads cost RMSE 0.034 -> 0.040 against 96^3, a tenth
    /// of the build time.
    std::size_t maxCells = std::size_t(64) * 64 * 64;
    float skipAlbedo = 0.02f;
    bool surfaceGain =
        true;  ///< FluencePlan::surfaceGainFor on cells thicker than a mean free path
};

struct FluencePlan {
    bool collided = false;  ///< false: S = T alone (see reason)
    CellLayout layout;
    int basePerOctant = 0;
    int maxIterations = 0;
    double tolerance = 0.0;
    double meanFreePathMm = 0.0;
    double diffusionLengthMm = 0.0;
    double opticalSize = 0.0;  ///< sigma_t x lit extent
    glm::dvec3 albedo{0.0};
    /// Per channel, what multiplies the solved S_c of every cell: the collided fluence a camera
    /// sees within a mean free path of a lit surface over the mean of a cell as thick as these
    /// (1 for cells up to a mean free path; see surfaceGainFor()).
    glm::dvec3 surfaceGain{1.0};
    std::string reason;  ///< why these numbers

    int directions() const { return 24 * basePerOctant; }
    /// One line: "collided: 48x48x48 cells of 4.7 mm, 48 directions, <= 30 iterations (...)".
    std::string describe() const;

    static FluencePlan choose(const SceneOptics& optics, const FluenceRule& rule);

    /// A cell many mean free paths thick at a lit surface holds the mean of a collided fluence
    /// that peaks within a mean free path or two of the surface and falls off over L_d inside;
    /// every sample of the camera's first mean free path reads that mean, too dark. By the
    /// diffusion solution of a half-space under normal incidence (exponential first-collision
    /// source, Marshak boundary), phi_c(z) ~ e^-(sigma_t z) - beta e^-(kappa z), kappa =
    /// sqrt(3 sigma_a sigma_t), beta = (5/3) / (1 + 2 kappa / (3 sigma_t)): the gain is the ratio
    /// of phi_c weighted by what the camera sees, sigma_t e^-(sigma_t z), to its mean over a
    /// cell of h mm, relative to the same ratio for a cell one mean free path thick (which the
    /// renderer's interpolation between cell centres resolves), and never below 1.
    static double surfaceGainFor(double sigmaT, double albedo, double cellMm);
};

}  // namespace diaphane
