#include "DicomPixels.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/Error.h"

namespace diaphane::io {
namespace {

bool isInteger(double v) { return std::abs(v - std::round(v)) < 1e-6; }

std::uint32_t rawSample(const DecodedFrame& d, std::size_t i) {
    const std::uint8_t* p = d.data();
    switch (d.bytesPerSample) {
        case 1:
            return p[i];
        case 2: {
            std::uint16_t v;
            std::memcpy(&v, p + i * 2, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p + i * 4, 4);
            return v;
        }
    }
}

std::uint8_t clamp8(double v) { return std::uint8_t(std::clamp(std::lround(v), 0L, 255L)); }

}  // namespace

void storedRange(const DicomFrame& h, double& lo, double& hi) {
    const int bits = std::clamp(h.bitsStored, 1, 32);
    if (h.pixelRepresentation == 1) {
        lo = -std::ldexp(1.0, bits - 1);
        hi = std::ldexp(1.0, bits - 1) - 1.0;
    } else {
        lo = 0.0;
        hi = std::ldexp(1.0, bits) - 1.0;
    }
}

ScalarType chooseDicomType(const std::vector<DicomFrame>& frames, const std::string& subject) {
    const DicomFrame& f0 = frames.front();
    const std::string& pi = f0.photometric;
    if (f0.samplesPerPixel == 3) {
        if (pi == "RGB" || pi == "YBR_FULL" || pi == "YBR_FULL_422" || pi == "YBR_PARTIAL_422" ||
            pi == "YBR_RCT" || pi == "YBR_ICT" || pi == "YBR_PARTIAL_420") {
            return ScalarType::RGB8;
        }
        throw Error(subject, "photometric interpretation " + pi + " is not supported");
    }
    if (pi != "MONOCHROME1" && pi != "MONOCHROME2") {
        throw Error(subject, "photometric interpretation " + pi + " is not supported" +
                                 (pi == "PALETTE COLOR" ? " (palette colour images)" : ""));
    }
    if (f0.bitsAllocated == 1) return ScalarType::UInt8;
    bool integral = true;
    double lo = 0, hi = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const DicomFrame& f = frames[i];
        double a, b;
        storedRange(f, a, b);
        const double x = a * f.slope + f.intercept, y = b * f.slope + f.intercept;
        if (i == 0) {
            lo = std::min(x, y);
            hi = std::max(x, y);
        } else {
            lo = std::min({lo, x, y});
            hi = std::max({hi, x, y});
        }
        integral = integral && isInteger(f.slope) && isInteger(f.intercept);
    }
    if (!integral) return ScalarType::Float32;
    if (f0.bitsAllocated == 8 && lo >= 0 && hi <= 255) return ScalarType::UInt8;
    if (lo >= -32768 && hi <= 32767) return ScalarType::Int16;
    if (lo >= 0 && hi <= 65535) return ScalarType::UInt16;
    return ScalarType::Float32;
}

namespace {

// How stored samples become values: BitsStored at HighBit (JPEG 2000 values at bit 0), the sign,
// MONOCHROME1's inversion about the middle of the stored range, slope and intercept.
struct SampleMap {
    bool bitPlane = false;  // BitsAllocated 1: one byte per pixel, 0 or 1
    int shift = 0;
    std::uint32_t mask = 0;
    int bits = 0;
    bool isSigned = false;
    bool invert = false;
    double lo = 0.0, hi = 0.0;
    double slope = 1.0, intercept = 0.0;

    SampleMap(const DicomFrame& h, const DecodedFrame& d, std::size_t n, const std::string& subject)
        : bitPlane(h.bitsAllocated == 1), slope(h.slope), intercept(h.intercept) {
        const std::size_t need = bitPlane ? n : n * std::size_t(d.bytesPerSample);
        if (d.size() < need) throw Error(subject, "decoded frame is too short");
        if (bitPlane) return;
        bits = std::clamp(d.bitsStored, 1, 32);
        shift = d.bitsStored == h.bitsStored ? std::max(0, h.highBit + 1 - h.bitsStored) : 0;
        mask = bits >= 32 ? 0xFFFFFFFFu : ((1u << bits) - 1u);
        isSigned = h.pixelRepresentation == 1;
        invert = h.photometric == "MONOCHROME1";
        DicomFrame range = h;
        range.bitsStored = bits;
        storedRange(range, lo, hi);
    }

    // The stored value of a raw sample, before rescale.
    double stored(std::uint32_t sample) const {
        const std::uint32_t raw = (sample >> shift) & mask;
        double v;
        if (isSigned && bits < 32 && (raw >> (bits - 1)) & 1u) {
            v = double(raw) - std::ldexp(1.0, bits);
        } else if (isSigned && bits == 32) {
            v = double(std::int32_t(raw));
        } else {
            v = double(raw);
        }
        return invert ? lo + hi - v : v;
    }
    float value(std::uint32_t sample) const {
        return float((bitPlane ? double(sample) : stored(sample)) * slope + intercept);
    }

