#pragma once
// Everything one benchmark run measured, for results.md and docs/BENCHMARKS.md.

#include <string>
#include <vector>

#include "bench/BenchOptions.h"
#include "bench/BenchPlan.h"
#include "bench/MachineInfo.h"
#include "bench/ResultTable.h"

namespace diaphane::bench {

struct SceneSummary {
    std::string id;
    std::string description;
    std::string volume;  ///< "96x96x96"
    // The reference and its noise.
    int referenceSpp = 0;
    double referenceRmsNoise = 0.0;
    double referenceMeanNoise = 0.0;
    double referenceHalvesRmse = 0.0;
    double referenceHalvesSsim = 0.0;
    double referenceMs = 0.0;
    bool referenceFromCache = false;
    std::string referenceImage;
    std::string sheetImage;      ///< reference and methods side by side
    double casterSetupMs = 0.0;  ///< CpuRayCaster construction (templates included)
    /// Whether a camera move during the templates-cached timing recomputed light-volume cells
    /// (it must not).
    std::uint64_t cellsRecomputedByCameraMoves = 0;
};

struct RegenerationSummary {
    std::string scene;
    int materials = 0;
    int templatesPerMaterial = 0;
    int runs = 0;
    double msMedian = 0.0;  ///< TemplateLibrary::update regenerating every material
    double msMin = 0.0;
    double msMax = 0.0;
    double editMsMedian = 0.0;  ///< CpuRayCaster::setClassification for the same edit
    std::size_t packedBytes = 0;
    std::size_t floatBytes = 0;
    int photonsMin = 0, photonsMax = 0;
    double photonsMean = 0.0;
};

/// Templates at the paper's setting (opacity 0.5, threshold 0.01), as `diaphane-cli templates`.
struct PaperComparison {
    int photonsOneLight = 0;
    int photonsFourLights = 0;
    double shareOneLight = 0.0;
    double shareFourLights = 0.0;
    std::size_t bytesPerTemplate = 0;  ///< packed, four lights
    std::size_t bytesFourByEight = 0;
};

/// A real-size scene of the real plan (--real): where it came from, its load against DCMTK's
/// decode of the same files, and its reference.
struct RealSceneSummary {
    std::string id;  ///< lidc-chest, lidc-chest@512, ...
    std::string description;
    std::string format;
    std::string source;
    std::string volume;  ///< "512x512x48"
    double voxels = 0.0;
    double sourceBytes = 0.0;  ///< bytes of the files read
    int files = 0;
    int loadRuns = 0;
    double loadMs = 0.0;  ///< median of io::loadVolume (native scenes; 0 for resampled ones)
    double loadMsMin = 0.0;
    bool dcmtkRan = false;
    double dcmtkMs = 0.0;  ///< median of DcmtkDecode over the same (or, for JPEG 2000, the
                           ///< decompressed copy of the same) files
    int dcmtkFiles = 0;
    double dcmtkPixelBytes = 0.0;  ///< pixel data DCMTK decoded (one run)
    std::string dcmtkNote;         ///< why not, or which files
    double resampleMs = 0.0;       ///< resampledTo (resampled scenes)
    int referenceSize = 0;
    int referenceSpp = 0;
    double referenceRmsNoise = 0.0;
    double referenceMs = 0.0;
    bool referenceFromCache = false;
    std::string referenceImage;
};

struct BenchReport {
    BenchOptions options;
    BenchPlan plan;
    MachineInfo machine;
    std::string startedUtc;
    double loadBefore = 0.0;
    double loadAfter = 0.0;
    double loadMax = 0.0;  ///< highest 1-minute load seen between scenes
    double wallSeconds = 0.0;
    int threads = 0;
    std::string gpuDescription;  ///< empty when no GPU rows
    std::string gpuReason;       ///< why not
    std::string vtkReason;       ///< why no VTK rows (empty when they ran)
    std::string vtkGpuDescription;
    std::vector<SceneSummary> scenes;
    std::vector<RegenerationSummary> regeneration;
    std::vector<RealSceneSummary> real;
    /// Whether each method's peak RSS was measured on its own (VmHWM reset per method).
    bool peakResetWorks = false;
    PaperComparison paper;
    std::vector<std::string> notes;
    ResultTable table;
};

}  // namespace diaphane::bench
