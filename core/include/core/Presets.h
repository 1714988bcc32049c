#pragma once
// Default materials for loaded data: named presets for CT (Hounsfield units), MR, colour
// cryosections and other scalar data, and the choice of one for a volume. Qt-free, so the CLI
// and the GUI share them.

#include <string>
#include <string_view>
#include <vector>

#include "core/Material.h"
#include "core/Volume.h"

namespace diaphane {

/// "ct-bone" (bone opaque, soft tissue faint), "ct-skin" (the skin surface and bone),
/// "ct-lung" (lungs and airways), "mr-brain", "mr-body", "pet" (hot spots), "color",
/// "scalar".
const std::vector<std::string>& presetNames();

/// The preset that suits a volume: colour data -> color; modality CT, or values in Hounsfield
/// units without a modality (looksLikeHounsfield) -> ct-bone; MR -> mr-brain when `brain`
/// (the data is a head: isHeadScan), else mr-body; PT -> pet; anything else -> scalar.
std::string choosePreset(const Volume& volume, std::string_view modality, bool brain = false);

/// Why a preset does not fit a volume, or empty when it does: the colour preset needs colour
/// data and every other preset scalar data; the CT presets are in Hounsfield units, so they need
/// a CT (modality CT, or no modality and values that reach air, below -500).
std::string presetMismatch(std::string_view preset, const Volume& volume,
                           std::string_view modality);

/// The materials of a preset for this volume. CT presets are in HU; the MR, PET and scalar
/// presets place their thresholds from the volume's histogram (Otsu's foreground threshold and
/// percentiles of the voxels above it), since their values have no fixed scale.
/// Throws diaphane::Error for an unknown preset name.
std::vector<Material> presetMaterials(std::string_view preset, const Volume& volume);

/// The world box (mm, LPS; voxel centres, widened by half a voxel) of the voxels whose scalar is
/// above `threshold` (a CT's body: above -400 HU). False when none is.
bool boundsAbove(const Volume& volume, double threshold, glm::dvec3& lo, glm::dvec3& hi);

/// Otsu's threshold of the volume's scalars (the value that best splits them into two
/// classes), in scalar units.
double otsuThreshold(const Volume& volume);

}  // namespace diaphane
