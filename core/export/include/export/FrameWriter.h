#pragma once
// Where a movie's frames go: an MP4 file or a folder of PNGs. Frames are written under a
// temporary name next to the destination; finish() puts the complete result under the chosen
// name, and a writer destroyed without finish() (a cancel, an error) removes what it wrote, so
// the chosen name never holds half a movie.

#include <string>

#include "core/Image.h"

namespace diaphane::exporting {

class FrameWriter {
public:
    virtual ~FrameWriter() = default;
    /// Appends a frame of the writer's size (8-bit sRGB RGBA). Throws diaphane::Error.
    virtual void write(const Rgba8Image& frame) = 0;
    /// Completes the file or folder and moves it under its name. Throws diaphane::Error.
    virtual void finish() = 0;
    /// Frame size the writer takes (MP4: the requested size rounded down to even).
    virtual int width() const = 0;
    virtual int height() const = 0;
};

}  // namespace diaphane::exporting
