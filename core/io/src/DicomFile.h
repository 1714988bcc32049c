#pragma once
// Reading DICOM files through DCMTK: headers into DicomFrame records, pixel data of selected
// frames into host-order sample buffers (RLE by DicomRle, JPEG and JPEG-LS through DCMTK's
// codecs and JPEG 2000 through OpenJPEG), text as UTF-8 (DicomText). DCMTK types stay inside
// DicomFile.cpp, DicomText.* and DicomFragments.*.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "DicomFrame.h"

namespace diaphane::io {

/// Quiets DCMTK's own log and registers its JPEG and JPEG-LS decoders; once per process.
void initDcmtk();

/// Whether the first bytes of a file look like DICOM: "DICM" at offset 128, or a dataset that
/// starts with a group 0002 or 0008 tag (files without a preamble).
bool looksLikeDicom(const std::string& prefix);

/// A DICOM file as DCMTK parsed it (values over 4 KiB, the pixel data, still in the file), kept
/// from readDicomHeader for decodeDicomFrames so that a load parses each file once. Defined in
/// DicomFile.cpp: no DCMTK types here.
struct ParsedDicom;
struct ParsedDicomDeleter {
    void operator()(ParsedDicom* p) const;
};
using ParsedDicomPtr = std::unique_ptr<ParsedDicom, ParsedDicomDeleter>;

struct DicomHeader {
    std::vector<DicomFrame> frames;  ///< empty when the file holds no image
    std::string notImage;            ///< why it is not an image (e.g. "an RTPLAN object")
    /// The parsed file, with keepParsed, for a sound image file; else null.
    ParsedDicomPtr parsed;
};

/// Throws diaphane::Error naming the file when it is not a readable DICOM file. A file whose
/// header reads but whose pixel data does not gives frames with DicomFrame::damaged set.
/// prefix: the file's first 256 bytes, when the caller has read them already.
DicomHeader readDicomHeader(const std::string& path, bool keepParsed = false,
                            const std::string* prefix = nullptr);

/// One decoded frame: samples in host byte order, 1, 2 or 4 bytes each (1-bit data unpacked
/// to one byte per pixel), interleaved unless planarConfiguration is 1. They are in bytes, or,
/// for uncompressed data that needs no change, in the file's pixel data that view points to
/// (valid during the sink's call only).
struct DecodedFrame {
    std::vector<std::uint8_t> bytes;
    const std::uint8_t* view = nullptr;
    std::size_t viewSize = 0;
    const std::uint8_t* data() const { return view ? view : bytes.data(); }
    std::size_t size() const { return view ? viewSize : bytes.size(); }
    int bytesPerSample = 1;
    std::string photometric;  ///< after decompression (a JPEG decoder turns YBR into RGB)
    int planarConfiguration = 0;
    int bitsStored = 0;             ///< may exceed the header's for JPEG 2000 streams that do
    bool chromaSubsampled = false;  ///< uncompressed YBR_FULL_422: Y Y Cb Cr per pixel pair
};

/// Refuses a file whose frames are larger than maxFrameBytes, or whose uncompressed pixel data
/// is shorter than its header declares, from the header alone (before anything is allocated).
void checkPixelData(const DicomFrame& header, std::size_t maxFrameBytes);

/// Decodes the given frames (indices within the file) in increasing order and hands each to
/// sink. A frame larger than maxFrameBytes is refused before decoding. Throws diaphane::Error
/// naming the file and the frame. With parsed (readDicomHeader's of this path), the file is not
/// parsed again; it and the pixel data it read are freed on return. With place, uncompressed
/// samples already in host byte order are read from the file into the buffer place(frame,
/// bytes) returns (the frame's slice of a volume; null: not there), and the decoded frame views
/// that buffer (the sink may convert them in place).
void decodeDicomFrames(
    const std::string& path, std::vector<int> frames, std::size_t maxFrameBytes,
    const std::function<void(int frame, DecodedFrame& decoded)>& sink, ParsedDicomPtr parsed = {},
    const std::function<std::uint8_t*(int frame, std::size_t bytes)>& place = {});

}  // namespace diaphane::io
