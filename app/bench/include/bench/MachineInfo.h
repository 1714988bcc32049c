#pragma once
// The machine a benchmark ran on, for results.md: CPU model and cores, load, date, compiler.

#include <string>

namespace diaphane::bench {

struct MachineInfo {
    std::string cpuModel;  ///< /proc/cpuinfo "model name" (lscpu's "Model name")
    int cores = 0;         ///< hardware threads the process may use
    std::string os;        ///< uname sysname, release, machine
    std::string compiler;
    double memoryGiB = 0.0;

    static MachineInfo detect();
};

/// The 1-minute load average from /proc/loadavg (NaN where unavailable).
double loadAverage1();
/// "2026-12-14 03:14 UTC".
std::string utcNow();

}  // namespace diaphane::bench
