#include "DicomFragments.h"

#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>

#include <cstring>

#include "core/Error.h"

namespace diaphane::io {
namespace {

// DCMTK 3.6.7 walks the markers of each JPEG fragment for the sample precision before it
// decodes (DJCodecDecoder::scanJpegDataForBitDepth) and never moves past a TEM marker (FF01):
// a stream with one before its frame header hangs the loader (found by fuzz_dicom). This walk
// visits at least every marker DCMTK's does and refuses such a stream first.
void checkJpegMarkers(const std::uint8_t* d, std::size_t n, const std::string& path) {
    std::size_t i = 0;
    while (d && i + 4 < n && d[i] == 0xFF) {
        const std::uint8_t m = d[i + 1];
        if (m == 0x01) {
            throw Error(path,
                        "JPEG stream has a TEM marker before its frame header "
                        "(not decodable by DCMTK)");
        }
        const bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
        if (sof) return;
        if ((m >= 0xD0 && m <= 0xD9) || m == 0xFF) {
            i += m == 0xFF ? 1 : 2;  // standalone markers; FF fill bytes
            continue;
        }
        i += 2 + (std::size_t(d[i + 2]) << 8 | d[i + 3]);
    }
}

}  // namespace

std::vector<std::pair<unsigned, unsigned>> frameFragments(DcmPixelSequence* seq, int frames,
                                                          const std::string& path) {
    const unsigned items = seq->card();
    if (items < 2) throw Error(path, "encapsulated pixel data has no fragments");
    std::vector<std::pair<unsigned, unsigned>> out;
    if (frames == 1) {
        out.push_back({1, items});
        return out;
    }
    // Basic offset table: byte offsets of each frame's first fragment, counted from the first
    // fragment's item tag (each item is 8 bytes of tag and length, then its value).
    DcmPixelItem* table = nullptr;
    Uint8* tdata = nullptr;
    if (seq->getItem(table, 0).good() && table->getLength() == Uint32(4 * frames) &&
        table->getUint8Array(tdata).good() && tdata) {
        std::vector<std::uint64_t> start(items, 0);
        std::uint64_t pos = 0;
        for (unsigned i = 1; i < items; ++i) {
            start[i] = pos;
            DcmPixelItem* it = nullptr;
            if (seq->getItem(it, i).bad()) throw Error(path, "broken pixel sequence");
            pos += 8 + it->getLength();
        }
        for (int k = 0; k < frames; ++k) {
            const std::uint32_t a =
                std::uint32_t(tdata[4 * k]) | std::uint32_t(tdata[4 * k + 1]) << 8 |
                std::uint32_t(tdata[4 * k + 2]) << 16 | std::uint32_t(tdata[4 * k + 3]) << 24;
            unsigned i = 1;
            while (i < items && start[i] < a) ++i;
            if (i >= items || start[i] != a)
                throw Error(path, "basic offset table does not match the fragments");
            if (!out.empty()) out.back().second = i;
            out.push_back({i, items});
        }
        for (std::size_t k = 1; k < out.size(); ++k) {
            if (out[k].first <= out[k - 1].first)
                throw Error(path, "basic offset table is not increasing");
        }
        return out;
    }
    if (items - 1 == unsigned(frames)) {
        for (unsigned i = 1; i < items; ++i) out.push_back({i, i + 1});
        return out;
    }
    // No table and several fragments per frame: a frame starts with a J2K codestream marker.
    for (unsigned i = 1; i < items; ++i) {
        DcmPixelItem* it = nullptr;
        Uint8* d = nullptr;
        if (seq->getItem(it, i).bad() || it->getUint8Array(d).bad())
            throw Error(path, "broken pixel sequence");
        const bool starts = d && it->getLength() >= 4 && d[0] == 0xFF && d[1] == 0x4F &&
                            d[2] == 0xFF && d[3] == 0x51;
        if (starts || out.empty()) {
            if (!out.empty()) out.back().second = i;
            out.push_back({i, items});
        }
    }
    if (int(out.size()) != frames) {
        throw Error(path, "cannot tell the " + std::to_string(frames) + " frames apart in " +
                              std::to_string(items - 1) + " fragments");
    }
    return out;
}

// Whether a baseline/extended JPEG stream holds YCbCr: a JFIF marker, an Adobe marker with a
// colour transform, or subsampled chroma (RGB is never subsampled). Some writers (GDCM) label
// such streams RGB; DCMTK then leaves them unconverted.
bool jpegStreamIsYcbcr(const std::uint8_t* d, std::size_t n) {
    if (n < 4 || d[0] != 0xFF || d[1] != 0xD8) return false;
    std::size_t i = 2;
    while (i + 4 <= n && d[i] == 0xFF) {
        const std::uint8_t m = d[i + 1];
        const std::size_t len = std::size_t(d[i + 2]) << 8 | d[i + 3];
        if (len < 2 || i + 2 + len > n) return false;
        const std::uint8_t* p = d + i + 4;
        if (m == 0xE0 && len >= 7 && std::memcmp(p, "JFIF", 4) == 0) return true;
        if (m == 0xEE && len >= 14 && std::memcmp(p, "Adobe", 5) == 0) return p[11] != 0;
        if ((m == 0xC0 || m == 0xC1 || m == 0xC2) && len >= 8 + 9 && p[5] == 3) {
            return p[7] != p[10] || p[7] != p[13];  // sampling factors of the three components
        }
        if (m == 0xDA) return false;
        i += 2 + len;
    }
    return false;
}

// The pixel sequence (fragments) of encapsulated pixel data.
DcmPixelSequence* pixelSequence(DcmPixelData* pixelData, E_TransferSyntax xfer,
                                const std::string& path) {
    DcmPixelSequence* seq = nullptr;
    if (pixelData->getEncapsulatedRepresentation(xfer, nullptr, seq).bad() || !seq)
        throw Error(path, "cannot access the compressed pixel fragments");
    return seq;
}

// One frame's fragments [range.first, range.second) joined into one stream of at most
// maxBytes (plus 1 MiB of slack for headers).
std::vector<std::uint8_t> frameStream(DcmPixelSequence* seq, std::pair<unsigned, unsigned> range,
                                      std::size_t maxBytes, const std::string& path,
                                      const std::string& codec) {
    std::vector<std::uint8_t> stream;
    for (unsigned i = range.first; i < range.second; ++i) {
        DcmPixelItem* it = nullptr;
        Uint8* d = nullptr;
        if (seq->getItem(it, i).bad() || it->getUint8Array(d).bad())
            throw Error(path, "broken " + codec + " fragment");
        if (d) stream.insert(stream.end(), d, d + it->getLength());
        if (stream.size() > maxBytes + (1u << 20))
            throw Error(path, codec + " frame is larger than the memory budget allows");
    }
    return stream;
}

// 1-bit pixels, packed least significant bit first, to one byte per pixel.
std::vector<std::uint8_t> unpackBits(const std::uint8_t* packed, std::uint64_t pixels) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(pixels));
    for (std::uint64_t p = 0; p < pixels; ++p)
        out[std::size_t(p)] = (packed[p >> 3] >> (p & 7)) & 1;
    return out;
}

void checkJpegFragments(DcmPixelSequence* seq, const std::string& path) {
    for (unsigned long i = 1; i < seq->card(); ++i) {
        DcmPixelItem* it = nullptr;
        Uint8* bytes = nullptr;
        if (seq->getItem(it, i).good() && it->getUint8Array(bytes).good())
            checkJpegMarkers(bytes, it->getLength(), path);
    }
}

}  // namespace diaphane::io
