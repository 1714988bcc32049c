#pragma once
// A loaded volume becomes a scene, the same way for the CLI and the GUI: the preset that suits
// its modality and values (core/Presets.h), a key light above and left of the camera, a camera
// framing it by its shape (a thin slab is seen from the front and above, not edge-on), and the
// default lighting method. Label volumes become scenes classified by label, one material per label
// present.

#include <memory>
#include <string>
#include <vector>

#include "core/ModalityInference.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"
#include "io/LabelTable.h"
#include "io/LoadedVolume.h"

namespace diaphane::io {

struct BuiltScene {
    Scene scene;
    /// The default method and its settings for this data.
    RenderSettings settings;
    /// The preset applied (empty for label scenes).
    std::string preset;
    /// Shown as labels because the data is a label map (io/LabelMapDetection.h): why, as the
    /// data panel and the CLI say it; empty for scalar scenes and explicit label scenes.
    std::string labelMapReason;
    /// The preset shows nothing of this volume (presetShowsNothing); empty when it does.
    std::string emptyWarning;
};

/// What the loaded data says about itself for the modality inference and the choice between
/// the MR brain and body presets: units, header hints (the file name among them), descriptions.
ModalityHints modalityHints(const LoadedVolume& loaded);
ModalityHints modalityHints(const VolumeMetadata& metadata, const Volume& volume);

/// The preset that suits the loaded data (core choosePreset with its modality, the MR brain
/// preset for a head).
std::string suitedPreset(const LoadedVolume& loaded);

/// The scene of a loaded volume with the preset `preset`, or the one that suits it when empty;
/// with no preset, a label map (detectLabelMap) becomes a label scene (buildLabelScene) unless
/// `asScalar`. Throws diaphane::Error for an unknown preset name.
BuiltScene buildScene(const LoadedVolume& loaded, const std::string& preset = {},
                      bool asScalar = false);

/// A label map (on a volume's grid) classified by label: one material per label present
/// (background 0 none), named and coloured from the table (numbered when it is empty).
BuiltScene buildLabelScene(std::shared_ptr<const Volume> labels, const LabelTable& table);

/// Why materials show nothing of a volume: no visible material's interval (with its soft edge)
/// meets the volume's value range. Empty when one does. A real case: the gantry-tilted
/// dicom2nifti CT holds only noise from -1024 to -770 HU, so ct-bone is black.
std::string presetShowsNothing(const Volume& volume, const std::vector<Material>& materials,
                               const std::string& preset);

/// A camera framing the scene's volume by its shape and the key light for that view
/// (core/Scene.h keyLight: 45 degrees to the viewer's left, 35 above).
void frameAndLight(Scene& scene);

/// The default settings of a newly loaded volume: the method the application is for (scatterer
/// templates read from a half-resolution light volume with global shadowing).
RenderSettings defaultRenderSettings();

}  // namespace diaphane::io
