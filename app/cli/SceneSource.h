#pragma once
// Where a CLI command gets its scene from: a phantom (--phantom NAME [--color]
// [--resolution N]) or data on disk (PATH: a DICOM folder or file, a slice-stack folder, NRRD,
// MetaImage, NIfTI), with --series UID, --spacing X,Y,Z, --labels FILE, --preset NAME.

#include <cstddef>
#include <optional>
#include <set>
#include <string>

#include "Args.h"
#include "core/Project.h"
#include "core/Scene.h"
#include "io/LoadRequest.h"

namespace diaphane::cli {

/// The options SceneSource reads, to declare in a command's Args (which also takes one
/// positional PATH).
inline const std::set<std::string> kSceneValued = {
    "phantom",     "resolution", "series",      "spacing",       "labels",
    "label-table", "preset",     "orientation", "memory-budget", "segmentation"};
inline const std::set<std::string> kSceneFlags = {"color", "mask-background", "resample-spacing",
                                                  "no-tilt-correction"};

/// The load request for the PATH and data options; throws UsageError when there is no PATH.
io::LoadRequest loadRequest(const Args& args);

/// The scene to render: the phantom, or the volume at PATH with materials from its preset
/// (or, with --labels, the label map with one material per label). Load warnings go to stderr.
/// memoryBudgetBytes, when given, replaces --memory-budget (a streamed render's small proxy).
Scene loadScene(const Args& args, std::optional<std::size_t> memoryBudgetBytes = {});

/// A project file and the scene it describes (render/movie --project FILE): the phantom, or
/// the data through export/ProjectVolume.h, as the application loads it. Load warnings go to
/// stderr.
struct LoadedProject {
    Project project;
    Scene scene;
};
LoadedProject loadProject(const std::string& file);

/// --exposure E fixes the exposure at E (automatic exposure off); --tone-curve NAME picks the
/// curve. Without them, tone is left as it is (a project's, or the command's default).
void applyToneOptions(const Args& args, ToneMapping& tone);

}  // namespace diaphane::cli
