#pragma once
// results.md: the run's tables, the reference noise, the goals with their measured values, and
// notes on what was skipped and why.

#include <string>
#include <vector>

#include "bench/BenchReport.h"

namespace diaphane::bench {

/// A goal of DEVELOPERS' list, judged from one run's numbers.
struct GoalResult {
    std::string goal;
    std::string scene;
    std::string measured;
    bool met = false;
    bool measurable = true;
    /// Replaces met / missed for rows that compare with the paper instead of judging a goal.
    std::string verdict;
};

class ReportWriter {
public:
    /// Writes the Markdown; throws diaphane::Error naming the file on failure.
    static void write(const std::string& path, const BenchReport& report);
    /// A Markdown table; empty cells are written as "-".
    static std::string markdownTable(const std::vector<std::string>& header,
                                     const std::vector<std::vector<std::string>>& rows);
    /// "512 B", "3.2 KiB", "18.5 MiB" (empty for NaN).
    static std::string bytesText(double bytes);
    /// The run's lines every results.md starts with: command, date, machine, threads, load, GPU
    /// and VTK rows.
    static std::string runHeader(const BenchReport& report);
    /// The goals, judged (also for the CLI's summary).
    static std::vector<GoalResult> goals(const BenchReport& report);
};

}  // namespace diaphane::bench
