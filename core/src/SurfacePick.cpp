#include "core/SurfacePick.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/IntensityProjection.h"
#include "core/LabelOptics.h"
#include "core/PrimaryRayMarch.h"

namespace diaphane {
namespace {

SurfacePick pickAt(const PreparedScene& p, const Ray& ray, double t, glm::vec3 voxel,
                   double opacity) {
    SurfacePick pick;
    pick.hit = true;
    pick.t = t;
    pick.world = ray.origin + t * ray.direction;
    pick.opacity = opacity;
    const glm::ivec3 dims = p.sampler().dims();
    for (int a = 0; a < 3; ++a) {
        pick.voxel[a] = std::clamp(int(std::floor(voxel[a] + 0.5f)), 0, dims[a] - 1);
    }
    pick.value = p.volume().scalar(pick.voxel.x, pick.voxel.y, pick.voxel.z);
    pick.material = opticsAt(p.sampler(), p.classification(), voxel).material;
    return pick;
}

}  // namespace

SurfacePick pickSurface(const PreparedScene& p, const Ray& ray, const RenderSettings& s) {
    constexpr float kJitter = 0.5f;
    if (isIntensityProjection(s.method)) {
        const ProjectedSample best =
            projectRay(p, ray, s, kJitter, s.method == Method::MaxIntensity);
        if (!best.found) return {};
        return pickAt(p, ray, best.t, best.voxel, 0.0);
    }
    struct Step {
        double t;
        glm::vec3 voxel;
        double opacity;  // accumulated after this segment
    };
    std::vector<Step> steps;
    double T = 1.0;
    const Classification& classification = p.classification();
    const VolumeSampler& sampler = p.sampler();
    marchPrimaryRay(p, ray, s, kJitter, [&](double a, double b, glm::vec3 voxel) {
        const float sigmaT = opticsAt(sampler, classification, voxel).sigmaT;
        if (sigmaT <= 0.0f) return true;
        T *= std::exp(-double(sigmaT) * (b - a));
        steps.push_back({0.5 * (a + b), voxel, 1.0 - T});
        return 1.0 - T < SurfacePick::kSurfaceOpacity;
    });
    if (steps.empty()) return {};
    const double final = steps.back().opacity;
    const double target =
        final >= SurfacePick::kSurfaceOpacity ? SurfacePick::kSurfaceOpacity : 0.5 * final;
    if (final < SurfacePick::kMinimumOpacity) return {};
    for (const Step& st : steps) {
        if (st.opacity >= target) return pickAt(p, ray, st.t, st.voxel, st.opacity);
    }
    return {};
}

}  // namespace diaphane
