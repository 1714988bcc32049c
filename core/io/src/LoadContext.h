#pragma once
// What every reader gets: the request, the progress reporter and how to downsample.

#include "Progress.h"
#include "VolumeAssembler.h"
#include "io/LoadRequest.h"

namespace diaphane::io {

struct LoadContext {
    const LoadRequest& request;
    Progress& progress;
    /// Nearest for label maps (never average labels), Box otherwise.
    SampleFilter filter = SampleFilter::Box;

    AssemblyOptions assemblyOptions() const {
        AssemblyOptions o;
        o.budgetBytes = request.memoryBudgetBytes;
        o.policy = request.overBudget;
        o.roi = request.roi;
        o.filter = filter;
        return o;
    }
};

}  // namespace diaphane::io
