#pragma once
// The viewport's worker thread: it owns the PreparedScene, brings it up to date for each
// request (templates, classification, the light volume coarse level first) and, for the CPU
// backend, renders the frame with CpuRayCaster or the path tracer; the UI thread only posts
// requests (copies, microseconds) and receives finished frames, or for the GPU backend the
// news that the prepared scene is ready to upload, as queued signals. So no thread but this one
// ever generates templates or evaluates light-volume cells.
//
// Requests coalesce: while one runs, newer ones replace each other and only the latest runs
// next; a request that changes the light or the materials cancels the light-volume work of the
// one in progress. After a coarse first frame (templates-cached) and between path-tracing
// passes the worker refines the same request until it is complete or a newer one arrives.
//
// GPU uploads: the UI thread reads the prepared scene between lockForUpload() and
// unlockAfterUpload(); the worker holds that lock whenever it prepares, and after announcing a
// prepared scene waits briefly for the upload before it refines further.

#include <QObject>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "ui/RenderRequest.h"
#include "ui/RenderedFrame.h"

namespace diaphane {
class PreparedScene;
}

namespace diaphane::ui {

class RenderWorker : public QObject {
    Q_OBJECT
public:
    /// Samples per pixel a progressive path-traced image converges to.
    static constexpr int kPathTraceSamples = 256;

    explicit RenderWorker(QObject* parent = nullptr);
    ~RenderWorker() override;

    /// Queues a request, replacing any request not yet started.
    void request(RenderRequest request);
    /// Whether a request is queued or in progress (refinement included).
    bool busy() const;
    /// The user's Cancel: abandons the light-volume or fluence work of the request in progress,
    /// its refinement and any request queued behind it (what was shown last stays; a coarse
    /// level already built is kept). The worker then emits cancelled(); a later request starts
    /// the work again.
    void cancelWork();

    /// The prepared scene, for a GPU upload on the calling thread, or null when the worker is
    /// preparing right now (try again at the next preparedReady). Pair with unlockAfterUpload().
    const PreparedScene* lockForUpload();
    /// Ends lockForUpload(); `preparedStep` (RenderedFrame::preparedStep) is the step that was
    /// uploaded, so the worker may go on refining.
    void unlockAfterUpload(quint64 preparedStep);

signals:
    /// A CPU frame (also for failures: frame.error).
    void frameReady(const diaphane::ui::RenderedFrame& frame);
    /// A prepare-only request (GPU backend) is prepared; frame carries no image, but the
    /// classification and template work, `refining` (a coarse level: more will follow) and
    /// `error`.
    void preparedReady(const diaphane::ui::RenderedFrame& frame);
    /// Light-volume progress of the request in work, 0 to 1.
    void progress(quint64 requestId, double fraction);
    /// cancelWork() stopped the work of this request before it finished.
    void cancelled(quint64 requestId);

private:
    void run();
    /// Prepares and, unless prepare-only, renders one step of `req`; sets *more when the request
    /// needs further steps (a coarse light volume shown, path-tracing passes to come). Nothing
    /// when a newer request cancelled the step.
    std::optional<RenderedFrame> step(const RenderRequest& req, bool continuing, bool* more);

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<RenderRequest> pending_;
    std::optional<RenderRequest> inWork_;  ///< what the worker is doing (for cancellation)
    bool working_ = false;
    bool stop_ = false;
    quint64 uploadedStep_ = 0;
    quint64 steps_ = 0;  ///< preparation steps so far (the worker thread's)
    std::atomic<bool> cancel_{false};
    bool userCancel_ = false;  ///< cancel_ was set by cancelWork() (under mutex_)

    std::mutex sceneMutex_;  ///< held while the prepared scene changes
    struct State;
    std::unique_ptr<State> state_;  ///< the worker thread's renderers (touched only there)
    std::thread thread_;
};

}  // namespace diaphane::ui
