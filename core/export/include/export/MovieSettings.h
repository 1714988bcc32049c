#pragma once

#include <string>

namespace diaphane::exporting {

enum class MovieFormat {
    Mp4,          ///< H.264 in MP4 (Mp4Writer)
    PngSequence,  ///< a folder of frame-NNNNN.png (PngSequenceWriter)
};

/// What a movie export writes.
struct MovieSettings {
    MovieFormat format = MovieFormat::Mp4;
    std::string out;  ///< the MP4 file or the PNG folder
    int width = 640;  ///< pixels (MP4: rounded down to even)
    int height = 480;
    double fps = 30.0;
    int frames = 0;  ///< how many; 0: duration x fps (+1 for a keyframe path, to end on the key)
    int crf = 18;    ///< MP4 quality (x264 constant rate factor)
};

}  // namespace diaphane::exporting
