#pragma once
// Label maps that assign materials to an already loaded volume.

#include <memory>

#include "core/Volume.h"
#include "io/LoadRequest.h"
#include "io/LoadedVolume.h"

namespace diaphane::io {

/// Loads a label map (any format loadVolume reads; integer labels 0..65535) and puts it on the
/// volume's grid. The label map must sample the same voxel centres as the volume's source grid,
/// up to axis order and direction (a NIfTI written from a DICOM series flips rows); a crop or
/// downsampling of the volume is applied to the labels too (nearest label, no averaging).
/// Throws diaphane::Error naming the label file when the grids differ.
std::shared_ptr<Volume> loadLabelVolume(const LoadRequest& labels, const LoadedVolume& volume);

/// The alignment step of loadLabelVolume, for labels already in memory. `labels` is on its own
/// full grid; `subject` names it in errors.
std::shared_ptr<Volume> alignLabels(const Volume& labels, const LoadedVolume& volume,
                                    const std::string& subject);

/// The distinct labels present, sorted (0 included when present).
std::vector<int> presentLabels(const Volume& labels);

}  // namespace diaphane::io
