#pragma once
// Encapsulated (compressed) DICOM pixel data as DCMTK holds it: which fragments make up each
// frame, one frame's fragments joined into a stream, and the checks made on a stream before a
// decoder sees it. Internal to diaphane_io, like DicomFile.cpp, the only other user of DCMTK
// types.

// DCMTK needs its configuration header first.
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

class DcmPixelData;
class DcmPixelSequence;

namespace diaphane::io {

/// The pixel sequence (fragments) of encapsulated pixel data; throws naming path.
DcmPixelSequence* pixelSequence(DcmPixelData* pixelData, E_TransferSyntax xfer,
                                const std::string& path);

/// Each frame's fragments as index ranges [first, last) of the sequence (item 0 is the basic
/// offset table), from the offset table, one fragment per frame, or JPEG 2000 start markers.
std::vector<std::pair<unsigned, unsigned>> frameFragments(DcmPixelSequence* seq, int frames,
                                                          const std::string& path);

/// One frame's fragments [range.first, range.second) joined into one stream of at most
/// maxBytes (plus 1 MiB of slack for headers).
std::vector<std::uint8_t> frameStream(DcmPixelSequence* seq, std::pair<unsigned, unsigned> range,
                                      std::size_t maxBytes, const std::string& path,
                                      const std::string& codec);

/// Whether a baseline/extended JPEG stream holds YCbCr although it may be labelled RGB.
bool jpegStreamIsYcbcr(const std::uint8_t* d, std::size_t n);

/// Refuses JPEG fragments that DCMTK's decoder would hang on (a TEM marker before the frame
/// header); throws naming path.
void checkJpegFragments(DcmPixelSequence* seq, const std::string& path);

/// 1-bit pixels, packed least significant bit first, to one byte per pixel.
std::vector<std::uint8_t> unpackBits(const std::uint8_t* packed, std::uint64_t pixels);

}  // namespace diaphane::io
