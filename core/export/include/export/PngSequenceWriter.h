#pragma once
// A movie as a folder of PNGs, frame-00000.png, frame-00001.png, ... (8-bit RGBA, so a
// transparent background survives). The frames go to a temporary folder next to the chosen one,
// renamed onto it by finish(). The chosen folder must not exist, be empty, or hold only an
// earlier sequence's frame-*.png files (which are then replaced as a whole).

#include <string>

#include "export/FrameWriter.h"

namespace diaphane::exporting {

class PngSequenceWriter : public FrameWriter {
public:
    /// Throws diaphane::Error naming folder when it holds other files or cannot be created.
    PngSequenceWriter(const std::string& folder, int width, int height);
    ~PngSequenceWriter() override;

    void write(const Rgba8Image& frame) override;
    void finish() override;
    int width() const override { return width_; }
    int height() const override { return height_; }

    /// The name of frame i inside the folder.
    static std::string frameName(int index);

private:
    std::string folder_;
    std::string temp_;
    int width_;
    int height_;
    int frames_ = 0;
    bool finished_ = false;
};

}  // namespace diaphane::exporting
