#pragma once
// The CPU renderer behind the viewport: CpuRayCaster on a worker thread. The UI thread only
// posts requests (copies, microseconds) and receives finished frames as a queued signal, so it
// never waits on template generation or rendering. Requests coalesce: while a frame renders,
// newer requests replace each other and only the latest is rendered next. A classification
// change rebuilds the lookup table and regenerates only the changed materials' templates
// (CpuRayCaster::setClassification), on the worker. Method pathtrace runs the Monte Carlo
// reference (PathTracer) progressively: passes of a few samples per pixel, each shown, until
// kPathTraceSamples or a newer request.

#include <QObject>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "ui/RenderRequest.h"
#include "ui/RenderedFrame.h"

namespace diaphane::ui {

class CpuRenderService : public QObject {
    Q_OBJECT
public:
    /// Samples per pixel a progressive path-traced image converges to.
    static constexpr int kPathTraceSamples = 256;

    explicit CpuRenderService(QObject* parent = nullptr);
    ~CpuRenderService() override;

    /// Queues a frame, replacing any request not yet started.
    void request(RenderRequest request);
    /// Whether a request is queued or rendering.
    bool busy() const;

signals:
    void frameReady(const diaphane::ui::RenderedFrame& frame);

private:
    void run();

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<RenderRequest> pending_;
    bool working_ = false;
    bool stop_ = false;
    std::thread thread_;
};

}  // namespace diaphane::ui
