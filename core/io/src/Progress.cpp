#include "Progress.h"

#include <algorithm>

#include "io/LoadCancelled.h"

namespace diaphane::io {

Progress::Progress(ProgressCallback callback, std::string subject)
    : callback_(std::move(callback)), subject_(std::move(subject)) {}

void Progress::beginStage(const std::string& stage, double share, std::size_t steps) {
    std::lock_guard<std::mutex> lock(mutex_);
    base_ = std::min(1.0, base_ + share_);
    share_ = share;
    steps_ = std::max<std::size_t>(steps, 1);
    done_ = 0;
    stage_ = stage;
    report(base_);
}

void Progress::step() {
    check();
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = std::min(done_ + 1, steps_);
    report(base_ + share_ * double(done_) / double(steps_));
}

void Progress::check() const {
    if (cancelled_.load(std::memory_order_relaxed)) throw LoadCancelled(subject_);
}

void Progress::done() {
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = "done";
    lastReported_ = -1.0;
    report(1.0);
}

void Progress::report(double fraction) {
    // Called with mutex_ held, so the callback is never entered concurrently.
    if (!callback_ || cancelled_) return;
    fraction = std::clamp(fraction, 0.0, 1.0);
    if (fraction < 1.0 && fraction - lastReported_ < 0.002 && done_ != 0 && done_ != steps_) {
        return;  // not worth a call
    }
    lastReported_ = fraction;
    if (!callback_(fraction, stage_)) {
        cancelled_ = true;
        throw LoadCancelled(subject_);
    }
}

}  // namespace diaphane::io
