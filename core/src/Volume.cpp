#include "core/Volume.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/Error.h"

namespace diaphane {
namespace {

template <typename T>
T loadAs(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

template <typename T>
void storeAs(std::uint8_t* p, T v) {
    std::memcpy(p, &v, sizeof(T));
}

float luma(const std::uint8_t* p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

}  // namespace

std::size_t Volume::checkedVoxelCount(glm::ivec3 dims, std::size_t bytesPerVoxel,
                                      std::size_t maxBytes) {
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0) {
        throw Error("volume dimensions " + std::to_string(dims.x) + "x" + std::to_string(dims.y) +
                    "x" + std::to_string(dims.z) + " must all be positive");
    }
    std::size_t count = 1;
    for (int a = 0; a < 3; ++a) {
        const auto d = std::size_t(dims[a]);
        if (count > std::numeric_limits<std::size_t>::max() / d) {
            throw Error("volume dimensions overflow the address space");
        }
        count *= d;
    }
    if (count > maxBytes / bytesPerVoxel) {
        throw Error("volume of " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                    std::to_string(dims.z) + " voxels needs more than the " +
                    std::to_string(maxBytes >> 20) + " MiB allowed");
    }
    return count;
}

Volume::Volume(glm::ivec3 dims, ScalarType type, std::size_t maxBytes) : dims_(dims), type_(type) {
    const std::size_t count = checkedVoxelCount(dims, bytesPerVoxel(type), maxBytes);
    data_ = std::make_shared<Bytes>(count * bytesPerVoxel(type), std::uint8_t(0));
}

Volume::Volume(glm::ivec3 dims, ScalarType type, std::size_t maxBytes, Uninitialized)
    : dims_(dims), type_(type) {
    const std::size_t count = checkedVoxelCount(dims, bytesPerVoxel(type), maxBytes);
    data_ = std::make_shared<Bytes>(count * bytesPerVoxel(type));
}

std::uint8_t* Volume::bytes() {
    if (!data_) return nullptr;
    // use_count() is exact enough here: only this volume can make it rise from 1.
    if (data_.use_count() > 1) data_ = std::make_shared<Bytes>(*data_);
    return data_->data();
}

void Volume::setSpacing(glm::dvec3 spacing) {
    for (int a = 0; a < 3; ++a) {
        if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a])) {
            throw Error("voxel spacing must be positive and finite");
        }
    }
    spacing_ = spacing;
}

void Volume::setDirection(const glm::dmat3& direction) {
    for (int a = 0; a < 3; ++a) {
        const double len = glm::length(direction[a]);
        if (!(std::abs(len - 1.0) < 1e-3)) throw Error("direction cosines must be unit vectors");
    }
    if (std::abs(glm::determinant(direction)) < 1e-3) {
        throw Error("direction cosines are degenerate");
    }
    direction_ = direction;
}

glm::dmat4 Volume::worldFromVoxel() const {
    glm::dmat4 m(1.0);
    for (int a = 0; a < 3; ++a) m[a] = glm::dvec4(direction_[a] * spacing_[a], 0.0);
    m[3] = glm::dvec4(origin_, 1.0);
    return m;
}

glm::dmat4 Volume::voxelFromWorld() const { return glm::inverse(worldFromVoxel()); }

glm::dvec3 Volume::worldFromVoxel(glm::dvec3 voxel) const {
    return origin_ + direction_ * (spacing_ * voxel);
}

glm::dvec3 Volume::voxelFromWorld(glm::dvec3 world) const {
    // The inverse, not the transpose: a gantry-tilted series has axes that are not orthogonal.
    return (glm::inverse(direction_) * (world - origin_)) / spacing_;
}