    // Whether value() is exactly the integer arithmetic of integralValues (integer slope and
    // intercept, every intermediate of it well inside I's range and float's exact integers).
    template <typename I>
    bool integral() const {
        if (slope != std::round(slope) || intercept != std::round(intercept)) return false;
        const double top = bitPlane ? 1.0 : std::max(std::abs(lo), std::abs(hi));
        const double reach = top * std::abs(slope) + std::abs(intercept);
        return bits < 32 && reach < 0.25 * double(std::numeric_limits<I>::max()) &&
               reach < double(1 << 24);  // below 2^24 float holds the integer exactly
    }
};

template <typename T>
void storeValue(T* out, float v) {
    if constexpr (std::is_same_v<T, float>) {
        *out = v;
    } else {
        // As VolumeAssembler stores a float slice: rounded to the nearest, clamped to T.
        constexpr double lo = double(std::numeric_limits<T>::lowest());
        constexpr double hi = double(std::numeric_limits<T>::max());
        *out = T(std::clamp(double(std::lround(v)), lo, hi));
    }
}

template <typename S>
S sampleAt(const std::uint8_t* bytes, std::size_t i) {
    S s;
    std::memcpy(&s, bytes + i * sizeof(S), sizeof(S));
    return s;
}

// Values of n samples of type S into out (T), in integer arithmetic of type I (the narrowest
// that holds them, so that the loop vectorizes over as many lanes as it can), one expression
// without branches: the sign extended by (x ^ s) - s, MONOCHROME1's inversion folded into the
// slope and intercept.
template <typename S, typename T, typename I, bool InPlace>
void integralValues(const SampleMap& m, const std::uint8_t* source, T* out, std::size_t n) {
    // In place (samples and voxels of one size in one buffer): one pointer, so that the compiler
    // sees each voxel replace its own sample and vectorizes without an overlap check.
    const std::uint8_t* src = InPlace ? reinterpret_cast<const std::uint8_t*>(out) : source;
    const auto shift = unsigned(m.bitPlane ? 0 : m.shift);
    const auto mask = I(m.bitPlane ? 0xFFFFFFFFu : m.mask);
    const I sign = m.isSigned && !m.bitPlane ? I(I(1) << (m.bits - 1)) : I(0);
    const I flip = I(m.lo + m.hi);
    const bool invert = m.invert && !m.bitPlane;
    // (flip - v) * slope + intercept = v * -slope + (flip * slope + intercept)
    const auto slope = I(invert ? -m.slope : m.slope);
    const auto intercept = I(invert ? double(flip) * m.slope + m.intercept : m.intercept);
    // T's range within I's (the values are within I's: integral<I>).
    using Wide = std::int64_t;
    const Wide tlo = std::is_same_v<T, float> ? std::numeric_limits<Wide>::lowest()
                                              : Wide(std::numeric_limits<T>::lowest());
    const Wide thi = std::is_same_v<T, float> ? std::numeric_limits<Wide>::max()
                                              : Wide(std::numeric_limits<T>::max());
    const I lo = I(std::max<Wide>(tlo, std::numeric_limits<I>::lowest()));
    const I hi = I(std::min<Wide>(thi, std::numeric_limits<I>::max()));
    for (std::size_t i = 0; i < n; ++i) {
        const I v = I((I(I(sampleAt<S>(src, i) >> shift) & mask) ^ sign) - sign);
        out[i] = T(std::clamp(I(v * slope + intercept), lo, hi));
    }
}

// integralValues in the narrowest exact integer type; false where none is exact.
template <typename S, typename T, bool InPlace>
bool integralIfExact(const SampleMap& m, const std::uint8_t* bytes, T* out, std::size_t n) {
    if (m.integral<std::int16_t>()) {
        integralValues<S, T, std::int16_t, InPlace>(m, bytes, out, n);
    } else if (m.integral<std::int32_t>()) {
        integralValues<S, T, std::int32_t, InPlace>(m, bytes, out, n);
    } else if (m.integral<std::int64_t>()) {
        integralValues<S, T, std::int64_t, InPlace>(m, bytes, out, n);
    } else {
        return false;
    }
    return true;
}

template <typename S, typename T>
void valuesOf(const SampleMap& m, const std::uint8_t* bytes, T* out, std::size_t n) {
    if constexpr (sizeof(S) == sizeof(T)) {
        if (static_cast<const void*>(bytes) == static_cast<const void*>(out) &&
            integralIfExact<S, T, true>(m, bytes, out, n))
            return;
    }
    if (integralIfExact<S, T, false>(m, bytes, out, n)) return;
    // Voxel i is written after sample i is read: also in place when their sizes are equal.
    for (std::size_t i = 0; i < n; ++i) storeValue(out + i, m.value(sampleAt<S>(bytes, i)));
}

template <typename T>
void valuesOf(const SampleMap& m, const DecodedFrame& d, T* out, std::size_t n) {
    if (m.bitPlane || d.bytesPerSample == 1) return valuesOf<std::uint8_t>(m, d.data(), out, n);
    if (d.bytesPerSample == 2) return valuesOf<std::uint16_t>(m, d.data(), out, n);
    return valuesOf<std::uint32_t>(m, d.data(), out, n);
}

}  // namespace

