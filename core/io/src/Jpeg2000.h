#pragma once
// JPEG 2000 decoding (DICOM transfer syntaxes 1.2.840.10008.1.2.4.90/.91) through OpenJPEG,
// from memory, with the image size checked against what the DICOM header declares before any
// pixel memory is allocated.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace diaphane::io {

struct Jpeg2000Image {
    int width = 0;
    int height = 0;
    int components = 0;
    int precision = 0;  ///< bits per sample in the codestream
    bool isSigned = false;
    /// Samples, component-interleaved (pixel-major), as decoded.
    std::vector<std::int32_t> samples;
};

/// Decodes a J2K codestream or JP2 file. Throws diaphane::Error naming `subject` when the
/// data is corrupt or its size differs from expectWidth x expectHeight x expectComponents.
Jpeg2000Image decodeJpeg2000(const std::uint8_t* data, std::size_t size, int expectWidth,
                             int expectHeight, int expectComponents, const std::string& subject);

}  // namespace diaphane::io
