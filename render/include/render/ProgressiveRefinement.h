#pragma once
// Progressive refinement: cheap preview frames while the view changes (GpuRayCaster renders
// them at a fraction of the resolution with a longer step), one full-quality frame once the
// view has been still for settleTime. No GL: the GUI asks it what to render and keeps a timer
// running while refinementPending().

#include <chrono>
#include <optional>

#include "core/Camera.h"

namespace diaphane::render {

enum class RenderQuality { Preview, Full };

class ProgressiveRefinement {
public:
    using Clock = std::chrono::steady_clock;

    explicit ProgressiveRefinement(Clock::duration settleTime = std::chrono::milliseconds(150))
        : settle_(settleTime) {}

    /// The quality of the next frame, showing `camera` at `now`. interacting: the user is
    /// dragging (a preview even when this frame's camera did not move).
    RenderQuality nextFrame(const Camera& camera, bool interacting, Clock::time_point now);
    RenderQuality nextFrame(const Camera& camera, bool interacting) {
        return nextFrame(camera, interacting, Clock::now());
    }
    /// A preview is on screen and a full frame is owed.
    bool refinementPending() const { return pending_; }
    /// When the owed full frame is due (for the GUI's timer).
    Clock::time_point refinementDue() const { return lastChange_ + settle_; }

private:
    Clock::duration settle_;
    std::optional<Camera> last_;
    Clock::time_point lastChange_{};
    bool pending_ = false;
};

}  // namespace diaphane::render
