#pragma once
// diaphane-cli render STORE.h5 --budget-mib N: a brick store larger than the budget is streamed
// (core/StreamedVolume.h) instead of box-filtered down; frames refine as bricks arrive, each
// saved with --save-frames. What was chosen goes to stderr.

#include <cstddef>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "Args.h"
#include "core/AutoExposure.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"

namespace diaphane {
class BrickSource;
}

namespace diaphane::cli {

/// The render options this file reads.
inline const std::set<std::string> kStreamValued = {"budget-mib", "stream-frames",
                                                    "frame-interval-ms"};
inline const std::set<std::string> kStreamFlags = {"save-frames"};

struct StreamPlan {
    std::shared_ptr<const BrickSource> source;
    std::size_t budgetBytes = 0;
    /// What the scene (preset, transfer function, camera) is built from: a coarse level.
    std::size_t proxyBudgetBytes = 0;
};

/// With --budget-mib and a brick store whose full resolution does not fit: the plan (printed on
/// stderr). nullopt: render in memory as usual (also printed when --budget-mib was given).
std::optional<StreamPlan> planStreaming(const Args& args);

/// Renders the streamed frames into `out` (the last, converged one; with --save-frames also
/// OUT-fNNN.png per frame) and prints what each frame showed and the cache's figures.
int renderStreamed(const StreamPlan& plan, const Args& args, const Scene& scene, glm::ivec2 size,
                   const RenderSettings& settings, const ToneMapping& tone, const std::string& out);

}  // namespace diaphane::cli
