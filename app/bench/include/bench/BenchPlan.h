#pragma once
// The sizes and counts a benchmark mode runs with, so results.md can state them.

#include <string>
#include <vector>

#include "bench/BenchOptions.h"

namespace diaphane::bench {

struct BenchPlan {
    std::string modeName;
    int imageSize = 128;    ///< width = height of the scene images
    int phantomSize = 128;  ///< voxels along the phantoms' largest axis (and the CT's cap)
    int frames = 5;         ///< timed frames per row, after one warm-up frame
    /// Reference: passes of referencePassSpp until the RMS standard error is below
    /// referenceTargetNoise or referenceMaxSpp samples were taken.
    int referencePassSpp = 32;
    int referenceMaxSpp = 2048;
    double referenceTargetNoise = 0.002;
    /// The one-factor template sweep and the full-resolution light volume run on the first
    /// scene only, unless these are set.
    bool sweepEveryScene = false;
    bool fullLightVolumeEveryScene = false;
    bool colorScenes = true;
    bool ctScene = true;
    std::vector<int> scalingVolumeSizes;  ///< head phantom sizes, at imageSize
    std::vector<int> scalingImageSizes;   ///< at phantomSize
    int scalingCachedDownsample = 2;      ///< light-volume resolution of the scaling rows
    int regenerationRuns = 41;            ///< template regeneration timings (median)
    // The real plan (--real).
    std::vector<int> realImageSizes;       ///< width = height of the images
    int realReferenceSize = 128;           ///< the reference's width = height (reduced)
    int realResample = 512;                ///< each scene also resampled to n^3 (0: not)
    std::vector<std::string> realMethods;  ///< our methods, by name
    int loadRuns = 3;                      ///< loads (ours and DCMTK's, alternated) per scene

    static BenchPlan forMode(BenchMode mode);
    /// The mode's plan with the options' overrides applied.
    static BenchPlan forOptions(const BenchOptions& options);
};

}  // namespace diaphane::bench
