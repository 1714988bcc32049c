#pragma once
// The result of io::loadVolume.

#include <memory>

#include "core/Volume.h"
#include "io/LabelTable.h"
#include "io/VolumeMetadata.h"

namespace diaphane::io {

struct LoadedVolume {
    std::shared_ptr<Volume> volume;
    VolumeMetadata metadata;
    /// A segmentation that came with the data (slice stacks), on the volume's grid; else null.
    std::shared_ptr<Volume> labels;
    LabelTable labelTable;
};

}  // namespace diaphane::io
