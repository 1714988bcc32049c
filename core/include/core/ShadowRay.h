#pragma once
// Ray-marched transmittance through the classified volume, shared by the `shadow` method and the
// light volume.

#include <glm/glm.hpp>

#include "core/Classification.h"
#include "core/Light.h"
#include "core/VolumeSampler.h"

namespace diaphane {

/// Interval [t0, t1] of the ray o + t d (voxel coordinates; t in the units d is scaled by) inside
/// the volume box [-0.5, dims - 0.5]; false when the ray misses it.
bool clipRayToVolume(glm::dvec3 originVoxel, glm::dvec3 dirVoxel, glm::ivec3 dims, double& t0,
                     double& t1);

/// Transmittance from a world point toward a light, by the midpoint rule with steps of dsMm.
float shadowTransmittance(const VolumeSampler& sampler, const Classification& classification,
                          const glm::dmat4& voxelFromWorld, glm::dvec3 world, const Light& light,
                          double dsMm);

}  // namespace diaphane
