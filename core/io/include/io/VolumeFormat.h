#pragma once
// The file formats the loader reads.

#include <optional>
#include <string_view>

namespace diaphane::io {

enum class VolumeFormat {
    Auto,        ///< detect from the path: folder contents, extension and magic bytes
    Dicom,       ///< a DICOM file or a folder searched recursively for series
    SliceStack,  ///< a folder (or file list) of PNG, JPEG, BMP or TIFF slices
    Nrrd,        ///< .nrrd, or .nhdr with detached data
    MetaImage,   ///< .mha, or .mhd with detached data
    Nifti,       ///< .nii, .nii.gz, or .hdr/.img pairs
    Raw,         ///< headerless binary with the layout given in LoadRequest::raw
    BrickStore,  ///< a bricked multi-resolution HDF5 store (.h5) or the BigDataViewer .xml of one
    Mgh,         ///< FreeSurfer .mgh, or .mgz (gzip)
};

std::string_view formatName(VolumeFormat format);
/// Inverse of formatName ("dicom", "slices", "nrrd", "metaimage", "nifti", "raw", "store", "mgh",
/// "auto").
std::optional<VolumeFormat> formatFromName(std::string_view name);

}  // namespace diaphane::io
