#pragma once
// What a load does when the volume does not fit its memory budget.

namespace diaphane::io {

enum class OverBudget {
    Downsample,  ///< box-filter by integer factors per axis until it fits (the default)
    Crop,        ///< keep the centred region that fits, at full resolution
    Refuse,      ///< throw diaphane::Error naming the size and the budget
};

}  // namespace diaphane::io
