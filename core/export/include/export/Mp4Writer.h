#pragma once
// H.264 in MP4 through FFmpeg's libraries (libavformat, libavcodec with libx264, libswscale),
// which appear only in Mp4Writer.cpp. 4:2:0 chroma (yuv420p, what every player decodes) needs
// even sizes: an odd width or height is rounded down by one pixel. Colour: BT.709 limited range,
// sRGB transfer, tagged in the stream.

#include <memory>
#include <string>

#include "core/AtomicFile.h"
#include "export/FrameWriter.h"

namespace diaphane::exporting {

struct Mp4Options {
    int width = 640;
    int height = 480;
    double fps = 30.0;
    /// x264 constant rate factor: 0 lossless (in YUV), 18 visually lossless, 23 x264's default.
    int crf = 18;
};

class Mp4Writer : public FrameWriter {
public:
    /// Opens the encoder and a temporary file next to path. Throws diaphane::Error naming path.
    Mp4Writer(const std::string& path, const Mp4Options& options);
    ~Mp4Writer() override;

    void write(const Rgba8Image& frame) override;
    void finish() override;
    int width() const override;
    int height() const override;

    /// The size an MP4 of the requested size gets (even, at least 2).
    static int evenSize(int requested);

private:
    struct Codec;
    std::string path_;
    std::unique_ptr<AtomicFile> file_;
    std::unique_ptr<Codec> codec_;
};

}  // namespace diaphane::exporting
