#pragma once
// Thrown when a load's progress callback returned false.

#include "core/Error.h"

namespace diaphane::io {

class LoadCancelled : public Error {
public:
    explicit LoadCancelled(std::string subject) : Error(std::move(subject), "loading cancelled") {}
};

}  // namespace diaphane::io
