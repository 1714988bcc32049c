#pragma once

#include "core/Camera.h"

namespace diaphane::exporting {

/// A camera keyframe: the view to show at a time of the movie.
struct CameraKey {
    double timeSec = 0.0;  ///< seconds from the movie's start
    Camera camera;
};

}  // namespace diaphane::exporting
