#pragma once
// The benchmark's scenes: phantoms and, when the data and the readers are there, the LIDC CT.
// Every scene has a fixed camera and light and ambient 0: the path tracer's ambient is a
// shadowed environment while the ray casters' is not, so with ambient 0 every method renders the
// same light.

#include <string>
#include <vector>

#include "bench/BenchOptions.h"
#include "bench/BenchPlan.h"
#include "core/Scene.h"

namespace diaphane::bench {

struct BenchScene {
    std::string id;           ///< file-name safe: head, head-colour, hand-colour, lidc-ct
    std::string description;  ///< what it is, for results.md
    Scene scene;
    /// The material whose opacity the light-volume edit changes (templates-cached rows).
    int editMaterial = 0;
};

/// A phantom with the benchmark's camera (azimuth 30, elevation 15 from the framing view),
/// the default light and ambient 0.
BenchScene benchPhantom(const std::string& name, bool color, int size);

/// Where the real data is by default: $DIAPHANE_TEST_DATA, else ../shared/data next to the
/// source checkout, else ../shared/data from the working directory; empty when none exists.
std::string defaultDataRoot();

/// The scenes of a plan. Scenes that cannot be made (no data, no readers) are left out with a
/// line in `notes` saying why.
std::vector<BenchScene> makeBenchScenes(const BenchPlan& plan, const BenchOptions& options,
                                        std::vector<std::string>& notes);

}  // namespace diaphane::bench
