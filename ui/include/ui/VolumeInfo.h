#pragma once
// What the data-information panel and the window title show about the loaded volume.

#include <QString>
#include <QStringList>

namespace diaphane::ui {

enum class DataKind { Scalar, Color, Labels };

struct VolumeInfo {
    QString title;       ///< one line for the window title ("head phantom (colour)", a file)
    QString sourcePath;  ///< file or folder it came from; empty for built-in data
    QString format;      ///< "DICOM", "NRRD", "built-in phantom", ...
    QString modality;    ///< "CT", "MR", "PT", ...; "" when unknown (core/ModalityInference.h)
    /// When the file gave no modality: the one inferred and from what ("the value range");
    /// the user may set another (SceneDocument::setModality, saved in the project). Empty
    /// when the file said.
    QString inferredModality;
    QString modalityInferredFrom;
    /// The modality the file itself gives ("" when it gives none and one was inferred). A
    /// modality other than it (chosen, or inferred) is saved in the project.
    QString fileModality;
    /// The data is a head (the MR brain preset rather than the body one).
    bool headScan = false;
    QString patient;
    QString study;
    QString series;
    QString units;  ///< of the scalar, "HU" for CT
    DataKind kind = DataKind::Scalar;
    /// A label map opened as the volume (io/LabelMapDetection.h): why it was taken for one.
    /// The data panel then offers to show it as labels or as scalar values (showVolumeAs).
    QString labelMapReason;
    QStringList warnings;  ///< what the loader had to say (downsampled, resampled, ...)
    /// The file gives no anatomical orientation: the axes are assumed (io::VolumeMetadata).
    bool orientationAssumed = false;
};

}  // namespace diaphane::ui
