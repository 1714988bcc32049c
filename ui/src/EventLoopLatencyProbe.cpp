#include "ui/EventLoopLatencyProbe.h"

#include <algorithm>

namespace diaphane::ui {

EventLoopLatencyProbe::EventLoopLatencyProbe(QObject* parent) : QObject(parent) {
    // 2 ms, not 0: a zero timer would spin the UI thread and steal a core from the renderer.
    timer_.setInterval(2);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &EventLoopLatencyProbe::tick);
}

void EventLoopLatencyProbe::start() {
    longestNs_ = 0;
    stutters_ = 0;
    clock_.start();
    lastNs_ = clock_.nsecsElapsed();
    timer_.start();
}

void EventLoopLatencyProbe::stop() {
    tick();
    timer_.stop();
}

void EventLoopLatencyProbe::tick() {
    const qint64 now = clock_.nsecsElapsed();
    const qint64 gap = now - lastNs_;
    longestNs_ = std::max(longestNs_, gap);
    if (gap > qint64(kStutterMs * 1e6)) ++stutters_;
    lastNs_ = now;
}

}  // namespace diaphane::ui
