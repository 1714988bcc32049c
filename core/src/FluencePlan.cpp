#include "core/FluencePlan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace diaphane {
namespace {

constexpr int kDefaultIterations = 30;
// Cells this many mean free paths thick or more are diffusive: 24 directions carry their
// smooth angular flux. Thinner ones get kBasePerOctant x 24; the averaged sweeps with fresh
// directions (FluenceOptions::averagedSweeps) do the rest against ray effects.
constexpr double kDiffusiveCellOpticalThickness = 4.0;
constexpr int kBasePerOctant = 1;

}  // namespace

FluencePlan FluencePlan::choose(const SceneOptics& o, const FluenceRule& rule) {
    FluencePlan p;
    p.tolerance = rule.tolerance;
    p.albedo = o.albedo;
    const glm::dvec3 volumeMm = glm::dvec3(o.volumeDims) * o.spacingMm;
    const double extent =
        o.litExtentMm > 0.0 ? o.litExtentMm : std::max({volumeMm.x, volumeMm.y, volumeMm.z});
    if (!(o.sourcePower > 0.0) || !(o.sigmaT > 0.0)) {
        p.reason = "no light reaches the medium";
        return p;
    }
    if (o.maxAlbedo < rule.skipAlbedo) {
        char text[128];
        std::snprintf(text, sizeof text, "albedo %.3g < %.3g everywhere: single scattering only",
                      double(o.maxAlbedo), double(rule.skipAlbedo));
        p.reason = text;
        return p;
    }
    p.collided = true;
    const double sigma = o.sigmaT;
    const double rho = std::clamp((o.albedo.x + o.albedo.y + o.albedo.z) / 3.0, 0.0, 1.0);
    const double sa = sigma * (1.0 - rho);
    p.meanFreePathMm = 1.0 / sigma;
    p.diffusionLengthMm =
        sa > 0.0 ? 1.0 / std::sqrt(3.0 * sa * sigma) : std::numeric_limits<double>::infinity();
    p.opticalSize = sigma * extent;
    double h;
    if (rule.cellMm > 0.0) {
        h = rule.cellMm;
        p.reason = "cell size as asked";
    } else if (p.opticalSize < 1.0) {
        h = extent / rule.minCellsAcross;
        p.reason = "optically thin: coarsest grid";
    } else {
        const double hd = p.diffusionLengthMm / rule.cellsPerDiffusionLength;
        const double hl = rule.meanFreePathsPerCell * p.meanFreePathMm;
        const double hc = o.meanChordMm > 0.0 ? o.meanChordMm / rule.cellsPerChord
                                              : std::numeric_limits<double>::infinity();
        h = std::min({hd, hl, hc});
        char why[96];
        if (h == hd) {
            std::snprintf(why, sizeof why, "cells of L_d / %g", rule.cellsPerDiffusionLength);
        } else if (h == hl) {
            std::snprintf(why, sizeof why, "cells of %g mean free path", rule.meanFreePathsPerCell);
        } else {
            std::snprintf(why, sizeof why, "cells of the mean chord (%.3g mm) / %g", o.meanChordMm,
                          rule.cellsPerChord);
        }
        p.reason = why;
        if (h > extent / rule.minCellsAcross) {
            h = extent / rule.minCellsAcross;
            p.reason = "at least " + std::to_string(rule.minCellsAcross) + " cells across";
        }
    }
    const double minSpacing = std::min({o.spacingMm.x, o.spacingMm.y, o.spacingMm.z});
    if (h < minSpacing) {
        h = minSpacing;
        p.reason += ", capped at the voxel size";
    }
    glm::ivec3 f;
    // Never coarser than asked: a cell a little finer costs less than one a little too coarse.
    for (int a = 0; a < 3; ++a) f[a] = std::max(1, int(std::floor(h / o.spacingMm[a] + 1e-6)));
    bool budget = false;
    while (CellLayout::make(o.volumeDims, o.spacingMm, f).cellCount() > rule.maxCells) {
        for (int a = 0; a < 3; ++a) f[a] = std::max(f[a] + 1, int(std::ceil(f[a] * 1.1)));
        budget = true;
    }
    if (budget) p.reason += ", coarsened to the cell budget";
    p.layout = CellLayout::make(o.volumeDims, o.spacingMm, f);
    const double cellOptical =
        sigma * std::min({p.layout.cellMm.x, p.layout.cellMm.y, p.layout.cellMm.z});
    p.basePerOctant = rule.basePerOctant > 0
                          ? rule.basePerOctant
                          : (cellOptical >= kDiffusiveCellOpticalThickness ? 1 : kBasePerOctant);
    p.maxIterations = rule.maxIterations > 0 ? rule.maxIterations : kDefaultIterations;
    if (rule.surfaceGain) {
        const double hMin = std::min({p.layout.cellMm.x, p.layout.cellMm.y, p.layout.cellMm.z});
        for (int c = 0; c < 3; ++c) p.surfaceGain[c] = surfaceGainFor(sigma, o.albedo[c], hMin);
    }
    return p;
}

double FluencePlan::surfaceGainFor(double sigmaT, double albedo, double cellMm) {
    if (!(sigmaT > 0.0) || !(cellMm * sigmaT > 1.0)) return 1.0;
    const double rho = std::clamp(albedo, 0.0, 0.999);
    double kappa = std::sqrt(3.0 * sigmaT * sigmaT * (1.0 - rho));
    // At kappa = sigma_t (albedo 2/3) both terms coincide and the ratio is 0/0; the limit is
    // continuous, so step beside it.
    if (std::abs(kappa - sigmaT) < 1e-3 * sigmaT) kappa = sigmaT * (1.0 + 1e-3);
    const double beta = (5.0 / 3.0) / (1.0 + 2.0 * kappa / (3.0 * sigmaT));
    const double seen = 0.5 - beta * sigmaT / (sigmaT + kappa);
    auto mean = [&](double h) {
        return (-std::expm1(-sigmaT * h) / sigmaT - beta * -std::expm1(-kappa * h) / kappa) / h;
    };
    const double here = seen / mean(cellMm), resolved = seen / mean(1.0 / sigmaT);
    const double gain = here / resolved;
    return std::isfinite(gain) ? std::clamp(gain, 1.0, 4.0) : 1.0;
}

std::string FluencePlan::describe() const {
    char text[400];
    if (!collided) {
        std::snprintf(text, sizeof text, "no collided fluence (%s)", reason.c_str());
        return text;
    }
    const glm::ivec3 d = layout.dims;
    std::snprintf(text, sizeof text,
                  "collided fluence: %dx%dx%d cells of %.3g mm, %d directions, <= %d iterations "
                  "(mfp %.3g mm, L_d %.3g mm, albedo %.2f/%.2f/%.2f, optical size %.3g; %s; "
                  "surface gain %.2f/%.2f/%.2f)",
                  d.x, d.y, d.z, layout.cellMm.x, directions(), maxIterations, meanFreePathMm,
                  diffusionLengthMm, albedo.x, albedo.y, albedo.z, opticalSize, reason.c_str(),
                  surfaceGain.x, surfaceGain.y, surfaceGain.z);

    return text;
}

}  // namespace diaphane
