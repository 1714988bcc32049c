#pragma once
// Frame timing: medians of several frames after a warm-up, and ratios measured side by side
// (frames of two methods interleaved, so a change in machine load hits both alike).

#include <chrono>
#include <functional>
#include <vector>

#include "core/Camera.h"

namespace diaphane::bench {

struct Timing {
    std::vector<double> ms;
    double median() const;
    double min() const;
    double max() const;
};

/// Milliseconds since `start` on the steady clock.
double msSince(std::chrono::steady_clock::time_point start);

/// Times `frames` calls of frame(i); the caller has run the warm-up frame.
Timing timeFrames(int frames, const std::function<void(int)>& frame);

struct PairedTiming {
    Timing subject;
    Timing baseline;
    /// Median over the pairs of subject / baseline: each pair ran back to back.
    double ratio() const;
};

/// Alternates subject(i) and baseline(i) `frames` times (which goes first alternates too).
PairedTiming timeInterleaved(int frames, const std::function<void(int)>& subject,
                             const std::function<void(int)>& baseline);

/// The camera of timed frame i: small orbits around the benchmark camera (+1, -1, +2, -2, ...
/// degrees of azimuth), so timed frames are frames of a camera move.
Camera movedCamera(const Camera& camera, int frame);

}  // namespace diaphane::bench
