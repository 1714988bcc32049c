#include "render/ProgressiveRefinement.h"

namespace diaphane::render {

RenderQuality ProgressiveRefinement::nextFrame(const Camera& camera, bool interacting,
                                               Clock::time_point now) {
    const bool moved = last_.has_value() && !(*last_ == camera);
    const bool first = !last_.has_value();
    last_ = camera;
    if (first && !interacting) return RenderQuality::Full;
    if (moved || interacting) {
        lastChange_ = now;
        pending_ = true;
        return RenderQuality::Preview;
    }
    if (pending_ && now - lastChange_ < settle_) return RenderQuality::Preview;
    pending_ = false;
    return RenderQuality::Full;
}

}  // namespace diaphane::render
