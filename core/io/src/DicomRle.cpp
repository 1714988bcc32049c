#include "DicomRle.h"

#include <array>
#include <bit>

#include "core/Error.h"

namespace diaphane::io {
namespace {

constexpr std::size_t kHeaderBytes = 64;
constexpr int kMaxSegments = 15;

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}

// PackBits: a header byte n in 0..127 copies the next n + 1 bytes; n in -127..-1 repeats the
// next byte 1 - n times; -128 does nothing. Writes every `stride`th byte of out, starting at out.
// Returns the number of bytes written (at most count); stops at the end of the input.
std::size_t unpackSegment(const std::uint8_t* in, std::size_t size, std::uint8_t* out,
                          std::size_t count, std::size_t stride) {
    std::size_t i = 0, written = 0;
    while (i < size && written < count) {
        const int n = int(static_cast<std::int8_t>(in[i++]));
        if (n >= 0) {
            const std::size_t run = std::size_t(n) + 1;
            if (run > size - i) break;  // literal run past the end of the segment
            for (std::size_t k = 0; k < run && written < count; ++k)
                out[(written++) * stride] = in[i + k];
            i += run;
        } else if (n != -128) {
            if (i >= size) break;
            const std::uint8_t v = in[i++];
            const std::size_t run = std::size_t(1 - n);
            for (std::size_t k = 0; k < run && written < count; ++k) out[(written++) * stride] = v;
        }
    }
    return written;
}

}  // namespace

std::vector<std::uint8_t> decodeDicomRle(const std::uint8_t* data, std::size_t size,
                                         std::size_t pixelCount, int samplesPerPixel,
                                         int bytesPerSample, const std::string& subject) {
    if (samplesPerPixel < 1 || bytesPerSample < 1 || bytesPerSample > 4)
        throw Error(subject, "RLE: unsupported sample layout");
    if (size < kHeaderBytes || !data) {
        throw Error(subject, "RLE data is shorter than its 64-byte header (" +
                                 std::to_string(size) + " bytes)");
    }
    const std::uint32_t segments = le32(data);
    const std::uint32_t expected = std::uint32_t(samplesPerPixel * bytesPerSample);
    if (segments != expected || segments > kMaxSegments) {
        throw Error(subject, "RLE header declares " + std::to_string(segments) +
                                 " segments, the image needs " + std::to_string(expected));
    }
    std::array<std::size_t, kMaxSegments + 1> offset{};
    for (std::uint32_t s = 0; s < segments; ++s) {
        offset[s] = le32(data + 4 + 4 * s);
        if (offset[s] < kHeaderBytes || offset[s] > size || (s > 0 && offset[s] < offset[s - 1])) {
            throw Error(subject, "RLE segment " + std::to_string(s + 1) + " starts at offset " +
                                     std::to_string(offset[s]) + ", outside the " +
                                     std::to_string(size) + "-byte frame data");
        }
    }
    offset[segments] = size;

    const std::size_t samplesPerFrame = pixelCount * std::size_t(samplesPerPixel);
    std::vector<std::uint8_t> out(samplesPerFrame * std::size_t(bytesPerSample));
    const std::size_t stride = std::size_t(samplesPerPixel * bytesPerSample);
    for (std::uint32_t s = 0; s < segments; ++s) {
        // Segments run sample by sample, most significant byte first.
        const int sample = int(s) / bytesPerSample;
        const int significance = bytesPerSample - 1 - int(s) % bytesPerSample;
        const int byteInSample = std::endian::native == std::endian::little
                                     ? significance
                                     : bytesPerSample - 1 - significance;
        std::uint8_t* first = out.data() + std::size_t(sample * bytesPerSample + byteInSample);
        const std::size_t got =
            unpackSegment(data + offset[s], offset[s + 1] - offset[s], first, pixelCount, stride);
        if (got < pixelCount) {
            throw Error(subject, "RLE segment " + std::to_string(s + 1) + " decodes to " +
                                     std::to_string(got) + " bytes, the image needs " +
                                     std::to_string(pixelCount));
        }
    }
    return out;
}

}  // namespace diaphane::io
