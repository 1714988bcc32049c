#pragma once
// What `diaphane-cli bench` was asked to do.

#include <string>
#include <vector>

namespace diaphane::bench {

/// tiny: a smoke run for the test (seconds); quick: under 10 minutes on a 2-core machine; full:
/// larger images, every sweep on every scene, longer references; real: the real-size scenes
/// (RealScenes.h) with every cost a user feels (load, first frame, camera move, light change,
/// material edit, memory), beside DCMTK's decode and VTK's mappers.
enum class BenchMode { Tiny, Quick, Full, Real };

struct BenchOptions {
    BenchMode mode = BenchMode::Quick;
    std::string outDir;
    /// Where converged references are kept between runs; empty = outDir/cache.
    std::string cacheDir;
    /// Worker threads of the CPU renderers, 0 = all cores.
    int threads = 0;
    bool vtk = true;  ///< time VTK's mappers (needs an X display: run under xvfb-run -a)
    bool gpu = true;  ///< time the GPU renderer (headless EGL)
    /// Root of the real data (../shared/data); empty = none, the CT scene is skipped.
    std::string dataRoot;
    /// The command line as typed, for results.md.
    std::string commandLine;
    // Overrides of the mode's plan (0 / empty = the mode's), to rerun one part of a run.
    int imageSize = 0;
    int phantomSize = 0;
    int referenceMaxSpp = 0;
    int frames = 0;
    std::vector<std::string> scenes;  ///< scene ids to run (empty = all)
    bool scaling = true;              ///< the scaling rows
    // --real only (0 / empty = the plan's).
    std::vector<int> sizes;            ///< image sizes (width = height)
    std::vector<std::string> methods;  ///< our methods to time
    int referenceSize = 0;             ///< the path-traced reference's width = height
    int resample = -1;                 ///< also resample each scene to n^3; 0 = not; -1 = plan's
};

/// "a,b,,c" -> {"a", "b", "c"}: the comma lists of the command line (--scenes, --methods, ...).
std::vector<std::string> splitCommaList(const std::string& list);

}  // namespace diaphane::bench
