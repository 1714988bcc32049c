// frameToVoxels (a frame's samples straight into volume voxels, in integer arithmetic where that
// is exact) against what the loader stored before it: frameToScalars' floats, rounded to the
// nearest and clamped to the type as VolumeAssembler stores a float slice. Every sample layout,
// sign, inversion, rescale and output type, over all the values the samples can hold.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "DicomPixels.h"

using namespace diaphane;
using namespace diaphane::io;

namespace {

template <typename T>
T reference(float v) {
    if constexpr (std::is_same_v<T, float>) {
        return v;
    } else {
        const double lo = double(std::numeric_limits<T>::lowest());
        const double hi = double(std::numeric_limits<T>::max());
        return T(std::clamp(double(std::lround(v)), lo, hi));
    }
}

template <typename T>
void expectSame(const DicomFrame& h, const DecodedFrame& d, ScalarType type,
                const std::string& what) {
    const std::size_t n = std::size_t(h.rows) * std::size_t(h.columns);
    std::vector<float> scalars(n);
    frameToScalars(h, d, scalars.data(), what);
    std::vector<T> voxels(n);
    frameToVoxels(h, d, type, reinterpret_cast<std::uint8_t*>(voxels.data()), what);
    std::size_t wrong = 0, first = n;
    for (std::size_t i = 0; i < n; ++i) {
        const T want = reference<T>(scalars[i]);
        if (std::memcmp(&want, &voxels[i], sizeof(T)) != 0) {
            if (first == n) first = i;
            ++wrong;
        }
    }
    EXPECT_EQ(wrong, 0u) << what << ": first at sample " << first << " (float "
                         << (first < n ? scalars[first] : 0.0f) << ", stored "
                         << (first < n ? double(voxels[first]) : 0.0) << ")";
}

// A frame of every sample value of its width (8192 random ones for 32 bits): every stored
// value, with every pattern of the bits around them that 16 bits allow.
DecodedFrame framesOfAllValues(DicomFrame& h, int bytesPerSample, std::mt19937& rng) {
    const std::size_t n = bytesPerSample == 1 ? 256 : bytesPerSample == 2 ? 65536 : 8192;
    h.rows = 1;
    h.columns = int(n);
    DecodedFrame d;
    d.bytesPerSample = bytesPerSample;
    d.bitsStored = h.bitsStored;
    d.photometric = h.photometric;
    d.bytes.resize(n * std::size_t(bytesPerSample));
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t v = bytesPerSample == 4 ? std::uint32_t(rng()) : std::uint32_t(i);
        std::memcpy(&d.bytes[i * std::size_t(bytesPerSample)], &v, std::size_t(bytesPerSample));
    }
    return d;
}

DicomFrame monochrome(int allocated, int stored, int high, double slope, double intercept) {
    DicomFrame h;
    h.bitsAllocated = allocated;
    h.bitsStored = stored;
    h.highBit = high;
    h.photometric = "MONOCHROME2";
    h.slope = slope;
    h.intercept = intercept;
    return h;
}

}  // namespace

TEST(DicomVoxels, FrameToVoxelsStoresWhatTheFloatSliceStored) {
    std::mt19937 rng(7);
    const struct {
        double slope, intercept;
    } rescales[] = {{1, 0},     {1, -1024}, {1, -1000}, {2, -2048},         {-1, 100},
                    {1, 40000}, {3, 1e6},   {0.5, -10}, {1.0000001, -1024}, {2.5e-3, 0}};
    const ScalarType types[] = {ScalarType::UInt8, ScalarType::Int16, ScalarType::UInt16,
                                ScalarType::Float32};
    int cases = 0;
    for (const int bytesPerSample : {1, 2, 4}) {
        const int allocated = bytesPerSample * 8;
        for (const int stored : {1, 7, 8, 12, 13, 15, 16, 24, 31, 32}) {
            if (stored > allocated) continue;
            for (const int high : {stored - 1, allocated - 1}) {
                for (const int sign : {0, 1}) {
                    for (const char* photometric : {"MONOCHROME2", "MONOCHROME1"}) {
                        for (const auto& r : rescales) {
                            DicomFrame h =
                                monochrome(allocated, stored, high, r.slope, r.intercept);
                            h.pixelRepresentation = sign;
                            h.photometric = photometric;
                            const DecodedFrame d = framesOfAllValues(h, bytesPerSample, rng);
                            const std::string what =
                                std::to_string(allocated) + "/" + std::to_string(stored) + "/" +
                                std::to_string(high) + (sign ? " signed " : " unsigned ") +
                                photometric + " * " + std::to_string(r.slope) + " + " +
                                std::to_string(r.intercept);
                            for (const ScalarType t : types) {
                                const std::string w =
                                    what + " as " + std::string(scalarTypeName(t));
                                switch (t) {
                                    case ScalarType::UInt8:
                                        expectSame<std::uint8_t>(h, d, t, w);
                                        break;
                                    case ScalarType::Int16:
                                        expectSame<std::int16_t>(h, d, t, w);
                                        break;
                                    case ScalarType::UInt16:
                                        expectSame<std::uint16_t>(h, d, t, w);
                                        break;
                                    default:
                                        expectSame<float>(h, d, t, w);
                                        break;
                                }
                                ++cases;
                            }
                        }
                    }
                }
            }
        }
    }
    EXPECT_GT(cases, 1000);
}

