#pragma once
// The first stage of the lighting on the GPU: core's sweepTransmittance (the uncollided
// transmittance T toward one light, without the first-collision source) computed by a compute
// program (transmittance_sweep.comp) into an R32F 3D texture of cells, the texture the ray
// caster's fluence.glsl samples, with no read-back. A directional light is one dispatch per
// slice along its major voxel axis, with an image barrier between slices; a point light one
// dispatch of shadow rays. The CPU sweep stays the reference (GpuTransmittanceTest).

#include <glm/glm.hpp>
#include <vector>

#include "core/Light.h"
#include "core/PreparedScene.h"
#include "render/GlBuffer.h"
#include "render/GlQuery.h"
#include "render/GlTexture.h"
#include "render/GpuClassification.h"
#include "render/GpuPrograms.h"
#include "render/GpuVolume.h"

namespace diaphane::render {

struct GpuSweepRequest {
    glm::dmat4 voxelFromWorld{1.0};
    Light light;
    int cellVoxels = 1;            ///< voxels per cell along each axis (>= 1)
    double referenceStepMm = 1.0;  ///< a point light's shadow-ray step
    int stepsPerHalfVoxel = 1;     ///< sweepTransmittance's optical-depth sampling
    bool labelMap = false;         ///< the volume is a label map (label.glsl)
};

/// The request for a light over a prepared scene (its geometry, reference step, label map).
GpuSweepRequest sweepRequest(const PreparedScene& prepared, const Light& light, int cellVoxels);

struct GpuSweepStats {
    int dispatches = 0;
    double gpuMilliseconds = 0.0;   ///< GL_TIME_ELAPSED of the whole sweep (timed sweeps only)
    double wallMilliseconds = 0.0;  ///< from the first dispatch to glFinish (timed sweeps only)
};

class GpuTransmittanceSweep {
public:
    /// An R32F texture of the cells of a volume of `volumeDims` at `cellVoxels`, filtered
    /// linearly (as GpuFluence's). Throws GpuError when it cannot be made.
    static GlTexture allocate(glm::ivec3 volumeDims, int cellVoxels);
    /// Sweeps into `target` (from allocate() for the same dims and cell size), reading the
    /// volume and classification given (bound here). With `timed` a timer query and the wall
    /// clock measure it, which waits for the sweep to finish (llvmpipe runs compute work when it
    /// is dispatched and its timer reads 0: the wall time is its measure); otherwise nothing
    /// waits. Throws GpuError
    /// for a target of the wrong size or a program that does not compile.
    GpuSweepStats sweep(GpuPrograms& programs, const GpuVolume& volume,
                        const GpuClassification& classification, const GpuSweepRequest& request,
                        const GlTexture& target, bool timed = false);
    /// The texture's cells, x fastest (tests and diagnostics only: a read-back).
    static std::vector<float> read(const GlTexture& texture);

private:
    GlBuffer lighting_;
    GlQuery timer_;
};

}  // namespace diaphane::render
