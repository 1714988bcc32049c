#include "DicomPixels.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/Error.h"

namespace diaphane::io {
namespace {

bool isInteger(double v) { return std::abs(v - std::round(v)) < 1e-6; }

std::uint32_t rawSample(const DecodedFrame& d, std::size_t i) {
    switch (d.bytesPerSample) {
        case 1:
            return d.bytes[i];
        case 2: {
            std::uint16_t v;
            std::memcpy(&v, &d.bytes[i * 2], 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, &d.bytes[i * 4], 4);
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

void frameToScalars(const DicomFrame& h, const DecodedFrame& d, float* out,
                    const std::string& subject) {
    const std::size_t n = std::size_t(h.rows) * std::size_t(h.columns);
    if (h.bitsAllocated == 1) {
        if (d.bytes.size() < n) throw Error(subject, "decoded frame is too short");
        for (std::size_t i = 0; i < n; ++i) out[i] = float(d.bytes[i] * h.slope + h.intercept);
        return;
    }
    if (d.bytes.size() < n * std::size_t(d.bytesPerSample)) {
        throw Error(subject, "decoded frame is too short");
    }
    const int bits = std::clamp(d.bitsStored, 1, 32);
    // Stored bits sit at HighBit; JPEG 2000 values are already aligned at bit 0.
    const int shift = d.bitsStored == h.bitsStored ? std::max(0, h.highBit + 1 - h.bitsStored) : 0;
    const std::uint32_t mask = bits >= 32 ? 0xFFFFFFFFu : ((1u << bits) - 1u);
    const bool isSigned = h.pixelRepresentation == 1;
    const bool invert = h.photometric == "MONOCHROME1";
    double lo, hi;
    DicomFrame range = h;
    range.bitsStored = bits;
    storedRange(range, lo, hi);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t raw = (rawSample(d, i) >> shift) & mask;
        double v;
        if (isSigned && bits < 32 && (raw >> (bits - 1)) & 1u) {
            v = double(raw) - std::ldexp(1.0, bits);
        } else if (isSigned && bits == 32) {
            v = double(std::int32_t(raw));
        } else {
            v = double(raw);
        }
        if (invert) v = lo + hi - v;
        out[i] = float(v * h.slope + h.intercept);
    }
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
        if (d.bytes.size() < n * 2 * std::size_t(bps))
            throw Error(subject, "decoded frame is too short");
        for (std::size_t r = 0; r < rows; ++r)
            for (std::size_t x = 0; x < w; ++x) {
                const std::size_t pair = (r * w + x) / 2 * 4;
                const double y = sample(pair + ((r * w + x) & 1));
                toRgb(y, sample(pair + 2), sample(pair + 3), out + (r * w + x) * 3);
            }
        return;
    }
    if (d.bytes.size() < n * 3 * std::size_t(bps))
        throw Error(subject, "decoded frame is too short");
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
