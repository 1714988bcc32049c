#pragma once
// What CpuRayCaster reads to render one frame of a streamed volume (StreamedVolume::frame): the
// bricks resident now behind a BrickedSampler, the level-0 brick grid for empty-space skipping,
// the classification and lighting, the level-0 geometry, and what was chosen.

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/BlockGrid.h"
#include "core/BrickedSampler.h"
#include "core/Classification.h"
#include "core/Light.h"

namespace diaphane {

struct StreamedFrame {
    BrickedSampler sampler;
    /// Level-0 bricks: their stored ranges (with their neighbours') and visibility.
    BlockGrid blocks;
    std::vector<std::uint8_t> blockVisibility;
    std::shared_ptr<const Classification> classification;
    Lighting lighting;
    glm::dmat4 voxelFromWorld{1.0};
    glm::dmat3 worldFromVoxelLinear{1.0};
    double referenceStepMm = 1.0;

    /// Every visible level-0 brick in view is shown at the level it was planned at.
    bool complete = false;
    int bricksInView = 0;     ///< visible level-0 bricks in view
    int bricksWaiting = 0;    ///< of those, shown coarser than planned (their brick is loading)
    int bricksRequested = 0;  ///< bricks this frame asked the cache for (resident or not)
    /// Per level: visible level-0 bricks in view shown at it, and planned at it.
    std::vector<int> shownAt, plannedAt;
};

}  // namespace diaphane
