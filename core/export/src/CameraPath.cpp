#include "export/CameraPath.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/Error.h"

namespace diaphane::exporting {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kChannels = 8;  // target xyz, log distance, azimuth, elevation, fov, log height

using Channels = std::array<double, kChannels>;

Channels channelsOf(const Camera& c) {
    return {c.target.x,   c.target.y,     c.target.z, std::log(c.distance),
            c.azimuthDeg, c.elevationDeg, c.fovYDeg,  std::log(c.orthoHeight)};
}

Camera cameraOf(const Channels& v, Projection projection) {
    Camera c;
    c.projection = projection;
    c.target = {v[0], v[1], v[2]};
    c.distance = std::exp(v[3]);
    c.azimuthDeg = std::fmod(v[4], 360.0);
    c.elevationDeg = std::clamp(v[5], -90.0, 90.0);
    c.fovYDeg = std::clamp(v[6], 1e-3, 179.0);
    c.orthoHeight = std::exp(v[7]);
    return c;
}

// The difference b - a of two angles, in (-180, 180].
double angleStep(double a, double b) {
    double d = std::fmod(b - a, 360.0);
    if (d > 180.0) d -= 360.0;
    if (d <= -180.0) d += 360.0;
    return d;
}

}  // namespace

CameraPath CameraPath::turntable(const Camera& start, double durationSec, double azimuthSweepDeg,
                                 double elevationSwingDeg) {
    if (!(durationSec > 0.0) || !std::isfinite(durationSec)) {
        throw Error("turntable", "the duration must be positive");
    }
    CameraPath p;
    p.loops_ = true;
    p.duration_ = durationSec;
    p.start_ = start;
    p.azimuthSweep_ = azimuthSweepDeg;
    p.elevationSwing_ = elevationSwingDeg;
    return p;
}

CameraPath CameraPath::keyframes(std::vector<CameraKey> keys) {
    if (keys.empty()) throw Error("camera path", "no keyframes");
    std::stable_sort(keys.begin(), keys.end(),
                     [](const CameraKey& a, const CameraKey& b) { return a.timeSec < b.timeSec; });
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!std::isfinite(keys[i].timeSec) || keys[i].timeSec < 0.0) {
            throw Error("camera path", "a keyframe time is negative or not a number");
        }
        if (i > 0 && !(keys[i].timeSec > keys[i - 1].timeSec)) {
            throw Error("camera path", "two keyframes at the same time");
        }
        if (!(keys[i].camera.distance > 0.0) || !(keys[i].camera.orthoHeight > 0.0)) {
            throw Error("camera path", "a keyframe's distance or height is not positive");
        }
    }
    // Unwrap: each key's azimuth is its predecessor's plus the shortest step to it.
    for (std::size_t i = 1; i < keys.size(); ++i) {
        keys[i].camera.azimuthDeg =
            keys[i - 1].camera.azimuthDeg +
            angleStep(keys[i - 1].camera.azimuthDeg, keys[i].camera.azimuthDeg);
    }
    CameraPath p;
    p.loops_ = false;
    p.duration_ = keys.back().timeSec;
    p.keys_ = std::move(keys);
    return p;
}

Camera CameraPath::at(double t) const {
    if (loops_) {
        const double u = t / duration_;
        Camera c = start_;
        c.azimuthDeg = std::fmod(start_.azimuthDeg + azimuthSweep_ * u, 360.0);
        c.elevationDeg = std::clamp(start_.elevationDeg + elevationSwing_ * std::sin(2.0 * kPi * u),
                                    -90.0, 90.0);
        return c;
    }
    const std::size_t n = keys_.size();
    if (n == 1 || t <= keys_.front().timeSec) return keys_.front().camera;
    if (t >= keys_.back().timeSec) {
        Camera c = keys_.back().camera;
        c.azimuthDeg = std::fmod(c.azimuthDeg, 360.0);
        return c;
    }
    std::size_t i = 0;
    while (i + 2 < n && t >= keys_[i + 1].timeSec) ++i;
    const double t0 = keys_[i].timeSec, t1 = keys_[i + 1].timeSec, h = t1 - t0;
    const Channels p0 = channelsOf(keys_[i].camera), p1 = channelsOf(keys_[i + 1].camera);
    // Catmull-Rom tangents for uneven times: the slope across the neighbours; one-sided at the
    // ends of the path.
    Channels m0{}, m1{};
    for (int c = 0; c < kChannels; ++c) {
        const double slope = (p1[c] - p0[c]) / h;
        if (i > 0) {
            const Channels pm = channelsOf(keys_[i - 1].camera);
            m0[c] = (p1[c] - pm[c]) / (t1 - keys_[i - 1].timeSec);
        } else {
            m0[c] = slope;
        }
        if (i + 2 < n) {
            const Channels pp = channelsOf(keys_[i + 2].camera);
            m1[c] = (pp[c] - p0[c]) / (keys_[i + 2].timeSec - t0);
        } else {
            m1[c] = slope;
        }
    }
    const double s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
                 h11 = s3 - s2;
    Channels v{};
    for (int c = 0; c < kChannels; ++c) {
        v[c] = h00 * p0[c] + h10 * h * m0[c] + h01 * p1[c] + h11 * h * m1[c];
    }
    return cameraOf(v, keys_[i].camera.projection);
}

}  // namespace diaphane::exporting
