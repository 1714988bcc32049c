#pragma once
// A project: everything needed to render a view again, saved as a versioned JSON document
// (.diaphane, docs/PROJECT_FORMAT.md). The data itself is not in the project, only where it is
// and how it was loaded; the project holds every setting the user chose on top of it.
//
// Reading is all or nothing: a damaged, truncated or newer file, or one with a bad value,
// throws diaphane::Error naming the file and the reason (with the key, e.g.
// "materials[1].opacity: expected a number in [0, 1], got 1.5") and returns nothing. Writing
// is atomic (AtomicFile): a failed or interrupted save leaves the previous file as it was.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/Camera.h"
#include "core/CutMask.h"
#include "core/Image.h"
#include "core/Light.h"
#include "core/Material.h"
#include "core/Measurements.h"
#include "core/PathTracer.h"
#include "core/ProjectDataSource.h"
#include "core/RenderSettings.h"
#include "core/SliceViewSettings.h"
#include "core/TransferFunction.h"

namespace diaphane {

struct Project {
    /// The newest format this build writes (it writes the lowest version that holds the
    /// project); it reads this version and every older one. 2 added data.pacs and data.axes,
    /// 3 the slice views, measurements and the scissors' cut, and toneMapping.autoExposure and
    /// toneMapping.curve, 4 data.modality.
    static constexpr int kFormatVersion = 4;
    /// The file name extension, with its dot.
    static constexpr std::string_view kExtension = ".diaphane";

    ProjectDataSource data;
    TransferFunction transferFunction;
    std::vector<Material> materials;
    Lighting lighting;
    Camera camera;
    /// Method and every render setting; `threads` is not saved (it does not change the image).
    RenderSettings settings;
    /// Method pathtrace: samplesPerPixel, seed, maxDepth, rouletteDepth and phaseG are saved;
    /// the clipping used is settings.clipping (see pathTraceSettings()).
    PathTraceSettings pathTrace;
    ToneMapping toneMapping;
    /// Version 3: the slice views' layout and settings, rulers and ROIs, and the scissors' cut
    /// (null: nothing cut; on the data's voxel grid).
    SliceViewSettings slices;
    Measurements measurements;
    std::shared_ptr<const CutMask> cut;

    /// pathTrace with settings.clipping and settings.threads, ready for PathTracer.
    PathTraceSettings pathTraceSettings() const;
};

/// The JSON text of a project saved as projectFile: paths are written relative to
/// projectFile's folder, with the absolute path as fallback. Doubles are written with the
/// shortest digits that read back to the same bits, so a round trip is exact.
std::string projectToJson(const Project& project, const std::string& projectFile);

/// Parses project JSON as if read from projectFile (which names the errors and anchors relative
/// paths: a relative path that exists wins over the absolute fallback). Does not check that
/// the data exists (readProject does). Throws diaphane::Error(projectFile, reason).
Project projectFromJson(std::string_view json, const std::string& projectFile);

/// Reads and parses a project file. Throws diaphane::Error for a file that cannot be read or
/// parsed, and ProjectDataMissing (an Error) when it parses but its data is not found.
Project readProject(const std::string& projectFile);

/// Writes atomically; throws diaphane::Error naming the file (the previous file stays).
void writeProject(const Project& project, const std::string& projectFile);

/// The data paths the project names that do not exist (data first, then labels); empty when
/// everything is there or the data is a phantom.
std::vector<std::string> missingDataPaths(const Project& project);

}  // namespace diaphane
