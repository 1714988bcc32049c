#pragma once

#include <cstdint>
#include <vector>

namespace diaphane {

/// Counts of scalar values in equal bins over [lower, upper]. NaN values are not counted.
struct Histogram {
    double lower = 0.0;
    double upper = 1.0;
    std::vector<std::uint64_t> counts;

    double binWidth() const { return counts.empty() ? 0.0 : (upper - lower) / counts.size(); }
    /// Number of values in [a, b] (bins that overlap the interval count whole).
    std::uint64_t countInRange(double a, double b) const;
};

}  // namespace diaphane