float Volume::scalarAt(std::size_t idx) const {
    const std::uint8_t* p = data_->data() + idx * bytesPerVoxel(type_);
    switch (type_) {
        case ScalarType::UInt8:
            return float(*p);
        case ScalarType::Int16:
            return float(loadAs<std::int16_t>(p));
        case ScalarType::UInt16:
            return float(loadAs<std::uint16_t>(p));
        case ScalarType::Float32:
            return loadAs<float>(p);
        case ScalarType::RGB8:
            return luma(p);
    }
    return 0.0f;
}

void Volume::setScalar(int i, int j, int k, float value) {
    std::uint8_t* p = bytes() + index(i, j, k) * bytesPerVoxel(type_);
    auto clampTo = [value](double lo, double hi) {
        return std::clamp(double(std::lround(value)), lo, hi);
    };
    switch (type_) {
        case ScalarType::UInt8:
            *p = std::uint8_t(clampTo(0, 255));
            break;
        case ScalarType::Int16:
            storeAs(p, std::int16_t(clampTo(-32768, 32767)));
            break;
        case ScalarType::UInt16:
            storeAs(p, std::uint16_t(clampTo(0, 65535)));
            break;
        case ScalarType::Float32:
            storeAs(p, value);
            break;
        case ScalarType::RGB8: {
            const auto g = std::uint8_t(clampTo(0, 255));
            p[0] = p[1] = p[2] = g;
            break;
        }
    }
}

glm::u8vec3 Volume::color(int i, int j, int k) const {
    const std::size_t idx = index(i, j, k);
    if (type_ == ScalarType::RGB8) {
        const std::uint8_t* p = data_->data() + idx * 3;
        return {p[0], p[1], p[2]};
    }
    const auto g = std::uint8_t(std::clamp(scalarAt(idx), 0.0f, 255.0f));
    return {g, g, g};
}

void Volume::setColor(int i, int j, int k, glm::u8vec3 rgb) {
    if (type_ != ScalarType::RGB8) {
        setScalar(i, j, k, luma(&rgb.x));
        return;
    }
    std::uint8_t* p = bytes() + index(i, j, k) * 3;
    p[0] = rgb.x;
    p[1] = rgb.y;
    p[2] = rgb.z;
}

namespace {

struct Corner {
    std::size_t idx[8];
    float w[8];
};

// The eight voxels around a continuous coordinate, clamped to the grid, with trilinear weights.
Corner corners(glm::ivec3 dims, glm::vec3 v) {
    Corner c{};
    int i0[3], i1[3];
    float f[3];
    for (int a = 0; a < 3; ++a) {
        const float x = std::clamp(v[a], 0.0f, float(dims[a] - 1));
        const int lo = std::min(int(std::floor(x)), dims[a] - 1);
        i0[a] = lo;
        i1[a] = std::min(lo + 1, dims[a] - 1);
        f[a] = x - float(lo);
    }
    int n = 0;
    for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
                const int i = dx ? i1[0] : i0[0];
                const int j = dy ? i1[1] : i0[1];
                const int k = dz ? i1[2] : i0[2];
                c.idx[n] = (std::size_t(k) * dims.y + j) * dims.x + i;
                c.w[n] = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
                ++n;
            }
    return c;
}

}  // namespace

float Volume::sampleLinear(glm::vec3 voxel) const {
    if (empty()) return 0.0f;
    const Corner c = corners(dims_, voxel);
    float sum = 0.0f;
    for (int n = 0; n < 8; ++n) {
        if (c.w[n] != 0.0f) sum += c.w[n] * scalarAt(c.idx[n]);
    }
    return sum;
}

float Volume::sampleNearest(glm::vec3 voxel) const {
    if (empty()) return 0.0f;
    int idx[3];
    for (int a = 0; a < 3; ++a) {
        idx[a] = std::clamp(int(std::lround(voxel[a])), 0, dims_[a] - 1);
    }
    return scalar(idx[0], idx[1], idx[2]);
}

float Volume::sampleLinearWorld(glm::dvec3 world) const {
    return sampleLinear(glm::vec3(voxelFromWorld(world)));
}

