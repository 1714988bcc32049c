// The DICOM RLE decoder (PS3.5 Annex G) on hand-made segments: byte order and interleaving of
// the decoded samples, and a clear error, never an out-of-bounds read, for every kind of
// malformed header or segment.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "DicomRle.h"
#include "core/Error.h"

namespace diaphane::io {
namespace {

using Bytes = std::vector<std::uint8_t>;

// A 64-byte RLE header for the given segments followed by the segments themselves.
Bytes frame(const std::vector<Bytes>& segments) {
    Bytes out(64, 0);
    const auto put = [&](std::size_t at, std::uint32_t v) {
        for (int b = 0; b < 4; ++b) out[at + std::size_t(b)] = std::uint8_t(v >> (8 * b));
    };
    put(0, std::uint32_t(segments.size()));
    std::uint32_t offset = 64;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        put(4 + 4 * s, offset);
        offset += std::uint32_t(segments[s].size());
    }
    for (const Bytes& s : segments) out.insert(out.end(), s.begin(), s.end());
    return out;
}

Bytes decode(const Bytes& data, std::size_t pixels, int samples, int bytes) {
    return decodeDicomRle(data.data(), data.size(), pixels, samples, bytes, "test.dcm");
}

std::string errorOf(const Bytes& data, std::size_t pixels, int samples, int bytes) {
    try {
        (void)decode(data, pixels, samples, bytes);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(DicomRle, LiteralAndReplicateRuns) {
    // 2 literal bytes (header 1), then 3 x 7 (header -2), then a no-op (-128), then 1 literal.
    const Bytes seg = {0x01, 10, 20, 0xFE, 7, 0x80, 0x00, 99};
    EXPECT_EQ(decode(frame({seg}), 6, 1, 1), (Bytes{10, 20, 7, 7, 7, 99}));
}

TEST(DicomRle, SixteenBitSamplesComeOutInHostOrder) {
    // Most significant bytes first, then least significant: values 0x0102 and 0xA0B0.
    const Bytes out = decode(frame({{0x01, 0x01, 0xA0}, {0x01, 0x02, 0xB0}}), 2, 1, 2);
    ASSERT_EQ(out.size(), 4u);
    std::uint16_t v[2];
    std::memcpy(v, out.data(), 4);
    EXPECT_EQ(v[0], 0x0102);
    EXPECT_EQ(v[1], 0xA0B0);
}

TEST(DicomRle, ColourPlanesAreInterleaved) {
    // Red, green and blue planes of two pixels come out as R G B R G B.
    const Bytes out = decode(frame({{0x01, 1, 2}, {0x01, 3, 4}, {0xFF, 5}}), 2, 3, 1);
    EXPECT_EQ(out, (Bytes{1, 3, 5, 2, 4, 5}));
}

TEST(DicomRle, PaddingAfterTheLastPixelIsIgnored) {
    // Encoders pad segments to an even length; a run may also overshoot the frame.
    EXPECT_EQ(decode(frame({{0xFC, 9, 0x00}}), 3, 1, 1), (Bytes{9, 9, 9}));
}

TEST(DicomRle, MalformedDataIsRefusedWithAReason) {
    const Bytes good = frame({{0x01, 1, 2}});
    EXPECT_NE(errorOf(Bytes(good.begin(), good.begin() + 40), 2, 1, 1).find("64-byte header"),
              std::string::npos);
    // Two segments where a mono 8-bit image needs one, and sixteen.
    EXPECT_NE(errorOf(frame({{0x01, 1, 2}, {0x01, 1, 2}}), 2, 1, 1).find("declares 2 segments"),
              std::string::npos);
    Bytes many = good;
    many[0] = 16;
    EXPECT_NE(errorOf(many, 2, 4, 4).find("declares 16 segments"), std::string::npos);
    // A segment offset inside the header, past the end, and offsets out of order.
    for (std::uint32_t bad : {0u, 63u, 1000u, 0xFFFFFFFFu}) {
        Bytes b = good;
        for (int k = 0; k < 4; ++k) b[4 + std::size_t(k)] = std::uint8_t(bad >> (8 * k));
        EXPECT_NE(errorOf(b, 2, 1, 1).find("segment 1 starts at offset"), std::string::npos) << bad;
    }
    Bytes swapped = frame({{0x01, 1, 2}, {0x01, 3, 4}});
    std::swap_ranges(swapped.begin() + 4, swapped.begin() + 8, swapped.begin() + 8);
    EXPECT_NE(errorOf(swapped, 2, 1, 2).find("segment 2 starts at offset"), std::string::npos);
    // Too few pixels, a literal run that crosses the end, a replicate run without its byte.
    EXPECT_NE(errorOf(good, 3, 1, 1).find("decodes to 2 bytes, the image needs 3"),
              std::string::npos);
    EXPECT_NE(errorOf(frame({{0x05, 1, 2}}), 2, 1, 1).find("decodes to 0 bytes"),
              std::string::npos);
    EXPECT_NE(errorOf(frame({{0x00, 1, 0xFE}}), 3, 1, 1).find("decodes to 1 bytes"),
              std::string::npos);
    // An empty last segment.
    EXPECT_NE(errorOf(frame({{0x01, 1, 2}, {}}), 2, 1, 2).find("segment 2 decodes to 0"),
              std::string::npos);
    // Every message names the file.
    EXPECT_NE(errorOf(good, 3, 1, 1).find("test.dcm"), std::string::npos);
}

TEST(DicomRle, EveryTruncationOfAValidFrameIsAnError) {
    // R: 1 2 3 then 4 x4 (one past the frame); G: 5 then 6 x5; B: 7 x7 (one past).
    const Bytes full = frame({{0x02, 1, 2, 3, 0xFD, 4}, {0x00, 5, 0xFC, 6}, {0xFA, 7}});
    EXPECT_EQ(decode(full, 6, 3, 1), (Bytes{1, 5, 7, 2, 6, 7, 3, 6, 7, 4, 6, 7, 4, 6, 7, 4, 6, 7}));
    // Cut anywhere, the header, an offset or the last segment's run no longer fits.
    for (std::size_t n = 0; n < full.size(); ++n) {
        const Bytes part(full.begin(), full.begin() + std::ptrdiff_t(n));
        EXPECT_THROW((void)decode(part, 6, 3, 1), Error) << n << " bytes";
    }
}

}  // namespace
}  // namespace diaphane::io
