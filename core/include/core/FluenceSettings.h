#pragma once
// What the renderers' `fluence` method asks of the solved light (core/FluenceSolver,
// docs/LIGHT_TRANSPORT.md): overrides of the plan's rule for the fine level, and how coarse the
// first solution after a light or material edit is. Plain values, compared by PreparedScene to
// decide whether the fluence it holds still serves these settings.

namespace diaphane {

struct FluenceSettings {
    /// > 0: cells of this size (mm) instead of the plan's rule.
    double cellMm = 0.0;
    /// > 0: at most this many cells in the fine grid instead of the rule's budget.
    int maxCells = 0;
    /// Sweeps with fresh directions averaged after convergence (FluenceOptions::averagedSweeps).
    int averagedSweeps = 8;
    /// The first solution after an edit: at most this many cells across the largest extent,
    /// this many iterations, no averaged sweeps, no first-flight scaling (0: no coarse level).
    int coarseCellsAcross = 24;
    int coarseIterations = 3;
    /// FluencePlan::surfaceGainFor on cells thicker than a mean free path (off: the cell mean, as
    /// before; the probe's `sgain=0` compares the two).
    bool surfaceGain = true;
    bool operator==(const FluenceSettings&) const = default;
};

}  // namespace diaphane