float Volume::sampleNearestWorld(glm::dvec3 world) const {
    return sampleNearest(glm::vec3(voxelFromWorld(world)));
}

glm::vec3 Volume::sampleColorLinear(glm::vec3 voxel) const {
    if (empty()) return glm::vec3(0.0f);
    if (type_ != ScalarType::RGB8) return glm::vec3(sampleLinear(voxel));
    const Corner c = corners(dims_, voxel);
    glm::vec3 sum(0.0f);
    for (int n = 0; n < 8; ++n) {
        const std::uint8_t* p = data_->data() + c.idx[n] * 3;
        sum += c.w[n] * glm::vec3(p[0], p[1], p[2]);
    }
    return sum;
}

glm::vec3 Volume::gradientVoxel(int i, int j, int k) const {
    glm::vec3 g(0.0f);
    const int ijk[3] = {i, j, k};
    for (int a = 0; a < 3; ++a) {
        int lo[3] = {i, j, k}, hi[3] = {i, j, k};
        lo[a] = std::max(ijk[a] - 1, 0);
        hi[a] = std::min(ijk[a] + 1, dims_[a] - 1);
        const int span = hi[a] - lo[a];
        if (span == 0) continue;
        const float d = scalar(hi[0], hi[1], hi[2]) - scalar(lo[0], lo[1], lo[2]);
        g[a] = d / float(span * spacing_[a]);
    }
    return g;
}

glm::vec3 Volume::gradientAt(glm::vec3 voxel) const {
    glm::vec3 g(0.0f);
    for (int a = 0; a < 3; ++a) {
        if (dims_[a] < 2) continue;
        glm::vec3 lo = voxel, hi = voxel;
        lo[a] -= 1.0f;
        hi[a] += 1.0f;
        g[a] = (sampleLinear(hi) - sampleLinear(lo)) / float(2.0 * spacing_[a]);
    }
    return g;
}

namespace {

// Minimum and maximum of n integer voxels, in their own type (a loop that vectorizes).
template <typename T>
glm::dvec2 integerRange(const std::uint8_t* bytes, std::size_t n) {
    T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
    for (std::size_t i = 0; i < n; ++i) {
        const T v = loadAs<T>(bytes + i * sizeof(T));
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    return {double(lo), double(hi)};
}

}  // namespace

glm::dvec2 Volume::valueRange() const {
    const std::size_t n = empty() ? 0 : voxelCount();
    if (n == 0) return glm::dvec2(0.0);
    switch (type_) {
        case ScalarType::UInt8:
            return integerRange<std::uint8_t>(bytes(), n);
        case ScalarType::Int16:
            return integerRange<std::int16_t>(bytes(), n);
        case ScalarType::UInt16:
            return integerRange<std::uint16_t>(bytes(), n);
        case ScalarType::Float32:
        case ScalarType::RGB8:
            break;
    }
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (std::size_t idx = 0; idx < n; ++idx) {
        const double v = scalarAt(idx);
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo > hi) return glm::dvec2(0.0);
    return {lo, hi};
}

Histogram Volume::histogram(int bins) const {
    const glm::dvec2 r = valueRange();
    return histogram(bins, r.x, r.y);
}

Histogram Volume::histogram(int bins, double lower, double upper) const {
    Histogram h;
    h.lower = lower;
    h.upper = upper;
    h.counts.assign(std::size_t(std::max(bins, 1)), 0);
    const std::size_t n = empty() ? 0 : voxelCount();
    const double width = (upper - lower) / double(h.counts.size());
    const int last = int(h.counts.size()) - 1;
    for (std::size_t idx = 0; idx < n; ++idx) {
        const double v = scalarAt(idx);
        if (!std::isfinite(v) || v < lower || v > upper) continue;
        const int bin = width > 0.0 ? std::min(int((v - lower) / width), last) : 0;
        ++h.counts[std::size_t(bin)];
    }
    return h;
}

}  // namespace diaphane
