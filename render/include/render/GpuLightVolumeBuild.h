#pragma once
// What a GPU build of the light volume reads and reports (GpuLightVolume::build), apart from the
// GL classes, so the GpuRayCaster header stays free of OpenGL headers (Qt brings its own).

#include <glm/glm.hpp>

namespace diaphane::render {

/// What a GPU build of the light volume reads besides the bound volume and tables.
struct GpuLightVolumeInputs {
    glm::dmat4 voxelFromWorld{1.0};
    double referenceStepMm = 1.0;
    bool labelMap = false;
};

struct GpuLightVolumeBuildStats {
    double sweepMilliseconds = 0.0;     ///< the transmittance sweeps (timed builds only)
    double estimateMilliseconds = 0.0;  ///< the template estimate of every cell (timed only)
    glm::ivec3 cells{0};
};

}  // namespace diaphane::render
