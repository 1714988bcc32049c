#pragma once
// DICOM RLE Lossless (transfer syntax 1.2.840.10008.1.2.5, PS3.5 Annex G), decoded here rather
// than by DCMTK's codec: fuzzing found DCMTK 3.6.7's RLE decoder reading out of bounds on a
// malformed segment table. Every offset and run is checked against the fragment and the
// frame size the header declares.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace diaphane::io {

/// Decodes one frame's RLE data (the concatenated fragments: 64-byte header, then segments)
/// into pixelCount x samplesPerPixel samples of bytesPerSample bytes each, component-interleaved
/// (planar configuration 0) and in host byte order. For 1-bit data pass bytesPerSample 1 and the
/// packed byte count as pixelCount with samplesPerPixel 1. Throws diaphane::Error naming
/// `subject` when the header or a segment is inconsistent or the data ends early.
std::vector<std::uint8_t> decodeDicomRle(const std::uint8_t* data, std::size_t size,
                                         std::size_t pixelCount, int samplesPerPixel,
                                         int bytesPerSample, const std::string& subject);

}  // namespace diaphane::io
