#pragma once
// Decodes a movie with FFmpeg's libraries, independently of the exporter, to check what a
// player would see: codec, pixel format, size, frame rate, frame count and the frames' RGB.

#include <string>
#include <vector>

#include "core/Image.h"

namespace diaphane::test {

struct DecodedMovie {
    std::string codec;        ///< "h264"
    std::string pixelFormat;  ///< "yuv420p"
    int width = 0;
    int height = 0;
    int rateNum = 0;  ///< the stream's average frame rate, a fraction
    int rateDen = 1;
    int frames = 0;                   ///< decoded frames
    std::vector<Rgba8Image> decoded;  ///< the first keepFrames frames, RGBA (alpha 255)
};

/// Throws std::runtime_error when the file cannot be decoded.
DecodedMovie decodeMovie(const std::string& path, int keepFrames = 1);

}  // namespace diaphane::test
