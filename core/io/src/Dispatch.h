#pragma once
// loadVolume with the sampling filter chosen by the caller (labels are never averaged).

#include "VolumeAssembler.h"
#include "io/LoadRequest.h"
#include "io/LoadedVolume.h"

namespace diaphane::io {

LoadedVolume loadVolumeWith(const LoadRequest& request, SampleFilter filter);

}  // namespace diaphane::io
