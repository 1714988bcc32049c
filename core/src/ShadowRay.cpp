#include "core/ShadowRay.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/LabelOptics.h"

namespace diaphane {

bool clipRayToVolume(glm::dvec3 o, glm::dvec3 d, glm::ivec3 dims, double& t0, double& t1) {
    const glm::dvec3 lo(-0.5), hi = glm::dvec3(dims) - 0.5;
    t0 = 0.0;
    t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return false;
            continue;
        }
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    return t0 < t1;
}

float shadowTransmittance(const VolumeSampler& sampler, const Classification& classification,
                          const glm::dmat4& voxelFromWorld, glm::dvec3 world, const Light& light,
                          double ds) {
    const glm::dvec3 o = glm::dvec3(voxelFromWorld * glm::dvec4(world, 1.0));
    const glm::dvec3 d = glm::dmat3(voxelFromWorld) * light.toLight(world);
    double t0, t1;
    if (!clipRayToVolume(o, d, sampler.dims(), t0, t1)) return 1.0f;
    t1 = std::min(t1, light.distanceFrom(world));
    // Optical depth by the midpoint rule; stop once the light is gone.
    double tau = 0.0;
    for (double a = t0; a < t1 && tau < shared::kShadowMaxOpticalDepth; a += ds) {
        const double b = std::min(a + ds, t1);
        const glm::vec3 p(o + (0.5 * (a + b)) * d);
        tau += double(opticsAt(sampler, classification, p).sigmaT) * (b - a);
    }
    return float(std::exp(-tau));
}

}  // namespace diaphane
