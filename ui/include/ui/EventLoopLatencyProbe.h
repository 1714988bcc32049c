#pragma once
// Measures how long the UI thread's event loop goes without serving a timer: a 2 ms timer fires
// whenever the loop is free, and the longest gap between two firings (less nothing: the 2 ms
// are counted in) is the longest stall the user could have felt (a dropped frame is 16 ms).

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace diaphane::ui {

class EventLoopLatencyProbe : public QObject {
    Q_OBJECT
public:
    explicit EventLoopLatencyProbe(QObject* parent = nullptr);

    void start();
    void stop();
    /// Longest gap between two timer firings since start(), milliseconds.
    double longestStallMs() const { return longestNs_ / 1e6; }
    /// Gaps longer than kStutterMs.
    int stutterCount() const { return stutters_; }
    static constexpr double kStutterMs = 50.0;

private:
    void tick();

    QTimer timer_;
    QElapsedTimer clock_;
    qint64 lastNs_ = 0;
    qint64 longestNs_ = 0;
    int stutters_ = 0;
};

}  // namespace diaphane::ui
