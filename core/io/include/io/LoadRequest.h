#pragma once
// What to load and how: the one input of io::loadVolume and io::scanSeries.

#include <cstddef>
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/OverBudget.h"
#include "io/RawLayout.h"
#include "io/SliceStackOptions.h"
#include "io/VolumeFormat.h"
#include "io/VoxelBox.h"

namespace diaphane::io {

/// Called with the fraction done (0..1) and a stage ("reading headers", "decoding slices").
/// Return false to cancel: the load then throws io::LoadCancelled. Called from the loading
/// threads, one call at a time.
using ProgressCallback = std::function<bool(double fraction, const std::string& stage)>;

struct LoadRequest {
    /// A file or a folder. A folder is searched for DICOM series (recursively) or read as a
    /// slice stack, whichever it holds.
    std::string path;
    /// Instead of scanning path: these files, in this order for slice stacks (DICOM files are
    /// always ordered by position).
    std::vector<std::string> files;
    VolumeFormat format = VolumeFormat::Auto;

    /// DICOM: the series to load (SeriesInfo::id); empty loads the only series, and is an error
    /// when there are several.
    std::string seriesId;
    /// Slice stacks and raw files: voxel spacing in mm (i, j, k). Overrides a sidecar file.
    std::optional<glm::dvec3> spacing;

    /// The most bytes the voxels may take. A volume that is larger is handled by overBudget,
    /// with a message in the metadata's warnings.
    std::size_t memoryBudgetBytes = std::size_t(4) << 30;
    OverBudget overBudget = OverBudget::Downsample;
    /// Keep only this box of the source's voxels (before any downsampling).
    std::optional<VoxelBox> roi;

    /// DICOM: resample a series with non-uniform slice spacing or missing slices onto a uniform
    /// grid (with a warning) instead of refusing it.
    bool resampleIrregularSpacing = false;
    /// DICOM: a gantry-tilted (sheared) series is resampled onto an orthogonal grid, with a
    /// warning naming the angle; false refuses it.
    bool correctGantryTilt = true;

    SliceStackOptions stack;
    RawLayout raw;

    /// Worker threads for decoding, 0 = all cores.
    int threads = 0;
    ProgressCallback progress;
};

}  // namespace diaphane::io
