#pragma once
// Why the GPU renderer cannot render: no OpenGL 4.5 context, an allocation the GPU refused, a
// shader that does not compile, or a GL error during a frame. Callers show the message and fall
// back to the CPU renderer; a frame that raised a GL error is never shown.

#include "core/Error.h"

namespace diaphane::render {

class GpuError : public Error {
public:
    explicit GpuError(std::string reason) : Error("GPU renderer", std::move(reason)) {}
};

}  // namespace diaphane::render
