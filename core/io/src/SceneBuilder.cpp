#include "io/SceneBuilder.h"

#include <algorithm>

#include "NumberText.h"
#include "core/Error.h"
#include "core/Presets.h"
#include "io/LabelMapDetection.h"
#include "io/LabelVolume.h"

namespace diaphane::io {
namespace {

// A volume whose extent along one world axis is below this fraction of its smaller other
// extent is a slab (a few centimetres of chest, a handful of sagittal MR slices): seen edge-on
// it is a sliver, so the camera turns toward its face by this angle: up for an axial slab, to
// the patient's left for a sagittal one (a coronal slab already faces the front view).
constexpr double kSlabRatio = 0.35;
constexpr double kSlabTurnDeg = 40.0;

}  // namespace

void frameAndLight(Scene& scene) {
    scene.lighting.ambient = glm::vec3(0.1f);
    glm::dvec3 lo, hi;
    scene.worldBounds(lo, hi);
    scene.camera = Camera{};
    const glm::dvec3 e = hi - lo;
    if (e.z < kSlabRatio * std::min(e.x, e.y)) {
        scene.camera.elevationDeg = kSlabTurnDeg;
    } else if (e.x < kSlabRatio * std::min(e.y, e.z)) {
        scene.camera.azimuthDeg = kSlabTurnDeg;
    }
    scene.camera.frame(lo, hi);
    scene.lighting.lights = {keyLight(scene.camera)};
}

RenderSettings defaultRenderSettings() {
    RenderSettings s;
    s.method = Method::TemplatesCached;
    s.lightVolume.downsample = 2;
    s.lightVolume.globalShadow = true;
    return s;
}

ModalityHints modalityHints(const VolumeMetadata& metadata, const Volume& volume) {
    ModalityHints hints;
    hints.units = metadata.units;
    hints.text = metadata.headerHints;
    hints.text.push_back(metadata.seriesDescription);
    hints.text.push_back(metadata.studyDescription);
    hints.text.push_back(volume.description);
    return hints;
}

ModalityHints modalityHints(const LoadedVolume& loaded) {
    return modalityHints(loaded.metadata, *loaded.volume);
}

std::string suitedPreset(const LoadedVolume& loaded) {
    const bool head =
        loaded.metadata.modality == "MR" && isHeadScan(*loaded.volume, modalityHints(loaded));
    return choosePreset(*loaded.volume, loaded.metadata.modality, head);
}

BuiltScene buildScene(const LoadedVolume& loaded, const std::string& preset, bool asScalar) {
    if (preset.empty() && !asScalar) {
        if (const LabelMapEvidence labels = detectLabelMap(loaded); labels.isLabelMap) {
            BuiltScene out = buildLabelScene(loaded.volume, LabelTable{});
            out.labelMapReason = labels.reason;
            return out;
        }
    }
    BuiltScene out;
    out.preset = preset.empty() ? suitedPreset(loaded) : preset;
    const auto& names = presetNames();
    if (std::find(names.begin(), names.end(), out.preset) == names.end()) {
        std::string list;
        for (std::size_t i = 0; i < names.size(); ++i) {
            list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
        }
        throw Error("unknown preset '" + out.preset + "' (expected " + list + ")");
    }
    if (const std::string why =
            presetMismatch(out.preset, *loaded.volume, loaded.metadata.modality);
        !why.empty()) {
        throw Error("preset '" + out.preset + "' does not fit the data: " + why);
    }
    out.scene.volume = loaded.volume;
    out.scene.materials = presetMaterials(out.preset, *loaded.volume);
    out.emptyWarning = presetShowsNothing(*loaded.volume, out.scene.materials, out.preset);
    frameAndLight(out.scene);
    out.settings = defaultRenderSettings();
    return out;
}

std::string presetShowsNothing(const Volume& volume, const std::vector<Material>& materials,
                               const std::string& preset) {
    if (volume.isColor() || volume.empty()) return {};
    const glm::dvec2 range = volume.valueRange();
    std::string bands;
    for (const Material& m : materials) {
        if (!m.visible || m.opacity <= 0.0f) continue;
        if (m.lower - 0.5 * m.edge <= range.y && m.upper + 0.5 * m.edge >= range.x) return {};
        bands += (bands.empty() ? "" : ", ") + m.name + " " + numberText(m.lower) + " .. " +
                 numberText(m.upper);
    }
    return "preset " + preset + " shows nothing of this volume: its values lie in " +
           numberText(range.x) + " .. " + numberText(range.y) + ", outside every material (" +
           bands + "); choose another preset or edit the materials";
}

BuiltScene buildLabelScene(std::shared_ptr<const Volume> labels, const LabelTable& table) {
    BuiltScene out;
    const std::vector<int> present = presentLabels(*labels);
    const LabelTable names = table.empty() ? LabelTable::numbered(present) : table;
    if (!labels->labelMap) {  // classify it by label (a copy that shares the voxels)
        auto flagged = std::make_shared<Volume>(*labels);
        flagged->labelMap = true;
        labels = std::move(flagged);
    }
    out.scene.volume = std::move(labels);
    out.scene.materials = names.materials(present);
    frameAndLight(out.scene);
    out.settings = defaultRenderSettings();
    return out;
}

}  // namespace diaphane::io
