#include "RawPayload.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/Error.h"

namespace diaphane::io {

std::size_t elementSize(ElementType t) {
    switch (t) {
        case ElementType::Int8:
        case ElementType::UInt8:
            return 1;
        case ElementType::Int16:
        case ElementType::UInt16:
            return 2;
        case ElementType::Int32:
        case ElementType::UInt32:
        case ElementType::Float32:
            return 4;
        case ElementType::Int64:
        case ElementType::UInt64:
        case ElementType::Float64:
            return 8;
    }
    return 1;
}

std::string_view elementTypeName(ElementType t) {
    switch (t) {
        case ElementType::Int8:
            return "int8";
        case ElementType::UInt8:
            return "uint8";
        case ElementType::Int16:
            return "int16";
        case ElementType::UInt16:
            return "uint16";
        case ElementType::Int32:
            return "int32";
        case ElementType::UInt32:
            return "uint32";
        case ElementType::Int64:
            return "int64";
        case ElementType::UInt64:
            return "uint64";
        case ElementType::Float32:
            return "float32";
        case ElementType::Float64:
            return "float64";
    }
    return "?";
}

std::optional<ElementType> elementTypeFromName(std::string_view name) {
    for (ElementType t :
         {ElementType::Int8, ElementType::UInt8, ElementType::Int16, ElementType::UInt16,
          ElementType::Int32, ElementType::UInt32, ElementType::Int64, ElementType::UInt64,
          ElementType::Float32, ElementType::Float64}) {
        if (elementTypeName(t) == name) return t;
    }
    if (name == "float") return ElementType::Float32;
    if (name == "double") return ElementType::Float64;
    return std::nullopt;
}

std::uint64_t RawPayload::sliceBytes() const {
    return std::uint64_t(dims.x) * std::uint64_t(dims.y) * std::uint64_t(components) *
           elementSize(element);
}

std::uint64_t RawPayload::totalBytes() const { return sliceBytes() * std::uint64_t(dims.z); }

namespace {

bool isInteger(double v) { return std::isfinite(v) && std::abs(v - std::round(v)) < 1e-9; }

// Range of the stored element type.
void elementRange(ElementType t, double& lo, double& hi) {
    switch (t) {
        case ElementType::Int8:
            lo = -128, hi = 127;
            return;
        case ElementType::UInt8:
            lo = 0, hi = 255;
            return;
        case ElementType::Int16:
            lo = -32768, hi = 32767;
            return;
        case ElementType::UInt16:
            lo = 0, hi = 65535;
            return;
        default:
            lo = -HUGE_VAL, hi = HUGE_VAL;
    }
}

template <typename T>
double loadElement(const std::uint8_t* p, bool swap) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return double(v);
}

double loadValue(ElementType t, const std::uint8_t* p, bool swap) {
    switch (t) {
        case ElementType::Int8:
            return double(std::int8_t(*p));
        case ElementType::UInt8:
            return double(*p);
        case ElementType::Int16:
            return loadElement<std::int16_t>(p, swap);
        case ElementType::UInt16:
            return loadElement<std::uint16_t>(p, swap);
        case ElementType::Int32:
            return loadElement<std::int32_t>(p, swap);
        case ElementType::UInt32:
            return loadElement<std::uint32_t>(p, swap);
        case ElementType::Int64:
            return loadElement<std::int64_t>(p, swap);
        case ElementType::UInt64:
            return loadElement<std::uint64_t>(p, swap);
        case ElementType::Float32:
            return loadElement<float>(p, swap);
        case ElementType::Float64:
            return loadElement<double>(p, swap);
    }
    return 0.0;
}

constexpr bool kHostBigEndian = false;  // Debian amd64/arm64: little endian
static_assert(sizeof(float) == 4 && sizeof(double) == 8);

// Whitespace/comma-separated numbers from a byte source.
class AsciiNumbers {
public:
    explicit AsciiNumbers(ByteSource& src) : src_(src), buf_(1 << 16) {}
    double next() {
        std::string token;
        for (;;) {
            if (pos_ == len_) {
                len_ = src_.readSome(buf_.data(), buf_.size());
                pos_ = 0;
                if (len_ == 0) break;
            }
            const char c = char(buf_[pos_]);
            if (std::isspace((unsigned char)c) || c == ',') {
                ++pos_;
                if (!token.empty()) break;
                continue;
            }
            if (token.size() > 64) throw Error(src_.subject(), "ASCII data holds a bad number");
            token.push_back(c);
            ++pos_;
        }
        if (token.empty()) throw Error(src_.subject(), "ASCII data ends early");
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end != token.c_str() + token.size()) {
            throw Error(src_.subject(), "ASCII data holds '" + token + "', not a number");
        }
        return v;
    }

private:
    ByteSource& src_;
    std::vector<std::uint8_t> buf_;
    std::size_t pos_ = 0, len_ = 0;
};

}  // namespace

void checkPayloadSize(const RawPayload& p, const std::string& subject) {
    std::uint64_t n = elementSize(p.element);
    for (const std::uint64_t f :
         {std::uint64_t(std::max(p.components, 1)), std::uint64_t(std::max(p.dims.x, 1)),
          std::uint64_t(std::max(p.dims.y, 1)), std::uint64_t(std::max(p.dims.z, 1))}) {
        if (__builtin_mul_overflow(n, f, &n)) {
            throw Error(subject, "declared size " + std::to_string(p.dims.x) + "x" +
                                     std::to_string(p.dims.y) + "x" + std::to_string(p.dims.z) +
                                     " overflows the address space");
        }
    }
}

