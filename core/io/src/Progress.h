#pragma once
// Thread-safe progress reporting with cancellation for one load.

#include <atomic>
#include <mutex>
#include <string>

#include "io/LoadRequest.h"

namespace diaphane::io {

class Progress {
public:
    /// subject names the load in the LoadCancelled it throws.
    Progress(ProgressCallback callback, std::string subject);

    /// Starts a stage that takes `share` of the whole (0..1) and has `steps` steps.
    void beginStage(const std::string& stage, double share, std::size_t steps);
    /// One step of the current stage done; throws LoadCancelled when the callback says stop
    /// (or already said so on another thread).
    void step();
    /// Throws LoadCancelled if cancelled; cheap, for inner loops.
    void check() const;
    /// The load finished: reports 1.0.
    void done();

private:
    void report(double fraction);

    ProgressCallback callback_;
    std::string subject_;
    std::mutex mutex_;
    std::atomic<bool> cancelled_{false};
    std::string stage_;
    double base_ = 0.0;
    double share_ = 0.0;
    std::size_t steps_ = 1;
    std::size_t done_ = 0;
    double lastReported_ = -1.0;
};

}  // namespace diaphane::io
