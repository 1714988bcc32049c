#pragma once
// 2-D images for slice stacks: PNG (libpng), JPEG (libjpeg), TIFF (libtiff) and BMP, decoded
// from memory. Every failure is a diaphane::Error naming the file.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace diaphane::io {

enum class ImageFormat { Png, Jpeg, Tiff, Bmp, Unknown };

/// From the magic bytes.
ImageFormat imageFormatOf(const std::uint8_t* data, std::size_t size);

struct DecodedImage {
    int width = 0;
    int height = 0;
    int channels = 0;  ///< 1 (grey) or 3 (RGB); alpha is dropped, palettes expanded
    int bitDepth = 8;  ///< 8 or 16
    /// Row-major from the top, channels interleaved; 16-bit samples in host order.
    std::vector<std::uint8_t> pixels;
};

struct ImageInfo {
    int width = 0;
    int height = 0;
    int channels = 0;
    int bitDepth = 8;
};

/// Size and type from the header only (no pixels decoded).
ImageInfo probeImage(const std::uint8_t* data, std::size_t size, const std::string& subject);

/// Decodes the image; refuses images of more than maxPixels before allocating them.
DecodedImage decodeImage(const std::uint8_t* data, std::size_t size, const std::string& subject,
                         std::size_t maxPixels);

}  // namespace diaphane::io
