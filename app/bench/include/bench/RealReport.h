#pragma once
// results.md of the real plan (--real): how it was measured, the load against DCMTK's decode,
// one table per scene and image size with every cost a user feels, the ratios to VTK's mappers
// and the goals judged from them, the plots.

#include <string>
#include <vector>

#include "bench/BenchReport.h"
#include "bench/ReportWriter.h"

namespace diaphane::bench {

class RealReport {
public:
    /// Writes the Markdown; throws diaphane::Error naming the file on failure.
    static void write(const std::string& path, const BenchReport& report,
                      const std::vector<std::string>& plots);
    /// Issue 16's goals, judged: load >= 80 % of DCMTK's decode throughput; unlit and phong
    /// camera-move frames no slower than VTK's CPU mapper with the same shading.
    static std::vector<GoalResult> goals(const BenchReport& report);
};

}  // namespace diaphane::bench
