#pragma once
// What kind of scan a volume is when its file does not say (NIfTI, NRRD, MetaImage, raw):
// inferred from header text (units, descriptions, NRRD keys, NIfTI intent and description, the
// file name) and from the values themselves (CT is calibrated in Hounsfield units: air at
// -1000, soft tissue near 0, bone above; MR is non-negative with a dark background; PET in SUV
// is float, mostly near zero with a few hot spots). The presets (core/Presets.h) are chosen
// from the result, and the user can override it (the GUI's data panel, projects).

#include <string>
#include <string_view>
#include <vector>

#include "core/Volume.h"

namespace diaphane {

/// Modality codes, as DICOM spells them: "CT", "MR", "PT" (PET), "XC" (colour photography,
/// the cryosections), "OT" (other).
const std::vector<std::string>& modalityCodes();

/// "CT", "MR", "PET", "colour (RGB)", "other" for display.
std::string modalityTitle(std::string_view code);

struct ModalityHints {
    std::string units;              ///< of the scalar ("HU", "SUV", ...), empty when unknown
    std::vector<std::string> text;  ///< descriptions, header keys and values, the file name
};

struct InferredModality {
    std::string modality;  ///< one of modalityCodes()
    std::string reason;    ///< "the value range", "the units (HU)", "the file name", ...
};

/// The modality that the hints and the values point to. Text hints win over the values, but a
/// hint of CT is taken only when the values are in Hounsfield units (the CT presets are in HU).
InferredModality inferModality(const Volume& volume, const ModalityHints& hints);

/// Whether the data is a head (for the MR brain preset): the hints name the brain or a head
/// sequence, or, without a hint either way, the volume is head-sized (every side 100-260 mm).
bool isHeadScan(const Volume& volume, const ModalityHints& hints);

/// Whether the values look like CT in Hounsfield units: they reach air (-1000), and a real
/// share of them lies in air (about -1000) or soft tissue (about -100 to 100) rather than
/// spread evenly.
bool looksLikeHounsfield(const Volume& volume);

}  // namespace diaphane
