#pragma once
// What a loaded volume came from, for the UI: patient/study/series text, display defaults and
// everything the loader had to say about the data.

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/VolumeFormat.h"
#include "io/VoxelBox.h"

namespace diaphane::io {

struct VolumeMetadata {
    VolumeFormat format = VolumeFormat::Auto;
    /// DICOM modality ("CT", "MR", "PT"); for formats that do not say (NIfTI, NRRD, raw), the
    /// one inferred (core/ModalityInference.h), with modalityInferredFrom saying from what.
    std::string modality;
    /// Why the modality is what it is when the file did not say ("the value range"); empty
    /// when the file gave it.
    std::string modalityInferredFrom;
    /// Header text that hints at what the data is, for the inference: NRRD key/value pairs,
    /// the NIfTI intent name, MetaImage fields.
    std::vector<std::string> headerHints;
    std::string patientName;
    std::string patientId;
    std::string studyDescription;
    std::string seriesDescription;
    std::string seriesUid;
    std::string transferSyntax;  ///< DICOM: name of the (first) transfer syntax
    /// Units of the scalar ("HU" for rescaled CT); empty when unknown.
    std::string units;
    /// Default display window in scalar units, from the data (DICOM WindowCenter/Width).
    std::optional<double> windowCenter;
    std::optional<double> windowWidth;

    std::size_t fileCount = 0;
    /// The source grid before any crop or downsampling, and how the volume relates to it:
    /// volume voxel v covers source voxels roi.begin + v * downsample ... + downsample - 1.
    glm::ivec3 sourceDims{0};
    glm::dmat4 sourceWorldFromVoxel{1.0};
    VoxelBox roi;
    glm::ivec3 downsample{1};

    /// The file gives no anatomical orientation (NRRD without space directions, MetaImage
    /// without TransformMatrix, NIfTI without qform or sform, raw data, DICOM without patient
    /// geometry): the axes were taken as a warning says, and the anatomy may be shown flipped.
    bool orientationAssumed = false;

    /// Sentences about anything unusual (non-uniform spacing resampled, gantry tilt corrected,
    /// downsampled to fit the budget, no geometry in the file).
    std::vector<std::string> warnings;
};

}  // namespace diaphane::io
