#pragma once
// Whether a volume opened as the main volume is a label map (a segmentation: brain and skull
// masks, a TotalSegmentator output) rather than measurements. Rendered as a scalar, a 0/1 mask
// under a CT or MR preset is an opaque dome and a multi-label map scattered fragments; shown as
// labels (io::buildLabelScene) each label gets its own material and colour.
//
// The test: every value a non-negative integer, at most kMaxLabels distinct values, and either
// a header that says so (NIfTI intent "label", a file or header naming a label, segmentation or
// mask) or piecewise constant content: of the neighbour pairs along the rows that touch the
// foreground (any value but the commonest, the background), fewer than kMaxChangingPairs
// differ. On the real data in ../shared/data label maps measure 0.02-0.38 (thin skull shells
// and small ROIs the highest), images 0.78-0.98 (noise and texture change almost every
// neighbour), so 0.5 separates them with room on both sides.

#include <string>

#include "io/LoadedVolume.h"

namespace diaphane::io {

struct LabelMapEvidence {
    static constexpr int kMaxLabels = 256;
    static constexpr double kMaxChangingPairs = 0.5;

    bool isLabelMap = false;
    int labels = 0;  ///< distinct values, 0 (background) included; 0 when not counted through
    /// Why, for the data panel and the CLI: "2 integer values, piecewise constant".
    std::string reason;
};

/// Examines the loaded volume (stops early at the first value that cannot be a label).
LabelMapEvidence detectLabelMap(const LoadedVolume& loaded);
/// The same for a volume and the metadata it was loaded with (a project reopened).
LabelMapEvidence detectLabelMap(const Volume& volume, const VolumeMetadata& metadata);

}  // namespace diaphane::io
