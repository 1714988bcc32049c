#pragma once
// What the benchmark's parts share while it runs (internal to diaphane_bench): the report being
// filled, the plan, the reference cache and the peers, and the small helpers that turn a
// measurement into a result row.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "bench/BenchPlan.h"
#include "bench/BenchReport.h"
#include "bench/GpuBench.h"
#include "bench/ReferenceCache.h"
#include "core/Image.h"
#include "core/TemplateLibrary.h"

namespace diaphane::bench {

using BenchLog = std::function<void(const std::string&)>;

/// The material edit every plan times: the edited material's opacity times this.
inline constexpr float kEditOpacityFactor = 0.8f;

struct BenchContext {
    BenchReport report;
    BenchPlan plan;
    std::unique_ptr<ReferenceCache> cache;
    std::unique_ptr<GpuBench> gpu;
    bool vtk = false;
    int threads = 1;
    std::filesystem::path out;
};

/// "96x96x96".
std::string dimsText(glm::ivec3 d);
/// Every error column of a row: raw and exposure-fitted against the reference, and the RMSE
/// with the reference's own noise taken out.
void setErrors(ResultRow& r, const Image& image, const Image& reference, double noise);
/// Times `frames` frames of `frame` and fills the row's frame times and its ratio to unlit:
/// interleaved with unlitFrame's frames, or, when the row is unlit itself, alone (ratio 1).
void timeAgainstUnlit(ResultRow& r, int frames, bool isUnlit, const std::function<void(int)>& frame,
                      const std::function<void(int)>& unlitFrame);
/// Bytes of a template set's float photons, all materials.
std::size_t floatBytesOf(const TemplateSet& set);
/// Milliseconds spent generating a template set, all materials.
double generationMsOf(const TemplateSet& set);
/// "full", "half", "quarter" for a light-volume downsample of 1, 2, 4.
std::string resolutionName(int downsample);

}  // namespace diaphane::bench
