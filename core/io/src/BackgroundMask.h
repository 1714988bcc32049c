#pragma once
// The embedding background of a colour cryosection (blue gel, black surround, film border,
// grey scale and labels) versus the body, per slice.
//
// Body pixels are warm (red dominates blue: muscle, fat, lung, bone all are), the gel is blue,
// the surround is dark or neutral. The largest warm connected region is the body; other warm
// regions are kept when gel surrounds them (looking 3 to 12 pixels past the skin edge), or,
// without gel, when they are large. That drops a yellow label or a colour chart lying outside
// the gel. Holes inside kept regions (dark lungs, airways) stay with the body, except gel.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace diaphane::io {

struct BackgroundMaskResult {
    std::vector<std::uint8_t> background;  ///< 1 = background, per pixel
    std::size_t backgroundPixels = 0;
    int bodyRegions = 0;
};

/// rgb: width * height * 3 bytes, row-major.
BackgroundMaskResult maskBackground(const std::uint8_t* rgb, int width, int height);

/// Whether a pixel is embedding gel (blue-dominant).
bool isGel(std::uint8_t r, std::uint8_t g, std::uint8_t b);
/// Whether a pixel looks like tissue (warm: red above blue, not too dark).
bool isTissue(std::uint8_t r, std::uint8_t g, std::uint8_t b);

}  // namespace diaphane::io