TEST(DicomVoxels, BitPlanesAndJpeg2000PrecisionAndViews) {
    // 1-bit data: one byte per pixel, 0 or 1.
    DicomFrame h = monochrome(1, 1, 0, 200, 10);
    h.rows = 4;
    h.columns = 4;
    DecodedFrame bits;
    bits.bitsStored = 1;
    bits.bytes = {0, 1, 1, 0, 1, 1, 1, 0, 0, 0, 1, 0, 1, 0, 1, 1};
    expectSame<std::uint8_t>(h, bits, ScalarType::UInt8, "bit plane");
    expectSame<std::int16_t>(h, bits, ScalarType::Int16, "bit plane");
    // JPEG 2000 with a wider codestream than BitsStored: values at bit 0, not at HighBit.
    DicomFrame j = monochrome(16, 12, 11, 1, -1024);
    std::mt19937 rng(3);
    DecodedFrame wide = framesOfAllValues(j, 2, rng);
    wide.bitsStored = 16;
    expectSame<std::int16_t>(j, wide, ScalarType::Int16, "J2K 16 bits for BitsStored 12");
    expectSame<std::uint16_t>(j, wide, ScalarType::UInt16, "J2K 16 bits for BitsStored 12");
    // The samples seen through a view (uncompressed pixel data read in place) give the same.
    DecodedFrame view = wide;
    view.view = wide.bytes.data();
    view.viewSize = wide.bytes.size();
    view.bytes.clear();
    std::vector<std::int16_t> a(65536), b(65536);
    frameToVoxels(j, wide, ScalarType::Int16, reinterpret_cast<std::uint8_t*>(a.data()), "own");
    frameToVoxels(j, view, ScalarType::Int16, reinterpret_cast<std::uint8_t*>(b.data()), "view");
    EXPECT_EQ(a, b);
    // Too few samples: refused, naming the frame.
    DecodedFrame shortFrame = wide;
    shortFrame.bytes.resize(100);
    EXPECT_THROW(frameToVoxels(j, shortFrame, ScalarType::Int16,
                               reinterpret_cast<std::uint8_t*>(a.data()), "short"),
                 std::exception);
}

TEST(DicomVoxels, InPlaceConversionGivesTheSameVoxels) {
    // The loader reads 16-bit samples into their int16 slice and converts them there: the frame
    // views its own output.
    std::mt19937 rng(11);
    for (const int sign : {0, 1}) {
        for (const char* photometric : {"MONOCHROME2", "MONOCHROME1"}) {
            for (const double slope : {1.0, 2.0, 0.5}) {
                DicomFrame h = monochrome(16, 12, 11, slope, -1024);
                h.pixelRepresentation = sign;
                h.photometric = photometric;
                const DecodedFrame d = framesOfAllValues(h, 2, rng);
                for (const ScalarType t : {ScalarType::Int16, ScalarType::UInt16}) {
                    std::vector<std::uint8_t> apart(d.bytes.size());
                    frameToVoxels(h, d, t, apart.data(), "apart");
                    std::vector<std::uint8_t> same = d.bytes;
                    DecodedFrame view = d;
                    view.bytes.clear();
                    view.view = same.data();
                    view.viewSize = same.size();
                    frameToVoxels(h, view, t, same.data(), "in place");
                    EXPECT_EQ(same, apart) << photometric << " signed " << sign << " slope "
                                           << slope << " as " << scalarTypeName(t);
                }
            }
        }
    }
}
