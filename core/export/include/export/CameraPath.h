#pragma once
// Where the camera is at each moment of a movie: a turntable around the view's target, or a
// smooth path through keyframes. Keyframes interpolate the orbit parameters (target, distance,
// azimuth, elevation, field of view, orthographic height) with a cubic Hermite spline whose
// tangents are Catmull-Rom's (for uneven key times), so the path passes through every key with a
// continuous velocity; azimuth goes the shortest way between keys, distance and height are
// interpolated in log space so they stay positive, and elevation stays in [-90, 90].

#include <vector>

#include "core/Camera.h"
#include "export/CameraKey.h"

namespace diaphane::exporting {

class CameraPath {
public:
    /// One loop over durationSec: azimuth advances by azimuthSweepDeg (360: one full turn, the
    /// last frame one step short of the first, so the movie loops); elevation swings by
    /// +-elevationSwingDeg (up, back, down, back) when non-zero. Throws diaphane::Error for a
    /// duration that is not positive.
    static CameraPath turntable(const Camera& start, double durationSec,
                                double azimuthSweepDeg = 360.0, double elevationSwingDeg = 0.0);
    /// Through the keys, sorted by time; before the first key and after the last the path holds
    /// still. Throws diaphane::Error for no keys or two keys at the same time.
    static CameraPath keyframes(std::vector<CameraKey> keys);

    /// The camera at a time (seconds).
    Camera at(double timeSec) const;
    /// The length of the path in seconds: the turntable's loop, the last key's time.
    double durationSec() const { return duration_; }
    /// Whether the path is a loop (its end is its start): frame i of n is then at i/n of the
    /// duration, else at i/(n-1).
    bool loops() const { return loops_; }
    const std::vector<CameraKey>& keys() const { return keys_; }

private:
    CameraPath() = default;

    bool loops_ = false;
    double duration_ = 0.0;
    // Turntable.
    Camera start_;
    double azimuthSweep_ = 0.0;
    double elevationSwing_ = 0.0;
    // Keyframes, with azimuth unwrapped so neighbours differ by at most 180 degrees.
    std::vector<CameraKey> keys_;
};

}  // namespace diaphane::exporting
