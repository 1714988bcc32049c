#include "VolumeAssembler.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/Error.h"

namespace diaphane::io {
namespace {

std::string dimsText(glm::ivec3 d) {
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

std::string mib(std::size_t bytes) {
    std::ostringstream s;
    s.precision(3);
    s << double(bytes) / double(1 << 20) << " MiB";
    return s.str();
}

// ceil(size / f) per axis, without the overflow of size + f - 1 near INT_MAX.
glm::ivec3 reducedDims(glm::ivec3 size, glm::ivec3 f) {
    return size / f + glm::ivec3(glm::notEqual(size % f, glm::ivec3(0)));
}

// Bytes of a grid, saturating instead of overflowing.
std::size_t bytesOf(glm::ivec3 d, std::size_t bpv) {
    const double b = double(d.x) * double(d.y) * double(d.z) * double(bpv);
    if (b >= double(std::numeric_limits<std::size_t>::max())) {
        return std::numeric_limits<std::size_t>::max();
    }
    return std::size_t(d.x) * std::size_t(d.y) * std::size_t(d.z) * bpv;
}

template <typename T>
void storeRow(std::uint8_t* dst, const float* src, int n, double lo, double hi) {
    for (int i = 0; i < n; ++i) {
        const double v = std::clamp(double(std::lround(src[i])), lo, hi);
        const T t = T(v);
        std::memcpy(dst + std::size_t(i) * sizeof(T), &t, sizeof(T));
    }
}

}  // namespace

AssemblyPlan planAssembly(const SourceGrid& grid, ScalarType type, const AssemblyOptions& options,
                          const std::string& subject) {
    return planAssembly(grid, bytesPerVoxel(type), std::string(scalarTypeName(type)), options,
                        subject);
}

AssemblyPlan planAssembly(const SourceGrid& grid, std::size_t bpv, const std::string& typeName,
                          const AssemblyOptions& options, const std::string& subject) {
    try {
        Volume::checkedVoxelCount(grid.dims, bpv, std::numeric_limits<std::size_t>::max());
    } catch (const Error& e) {
        throw Error(subject, e.reason());
    }
    AssemblyPlan plan;
    plan.box = {glm::ivec3(0), grid.dims};
    if (options.roi) {
        const VoxelBox& r = *options.roi;
        if (r.empty() || glm::any(glm::lessThan(r.begin, glm::ivec3(0))) ||
            glm::any(glm::greaterThan(r.end, grid.dims))) {
            throw Error(subject, "region of interest [" + dimsText(r.begin) + ", " +
                                     dimsText(r.end) + ") is empty or outside the " +
                                     dimsText(grid.dims) + " volume");
        }
        plan.box = r;
        plan.messages.push_back("cropped to the region of interest: voxels " + dimsText(r.begin) +
                                " to " + dimsText(r.end - 1) + " of " + dimsText(grid.dims));
    }
    const glm::ivec3 size = plan.box.size();
    const std::size_t full = bytesOf(size, bpv);
    const std::size_t budget = options.budgetBytes;
    if (options.sink) {
        // Streamed at full resolution: the sink budgets its own buffers.
        plan.targetDims = size;
        return plan;
    }
    if (full > budget) {
        const std::string what = "the " + dimsText(size) + " " + typeName + " volume needs " +
                                 mib(full) + ", more than the " + mib(budget) + " memory budget";
        switch (options.policy) {
            case OverBudget::Refuse:
                throw Error(subject, what);
            case OverBudget::Downsample: {
                glm::ivec3 f(1);
                while (bytesOf(reducedDims(size, f), bpv) > budget) {
                    // Coarsen the axis whose resulting spacing is finest, so the result stays
                    // as isotropic as the data allows.
                    int best = -1;
                    double finest = std::numeric_limits<double>::infinity();
                    for (int a = 0; a < 3; ++a) {
                        if (reducedDims(size, f)[a] <= 1) continue;
                        const double s = grid.spacing[a] * f[a];
                        if (s < finest) {
                            finest = s;
                            best = a;
                        }
                    }
                    if (best < 0) throw Error(subject, what + ", even as a single voxel");
                    ++f[best];
                }
                plan.factor = f;
                std::ostringstream m;
                m << "downsampled by " << f.x << "x" << f.y << "x" << f.z << " (box filter) to "
                  << dimsText(reducedDims(size, f)) << " because " << what;
                plan.messages.push_back(m.str());
                break;
            }
            case OverBudget::Crop: {
                const std::size_t voxels = budget / bpv;
                if (voxels == 0) throw Error(subject, what);
                glm::ivec3 s = size;
                const double scale = std::cbrt(double(voxels) / (double(s.x) * s.y * s.z));
                for (int a = 0; a < 3; ++a) s[a] = std::max(1, int(std::floor(s[a] * scale)));
                while (bytesOf(s, bpv) > budget) {
                    int a = 0;
                    for (int b = 1; b < 3; ++b)
                        if (s[b] > s[a]) a = b;
                    --s[a];
                }
                const glm::ivec3 begin = plan.box.begin + (size - s) / 2;
                plan.box = {begin, begin + s};
                plan.messages.push_back("cropped to the centred " + dimsText(s) +
                                        " voxels starting at " + dimsText(begin) + " because " +
                                        what);
                break;
            }
        }
    }
    plan.targetDims = reducedDims(plan.box.size(), plan.factor);
    try {
        Volume::checkedVoxelCount(plan.targetDims, bpv, std::max(budget, bpv));
    } catch (const Error& e) {
        throw Error(subject, e.reason());
    }
    return plan;
}

VolumeAssembler::VolumeAssembler(const SourceGrid& grid, ScalarType type,
                                 const AssemblyOptions& options, std::string subject)
    : grid_(grid),
      type_(type),
      filter_(options.filter),
      subject_(std::move(subject)),
      sink_(options.sink) {
    plan_ = planAssembly(grid, type, options, subject_);
    allocate(options.budgetBytes);
}

VolumeAssembler::VolumeAssembler(const SourceGrid& grid, ScalarType type, const AssemblyPlan& plan,
                                 SampleFilter filter, std::size_t budgetBytes, std::string subject,
                                 SliceSink* sink)
    : grid_(grid),
      type_(type),
      filter_(filter),
      subject_(std::move(subject)),
      plan_(plan),
      sink_(sink) {
    allocate(budgetBytes);
}

void VolumeAssembler::allocate(std::size_t budgetBytes) {
    const SourceGrid& grid = grid_;
    channels_ = type_ == ScalarType::RGB8 ? 3 : 1;
    // Every reader hands over whole source slices as floats: one slice must fit the budget
    // too, or a small file declaring a huge slice costs that much before its data runs out
    // (found by fuzz_nrrd: a 480 MB slice buffer under a 64 MiB budget).
    const std::size_t sliceBytes = std::size_t(grid.dims.x) * std::size_t(grid.dims.y) *
                                   sizeof(float) * std::size_t(channels_);
    if (sliceBytes > std::max(budgetBytes, std::size_t(1) << 20)) {
        throw Error(subject_, "one " + std::to_string(grid.dims.x) + "x" +
                                  std::to_string(grid.dims.y) + " slice needs " + mib(sliceBytes) +
                                  " to read, more than the " + mib(budgetBytes) + " memory budget");
    }
    try {
        // Unset voxels: finish() refuses a volume until every target slice was stored.
        volume_ = sink_ ? std::make_shared<Volume>()
                        : std::make_shared<Volume>(plan_.targetDims, type_,
                                                   std::max(budgetBytes, bytesPerVoxel(type_)),
                                                   Volume::Uninitialized{});
        volume_->setSpacing(grid.spacing * glm::dvec3(plan_.factor));
        volume_->setDirection(grid.direction);
        glm::dvec3 first = glm::dvec3(plan_.box.begin);
        for (int a = 0; a < 3; ++a) {
            // Box filter: the centre of the first box; nearest: the voxel that is kept.
            first[a] += filter_ == SampleFilter::Box ? 0.5 * (plan_.factor[a] - 1)
                                                     : double((plan_.factor[a] - 1) / 2);
        }
        volume_->setOrigin(grid.origin + grid.direction * (grid.spacing * first));
    } catch (const Error& e) {
        throw Error(subject_, e.reason());
    } catch (const std::bad_alloc&) {
        throw Error(subject_, "out of memory allocating " + dimsText(plan_.targetDims) + " voxels");
    }
    const int tz = plan_.targetDims.z;
    finished_.assign(std::size_t(tz), 0);
    if (sink_) {
        if (plan_.factor != glm::ivec3(1))
            throw Error(subject_, "a streamed volume is not reduced");
        sink_->begin(grid_, plan_.box, type_);
        return;
    }
    voxels_ = volume_->bytes();
    acc_.resize(std::size_t(tz));
    locks_ = std::make_unique<std::mutex[]>(std::size_t(tz));
}

bool VolumeAssembler::wantsSlice(int k) const {
    const int kb = plan_.box.begin.z, ke = plan_.box.end.z, fz = plan_.factor.z;
    if (k < kb || k >= ke) return false;
    if (filter_ == SampleFilter::Box) return true;
    const int kz = (k - kb) / fz;
    const int keep = kb + kz * fz + std::min((fz - 1) / 2, ke - 1 - (kb + kz * fz));
    return k == keep;
}

int VolumeAssembler::expectedSlices(int kz) const {
    if (filter_ == SampleFilter::Nearest) return 1;
    const int first = plan_.box.begin.z + kz * plan_.factor.z;
    return std::min(plan_.factor.z, plan_.box.end.z - first);
}

std::uint8_t* VolumeAssembler::sliceBytes(int k) {
    const glm::ivec3 b = plan_.box.begin, e = plan_.box.end;
    if (sink_ || plan_.factor != glm::ivec3(1) || !wantsSlice(k) || b.x != 0 || b.y != 0 ||
        e.x != grid_.dims.x || e.y != grid_.dims.y)
        return nullptr;
    const std::size_t n = std::size_t(grid_.dims.x) * std::size_t(grid_.dims.y);
    return voxels_ + std::size_t(k - b.z) * n * bytesPerVoxel(type_);
}

void VolumeAssembler::sliceStored(int k) { finished_[std::size_t(k - plan_.box.begin.z)] = 1; }

void VolumeAssembler::addSlice(int k, const float* values) { add(k, values, nullptr); }

void VolumeAssembler::addColorSlice(int k, const std::uint8_t* rgb) { add(k, nullptr, rgb); }

void VolumeAssembler::add(int k, const float* values, const std::uint8_t* rgb) {
    if (!wantsSlice(k)) return;
    if (sink_) {
        if (rgb) {
            sink_->addColorSlice(k, rgb);
        } else {
            sink_->addSlice(k, values);
        }
        finished_[std::size_t(k - plan_.box.begin.z)] = 1;
        return;
    }
    const glm::ivec3 f = plan_.factor;
    const glm::ivec3 b = plan_.box.begin, e = plan_.box.end;
    const int tx = plan_.targetDims.x, ty = plan_.targetDims.y, c = channels_;
    const int kz = (k - b.z) / f.z;
    const std::size_t sx = std::size_t(grid_.dims.x);
    auto sourceAt = [&](int i, int j, int ch) -> float {
        const std::size_t idx = std::size_t(j) * sx + std::size_t(i);
        return rgb ? float(rgb[idx * 3 + std::size_t(ch)]) : values[idx];
    };

    // Reduce this slice in-plane into tx * ty * c sums (or picks).
    std::vector<float> plane(std::size_t(tx) * ty * c);
    for (int y = 0; y < ty; ++y) {
        const int j0 = b.y + y * f.y, j1 = std::min(j0 + f.y, e.y);
        for (int x = 0; x < tx; ++x) {
            const int i0 = b.x + x * f.x, i1 = std::min(i0 + f.x, e.x);
            for (int ch = 0; ch < c; ++ch) {
                float v;
                if (filter_ == SampleFilter::Nearest) {
                    v = sourceAt(std::min(i0 + (f.x - 1) / 2, i1 - 1),
                                 std::min(j0 + (f.y - 1) / 2, j1 - 1), ch);
                } else {
                    double s = 0.0;
                    for (int j = j0; j < j1; ++j)
                        for (int i = i0; i < i1; ++i) s += sourceAt(i, j, ch);
                    v = float(s / double((i1 - i0) * (j1 - j0)));
                }
                plane[(std::size_t(y) * tx + x) * c + ch] = v;
            }
        }
    }

    std::lock_guard<std::mutex> lock(locks_[std::size_t(kz)]);
    const int expected = expectedSlices(kz);
    if (expected == 1) {
        store(kz, plane.data());
        return;
    }
    Accumulator& a = acc_[std::size_t(kz)];
    if (a.sum.empty()) a.sum.assign(plane.size(), 0.0f);
    for (std::size_t n = 0; n < plane.size(); ++n) a.sum[n] += plane[n];
    if (++a.slices == expected) {
        for (float& v : a.sum) v /= float(expected);
        store(kz, a.sum.data());
        a.sum = {};
    }
}

void VolumeAssembler::store(int kz, const float* v) {
    const glm::ivec3 t = plan_.targetDims;
    const std::size_t n = std::size_t(t.x) * t.y;
    std::uint8_t* dst = voxels_ + std::size_t(kz) * n * bytesPerVoxel(type_);
    switch (type_) {
        case ScalarType::UInt8:
            storeRow<std::uint8_t>(dst, v, int(n), 0, 255);
            break;
        case ScalarType::Int16:
            storeRow<std::int16_t>(dst, v, int(n), -32768, 32767);
            break;
        case ScalarType::UInt16:
            storeRow<std::uint16_t>(dst, v, int(n), 0, 65535);
            break;
        case ScalarType::Float32:
            std::memcpy(dst, v, n * sizeof(float));
            break;
        case ScalarType::RGB8:
            storeRow<std::uint8_t>(dst, v, int(n * 3), 0, 255);
            break;
    }
    finished_[std::size_t(kz)] = 1;
}

std::shared_ptr<Volume> VolumeAssembler::finish() {
    const auto missing = std::count(finished_.begin(), finished_.end(), std::uint8_t(0));
    if (missing > 0) {
        throw Error(subject_, "incomplete volume: " + std::to_string(missing) + " of " +
                                  std::to_string(finished_.size()) + " slices were not read");
    }
    return volume_;
}

std::shared_ptr<Volume> compactIntegral(const std::shared_ptr<Volume>& v) {
    if (!v || v->empty() || v->type() != ScalarType::Float32) return v;
    const std::size_t n = v->voxelCount();
    const auto* src = reinterpret_cast<const float*>(v->bytes());
    float lo = 0.0f, hi = 0.0f;
    for (std::size_t i = 0; i < n; ++i) {
        float x;
        std::memcpy(&x, src + i, sizeof x);
        if (!std::isfinite(x)) return v;
        const float r = std::round(x);
        if (i == 0 || r < lo) lo = r;
        if (i == 0 || r > hi) hi = r;
    }
    ScalarType t;
    if (lo >= -32768.0f && hi <= 32767.0f) {
        t = ScalarType::Int16;
    } else if (lo >= 0.0f && hi <= 65535.0f) {
        t = ScalarType::UInt16;
    } else {
        return v;
    }
    auto out = std::make_shared<Volume>(v->dims(), t, std::numeric_limits<std::size_t>::max(),
                                        Volume::Uninitialized{});
    out->setSpacing(v->spacing());
    out->setOrigin(v->origin());
    out->setDirection(v->direction());
    out->description = v->description;
    std::uint8_t* dst = out->bytes();
    for (std::size_t i = 0; i < n; ++i) {
        float x;
        std::memcpy(&x, src + i, sizeof x);
        if (t == ScalarType::Int16) {
            const auto s = std::int16_t(std::lround(x));
            std::memcpy(dst + 2 * i, &s, 2);
        } else {
            const auto s = std::uint16_t(std::lround(x));
            std::memcpy(dst + 2 * i, &s, 2);
        }
    }
    return out;
}

void VolumeAssembler::describe(VolumeMetadata& m) const {
    m.sourceDims = grid_.dims;
    glm::dmat4 w(1.0);
    for (int a = 0; a < 3; ++a) w[a] = glm::dvec4(grid_.direction[a] * grid_.spacing[a], 0.0);
    w[3] = glm::dvec4(grid_.origin, 1.0);
    m.sourceWorldFromVoxel = w;
    m.roi = plan_.box;
    m.downsample = plan_.factor;
    m.warnings.insert(m.warnings.end(), plan_.messages.begin(), plan_.messages.end());
}

}  // namespace diaphane::io
