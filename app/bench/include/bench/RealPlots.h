#pragma once
// The real plan's plots (ParetoPlot's writer), per image size:
//   growth-N.png         camera-move frame time and build time against the voxel count, log-log,
//                        one line per method (VTK: set-up and first frame, its build);
//   error-vs-time-N.png  per scene, RMSE against the camera-move frame beside RMSE against the
//                        light change and the material edit to the full-quality frame, so a
//                        method whose speed comes from a long build shows it.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/BenchReport.h"

namespace diaphane::bench {

class RealPlots {
public:
    /// Writes the PNGs into folder; returns their names (relative to folder).
    static std::vector<std::string> write(const std::filesystem::path& folder,
                                          const BenchReport& report);
};

}  // namespace diaphane::bench
