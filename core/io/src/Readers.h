#pragma once
// The format readers behind io::loadVolume. Each throws diaphane::Error naming the file.

#include <string>

#include "LoadContext.h"
#include "io/LoadedVolume.h"
#include "io/SeriesInfo.h"

namespace diaphane::io {

LoadedVolume loadNrrd(const std::string& path, LoadContext& context);
LoadedVolume loadMetaImage(const std::string& path, LoadContext& context);
LoadedVolume loadNifti(const std::string& path, LoadContext& context);
/// FreeSurfer MGH/MGZ.
LoadedVolume loadMgh(const std::string& path, LoadContext& context);
LoadedVolume loadRaw(const std::string& path, LoadContext& context);
/// A brick store (.h5 or its BDV .xml): the finest level that fits the memory budget.
LoadedVolume loadBrickStore(const std::string& path, LoadContext& context);

/// The folder or file list of images in natural order (request.files wins over the path).
LoadedVolume loadSliceStack(LoadContext& context);

/// DICOM: every series under request.path, from headers.
std::vector<SeriesInfo> scanDicom(LoadContext& context);
LoadedVolume loadDicom(LoadContext& context);

}  // namespace diaphane::io
