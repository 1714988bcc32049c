#pragma once
// What a project renders: a built-in phantom, or data on disk with the options it was loaded
// with. Paths are absolute in memory; a project file stores them relative to its own folder
// with the absolute path as a fallback (docs/PROJECT_FORMAT.md). core/ does not read files
// itself: the loaders' LoadRequest is built from this by the io bridge (export/ProjectVolume.h).

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "core/VolumeAxes.h"

namespace diaphane {

struct ProjectDataSource {
    enum class Kind { Phantom, Path };
    Kind kind = Kind::Phantom;

    // Kind::Phantom: makePhantom(phantom, {phantomColor, phantomSize}).
    std::string phantom = "head";
    bool phantomColor = false;
    int phantomSize = 128;  ///< voxels along the largest axis

    // Kind::Path.
    std::string path;  ///< absolute: a DICOM folder or file, a slice-stack folder, NRRD, ...
    /// io::formatName of the reader: auto, dicom, slices, nrrd, metaimage or nifti.
    std::string format = "auto";
    std::string seriesUid;              ///< DICOM: the chosen series; empty: the only one
    std::optional<glm::dvec3> spacing;  ///< slice stacks: voxel spacing, mm (i, j, k)
    std::string orientation = "LPS";    ///< slice stacks: anatomical letters of i, j, k
    bool maskBackground = false;        ///< colour slice stacks: embedding to black
    bool resampleIrregularSpacing = false;
    bool correctGantryTilt = true;
    /// A label map on the data's grid (absolute path); when set, the scene renders the labels,
    /// one material per label, instead of the data. Empty: none.
    std::string labelsPath;
    /// Version 4: the modality the user chose for data whose file gives none ("CT", "MR",
    /// "PT", "OT": core/ModalityInference.h); empty: as inferred on loading.
    std::string modality;

    /// Where data retrieved from a PACS came from (File > Open from PACS); `path` is then the
    /// series' folder in the local cache. Empty for data opened from disk.
    struct PacsOrigin {
        std::string server;  ///< "AET@HOST:PORT"
        std::string studyUid;
        std::string seriesUid;
        bool empty() const { return seriesUid.empty(); }
        bool operator==(const PacsOrigin&) const = default;
    };
    PacsOrigin pacs;
    /// Both kinds: how the user turned the volume's axes (VolumeAxes); as loaded by default.
    VolumeAxes axes;

    bool operator==(const ProjectDataSource&) const = default;
};

}  // namespace diaphane
