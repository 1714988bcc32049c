#pragma once
// The one entry point for reading volumes: DICOM series, slice stacks, NRRD, MetaImage, NIfTI
// and raw files. Every failure is a diaphane::Error naming the file and the reason; a cancelled
// load throws io::LoadCancelled. Source files are opened read-only.

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "io/LoadRequest.h"
#include "io/LoadedVolume.h"
#include "io/SeriesInfo.h"

namespace diaphane::io {

/// Loads the volume the request names (for DICOM, the series request.seriesId names).
LoadedVolume loadVolume(const LoadRequest& request);

/// Lists what request.path holds: every DICOM series found (recursively; from the headers
/// only), or one entry for any other format (which is loaded to describe it). A series that
/// would not load as it is says why in SeriesInfo::problem. Throws when nothing loadable is
/// there.
std::vector<SeriesInfo> scanSeries(const LoadRequest& request);

/// The format of a path (file or folder), from extension, magic bytes and folder contents.
/// Throws diaphane::Error when the path does not exist or nothing recognisable is there.
VolumeFormat detectFormat(const std::string& path);

/// Directions of the i, j, k axes from three anatomical letters (see SliceStackOptions).
glm::dmat3 directionFromAxisCodes(std::string_view codes);

}  // namespace diaphane::io