ScalarType storageTypeFor(const RawPayload& p, const std::string& subject) {
    if (p.components == 3 || p.components == 4) {
        if (p.element != ElementType::UInt8) {
            throw Error(subject, "colour voxels must be 8-bit unsigned, not " +
                                     std::string(elementTypeName(p.element)));
        }
        return ScalarType::RGB8;
    }
    if (p.components != 1) {
        throw Error(subject, std::to_string(p.components) +
                                 "-component voxels are not supported (scalar or RGB only)");
    }
    if (!std::isfinite(p.slope) || !std::isfinite(p.intercept) || p.slope == 0.0) {
        throw Error(subject, "invalid value scaling (slope " + std::to_string(p.slope) +
                                 ", intercept " + std::to_string(p.intercept) + ")");
    }
    double lo, hi;
    elementRange(p.element, lo, hi);
    if (!std::isfinite(lo) || !isInteger(p.slope) || !isInteger(p.intercept)) {
        return ScalarType::Float32;
    }
    const double a = lo * p.slope + p.intercept, b = hi * p.slope + p.intercept;
    lo = std::min(a, b);
    hi = std::max(a, b);
    if (p.element == ElementType::UInt8 && lo >= 0 && hi <= 255) return ScalarType::UInt8;
    if (lo >= -32768 && hi <= 32767) return ScalarType::Int16;
    if (lo >= 0 && hi <= 65535) return ScalarType::UInt16;
    return ScalarType::Float32;
}

void readPayload(ByteSource& source, const RawPayload& p, VolumeAssembler& assembler,
                 Progress& progress, std::vector<std::string>& warnings) {
    const std::size_t voxels = std::size_t(p.dims.x) * std::size_t(p.dims.y);
    const std::size_t esize = elementSize(p.element);
    const bool swap = p.bigEndian != kHostBigEndian;
    const bool color = assembler.type() == ScalarType::RGB8;
    const std::size_t values = voxels * std::size_t(p.components);
    std::vector<std::uint8_t> raw(p.ascii ? 0 : values * esize);
    std::vector<float> scalars(color ? 0 : voxels);
    std::vector<std::uint8_t> rgb(color ? voxels * 3 : 0);
    std::vector<double> parsed(p.ascii ? values : 0);
    std::unique_ptr<AsciiNumbers> ascii;
    if (p.ascii) ascii = std::make_unique<AsciiNumbers>(source);
    bool precisionLost = false;
    const bool wide = esize >= 4 && p.element != ElementType::Float32;

    // Stored values that are the volume's as they are (8- and 16-bit integers, no rescale) are
    // read straight into their slice of the volume where it is kept as it is, and put in host
    // byte order there: what the float slice below would have stored, without it.
    const bool sameType =
        (p.element == ElementType::UInt8 && assembler.type() == ScalarType::UInt8) ||
        (p.element == ElementType::Int16 && assembler.type() == ScalarType::Int16) ||
        (p.element == ElementType::UInt16 && assembler.type() == ScalarType::UInt16);
    const bool inPlace =
        sameType && !p.ascii && p.components == 1 && p.slope == 1.0 && p.intercept == 0.0;

    progress.beginStage("reading voxels", 0.95, std::size_t(p.dims.z));
    for (int k = 0; k < p.dims.z; ++k) {
        std::uint8_t* direct = inPlace ? assembler.sliceBytes(k) : nullptr;
        try {
            if (!p.ascii) {
                if (assembler.wantsSlice(k))
                    source.read(direct ? direct : raw.data(), raw.size());
                else
                    source.skip(raw.size());
            }
        } catch (const DataEndsEarly& e) {
            // Short of the whole payload, not of this slice: the caller names the header.
            throw DataEndsEarly(e.subject(), e.reason(),
                                e.shortBytes() + std::uint64_t(p.dims.z - 1 - k) * raw.size());
        }
        if (!assembler.wantsSlice(k) && !p.ascii) {
            progress.step();
            continue;
        }
        if (direct) {
            if (swap && esize == 2) {
                for (std::size_t i = 0; i + 1 < raw.size(); i += 2)
                    std::swap(direct[i], direct[i + 1]);
            }
            assembler.sliceStored(k);
            progress.step();
            continue;
        }
        if (p.ascii) {
            for (double& v : parsed) v = ascii->next();
            if (!assembler.wantsSlice(k)) {
                progress.step();
                continue;
            }
        }
        auto value = [&](std::size_t n) {
            return p.ascii ? parsed[n] : loadValue(p.element, raw.data() + n * esize, swap);
        };
        if (color) {
            for (std::size_t v = 0; v < voxels; ++v)
                for (int c = 0; c < 3; ++c) {
                    const double x = value(v * std::size_t(p.components) + std::size_t(c));
                    rgb[v * 3 + std::size_t(c)] = std::uint8_t(std::clamp(x, 0.0, 255.0));
                }
            assembler.addColorSlice(k, rgb.data());
        } else {
            for (std::size_t v = 0; v < voxels; ++v) {
                const double x = value(v) * p.slope + p.intercept;
                if (wide && std::abs(x) > 16777216.0 && std::isfinite(x)) precisionLost = true;
                scalars[v] = float(x);
            }
            assembler.addSlice(k, scalars.data());
        }
        progress.step();
    }
    if (precisionLost) {
        warnings.push_back(std::string(elementTypeName(p.element)) +
                           " values beyond +-16777216 were rounded to float32 precision");
    }
}

}  // namespace diaphane::io
