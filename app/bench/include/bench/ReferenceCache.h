#pragma once
// Converged path-traced references (METHOD.md §7), kept on disk keyed by everything that
// changes them (volume bytes, materials, transfer function, light, camera, image size, tracer
// settings and the convergence goal), so a rerun does not trace them again.
//
// A reference is traced as two independent halves (seeds 0 and 1) averaged: the halves' RMS
// difference checks the tracer's own standard-error estimate, and their SSIM against each other
// is a floor of what noise alone does to SSIM.

#include <functional>
#include <string>

#include "bench/BenchPlan.h"
#include "bench/BenchScenes.h"
#include "core/Image.h"

namespace diaphane::bench {

struct Reference {
    Image image;
    int spp = 0;                    ///< samples per pixel, both halves together
    double rmsStandardError = 0.0;  ///< sqrt(mean of se^2 over pixels and RGB): a perfect
                                    ///< image's expected RMSE against this reference
    double meanStandardError = 0.0;
    double halvesRmse = 0.0;    ///< RMS difference of the halves (expected: 2 x rmsStandardError)
    double halvesSsim = 0.0;    ///< SSIM of one half against the other
    double milliseconds = 0.0;  ///< tracing time when it was made
    bool fromCache = false;
    std::string file;
};

class ReferenceCache {
public:
    explicit ReferenceCache(std::string directory);
    const std::string& directory() const { return directory_; }

    /// The reference of a scene at width x height: from the cache, or traced (and stored).
    /// log receives progress lines.
    Reference get(const BenchScene& scene, int width, int height, const BenchPlan& plan,
                  int threads, const std::function<void(const std::string&)>& log);

    /// The cache key: a hash of everything the reference depends on, as 16 hex digits.
    static std::string key(const BenchScene& scene, int width, int height, const BenchPlan& plan);

private:
    std::string directory_;
};

}  // namespace diaphane::bench