void frameToScalars(const DicomFrame& h, const DecodedFrame& d, float* out,
                    const std::string& subject) {
    const std::size_t n = std::size_t(h.rows) * std::size_t(h.columns);
    const SampleMap m(h, d, n, subject);
    const std::uint8_t* bytes = d.data();
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t sample = m.bitPlane ? bytes[i] : rawSample(d, i);
        out[i] = m.value(sample);
    }
}

void frameToVoxels(const DicomFrame& h, const DecodedFrame& d, ScalarType type, std::uint8_t* out,
                   const std::string& subject) {
    const std::size_t n = std::size_t(h.rows) * std::size_t(h.columns);
    const SampleMap m(h, d, n, subject);
    switch (type) {
        case ScalarType::UInt8:
            return valuesOf(m, d, out, n);
        case ScalarType::Int16:
            return valuesOf(m, d, reinterpret_cast<std::int16_t*>(out), n);
        case ScalarType::UInt16:
            return valuesOf(m, d, reinterpret_cast<std::uint16_t*>(out), n);
        case ScalarType::Float32:
            return valuesOf(m, d, reinterpret_cast<float*>(out), n);
        case ScalarType::RGB8:
            break;
    }
    throw Error(subject, "a colour frame has no scalar voxels");
}

void frameToRgb(const DicomFrame& h, const DecodedFrame& d, std::uint8_t* out,
                const std::string& subject) {
    const std::size_t w = std::size_t(h.columns), rows = std::size_t(h.rows), n = w * rows;
    const int bps = d.bytesPerSample;
    const int down = (bps - 1) * 8;  // keep the top 8 bits of wider samples
    auto sample = [&](std::size_t i) { return double(rawSample(d, i) >> down); };
    const std::string& pi = d.photometric;
    const bool partial = pi == "YBR_PARTIAL_422" || pi == "YBR_PARTIAL_420";
    const bool ybr = pi.rfind("YBR_", 0) == 0 && pi != "YBR_RCT" && pi != "YBR_ICT";
    auto toRgb = [&](double y, double cb, double cr, std::uint8_t* p) {
        if (!ybr) {
            p[0] = clamp8(y), p[1] = clamp8(cb), p[2] = clamp8(cr);
            return;
        }
        if (partial)
            y = (y - 16.0) * 255.0 / 219.0, cb = (cb - 128.0) * 255.0 / 224.0,
            cr = (cr - 128.0) * 255.0 / 224.0;
        else
            cb -= 128.0, cr -= 128.0;
        // ITU-R BT.601 full range, as DICOM PS3.3 C.7.6.3.1.2 defines YBR_FULL.
        p[0] = clamp8(y + 1.402 * cr);
        p[1] = clamp8(y - 0.344136 * cb - 0.714136 * cr);
        p[2] = clamp8(y + 1.772 * cb);
    };
    if (d.chromaSubsampled) {
        // Y0 Y1 Cb Cr for each pair of pixels along a row.
        if (d.size() < n * 2 * std::size_t(bps)) throw Error(subject, "decoded frame is too short");
        for (std::size_t r = 0; r < rows; ++r)
            for (std::size_t x = 0; x < w; ++x) {
                const std::size_t pair = (r * w + x) / 2 * 4;
                const double y = sample(pair + ((r * w + x) & 1));
                toRgb(y, sample(pair + 2), sample(pair + 3), out + (r * w + x) * 3);
            }
        return;
    }
    if (d.size() < n * 3 * std::size_t(bps)) throw Error(subject, "decoded frame is too short");
    for (std::size_t i = 0; i < n; ++i) {
        double c[3];
        for (int k = 0; k < 3; ++k) {
            c[k] = d.planarConfiguration == 1 ? sample(std::size_t(k) * n + i)
                                              : sample(i * 3 + std::size_t(k));
        }
        toRgb(c[0], c[1], c[2], out + i * 3);
    }
}

}  // namespace diaphane::io
