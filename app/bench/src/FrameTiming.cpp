#include "bench/FrameTiming.h"

#include <algorithm>
#include <cmath>

namespace diaphane::bench {
namespace {

double medianOf(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

double Timing::median() const { return medianOf(ms); }
double Timing::min() const {
    return ms.empty() ? std::nan("") : *std::min_element(ms.begin(), ms.end());
}
double Timing::max() const {
    return ms.empty() ? std::nan("") : *std::max_element(ms.begin(), ms.end());
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

Timing timeFrames(int frames, const std::function<void(int)>& frame) {
    Timing t;
    for (int i = 0; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        frame(i);
        t.ms.push_back(msSince(start));
    }
    return t;
}

double PairedTiming::ratio() const {
    std::vector<double> r;
    for (std::size_t i = 0; i < subject.ms.size() && i < baseline.ms.size(); ++i) {
        if (baseline.ms[i] > 0.0) r.push_back(subject.ms[i] / baseline.ms[i]);
    }
    return medianOf(r);
}

PairedTiming timeInterleaved(int frames, const std::function<void(int)>& subject,
                             const std::function<void(int)>& baseline) {
    PairedTiming p;
    auto once = [](const std::function<void(int)>& f, int i) {
        const auto start = std::chrono::steady_clock::now();
        f(i);
        return msSince(start);
    };
    for (int i = 0; i < frames; ++i) {
        if (i % 2 == 0) {
            p.subject.ms.push_back(once(subject, i));
            p.baseline.ms.push_back(once(baseline, i));
        } else {
            p.baseline.ms.push_back(once(baseline, i));
            p.subject.ms.push_back(once(subject, i));
        }
    }
    return p;
}

Camera movedCamera(const Camera& camera, int frame) {
    Camera c = camera;
    const double step = 1.0 + double(frame / 2);
    c.orbit(frame % 2 == 0 ? step : -step, 0.0);
    return c;
}

}  // namespace diaphane::bench
