#include "core/Histogram.h"

#include <algorithm>
#include <cmath>

namespace diaphane {

std::uint64_t Histogram::countInRange(double a, double b) const {
    if (counts.empty() || b < a) return 0;
    const double w = binWidth();
    if (w <= 0.0) return (a <= lower && lower <= b) ? counts[0] : 0;
    const int n = int(counts.size());
    int first = int(std::floor((a - lower) / w));
    int last = int(std::floor((b - lower) / w));
    first = std::clamp(first, 0, n - 1);
    last = std::clamp(last, 0, n - 1);
    if (b < lower || a > upper) return 0;
    std::uint64_t sum = 0;
    for (int i = first; i <= last; ++i) sum += counts[i];
    return sum;
}

}  // namespace diaphane
