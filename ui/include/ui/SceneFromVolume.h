#pragma once
// A loaded volume becomes a scene through io/SceneBuilder.h (as in the CLI), plus what the data
// panel shows about it. Label volumes become scenes classified by label, one material per label.

#include <memory>

#include "core/RenderSettings.h"
#include "core/Scene.h"
#include "io/LabelTable.h"
#include "io/LoadedVolume.h"
#include "ui/VolumeInfo.h"

namespace diaphane::ui {

class SceneDocument;

struct LoadedScene {
    Scene scene;
    RenderSettings settings;
    VolumeInfo info;
};

/// `current`: the settings in use; the method carries over, crop and clipping do not. A label
/// map (io/LabelMapDetection.h) becomes a label scene, info.labelMapReason saying why.
LoadedScene sceneFromVolume(const io::LoadedVolume& loaded, const QString& sourcePath,
                            const RenderSettings& current);

/// What the data panel shows of data loaded from sourcePath: the loader's metadata (modality,
/// patient, units, warnings, ...). Opening a file and opening a project both use it.
VolumeInfo volumeInfo(const io::VolumeMetadata& metadata, const QString& sourcePath, bool color);

/// A label map on a volume's grid, with one material per label present (background 0 none),
/// named and coloured from the table.
LoadedScene sceneFromLabels(std::shared_ptr<const Volume> labels, const io::LabelTable& table,
                            const VolumeInfo& base, const QString& labelPath,
                            const RenderSettings& current);

}  // namespace diaphane::ui

namespace diaphane::ui {

/// A label map opened as the volume (info().labelMapReason) shown as labels, one material per
/// label, or as scalar values with the preset that suits its modality: the same voxels, camera,
/// light and settings. Like opening the data again, it starts a new undo history.
void showVolumeAs(SceneDocument& document, DataKind kind);

}  // namespace diaphane::ui
