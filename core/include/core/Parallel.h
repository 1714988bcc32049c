#pragma once
// Work split over threads by index. Each index is computed by exactly one thread from inputs
// that do not depend on the schedule, so results are identical for any thread count.

#include <functional>

namespace diaphane {

/// Number of worker threads to use for a request (0 = hardware concurrency).
int resolveThreadCount(int requested);

/// Calls body(i) for i in [0, count) on up to `threads` threads (0 = all cores) and waits.
/// Rethrows the first exception a body threw.
void parallelFor(int count, int threads, const std::function<void(int)>& body);

}  // namespace diaphane
