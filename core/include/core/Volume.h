#pragma once
// A 3D image on a regular grid, placed in world space (DICOM patient space, LPS, millimetres).
// Copies share their voxels until one of them writes (copy on write), so a volume placed anew
// (another origin or direction, VolumeAxes) costs no voxel memory.

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "core/Histogram.h"
#include "core/ScalarType.h"
#include "core/VoxelAllocator.h"

namespace diaphane {

class Volume {
public:
    Volume() = default;
    /// Allocates a zero-filled volume. Throws diaphane::Error when a dimension is not positive or
    /// the byte count would overflow or exceed maxBytes.
    Volume(glm::ivec3 dims, ScalarType type, std::size_t maxBytes = kDefaultMaxBytes);
    /// The tag of the constructor that leaves the voxels unset, for a writer that sets every one
    /// of them (a reader): no pass that zero-fills memory only to overwrite it.
    struct Uninitialized {};
    Volume(glm::ivec3 dims, ScalarType type, std::size_t maxBytes, Uninitialized);

    static constexpr std::size_t kDefaultMaxBytes = std::size_t(16) << 30;  // 16 GiB
    /// Voxel count of dims, or throws diaphane::Error when it overflows or is not positive.
    static std::size_t checkedVoxelCount(glm::ivec3 dims, std::size_t bytesPerVoxel,
                                         std::size_t maxBytes = kDefaultMaxBytes);

    glm::ivec3 dims() const { return dims_; }
    ScalarType type() const { return type_; }
    bool isColor() const { return type_ == ScalarType::RGB8; }
    bool empty() const { return byteCount() == 0; }
    std::size_t voxelCount() const { return std::size_t(dims_.x) * dims_.y * dims_.z; }

    /// Millimetres between voxel centres along i, j, k.
    glm::dvec3 spacing() const { return spacing_; }
    void setSpacing(glm::dvec3 spacing);
    /// World position (mm, LPS) of the centre of voxel (0,0,0).
    glm::dvec3 origin() const { return origin_; }
    void setOrigin(glm::dvec3 origin) { origin_ = origin; }
    /// Columns are the unit world directions of the i, j, k axes.
    glm::dmat3 direction() const { return direction_; }
    void setDirection(const glm::dmat3& direction);

    /// worldFromVoxel * (i, j, k, 1) = world position in mm.
    glm::dmat4 worldFromVoxel() const;
    glm::dmat4 voxelFromWorld() const;
    glm::dvec3 worldFromVoxel(glm::dvec3 voxel) const;
    glm::dvec3 voxelFromWorld(glm::dvec3 world) const;

    std::size_t index(int i, int j, int k) const {
        return (std::size_t(k) * dims_.y + j) * dims_.x + i;
    }
    bool contains(int i, int j, int k) const {
        return i >= 0 && j >= 0 && k >= 0 && i < dims_.x && j < dims_.y && k < dims_.z;
    }

    /// Scalar of a voxel; for RGB8 the Rec. 709 luma of the stored (sRGB) bytes, 0..255.
    float scalar(int i, int j, int k) const { return scalarAt(index(i, j, k)); }
    float scalarAt(std::size_t index) const;
    void setScalar(int i, int j, int k, float value);
    /// Colour of an RGB8 voxel (bytes as stored); grey for scalar types.
    glm::u8vec3 color(int i, int j, int k) const;
    void setColor(int i, int j, int k, glm::u8vec3 rgb);

    /// Trilinear interpolation at a continuous voxel coordinate (voxel centres at integers),
    /// clamped to the edge voxels outside the grid. NaN voxels propagate.
    float sampleLinear(glm::vec3 voxel) const;
    float sampleNearest(glm::vec3 voxel) const;
    float sampleLinearWorld(glm::dvec3 world) const;
    float sampleNearestWorld(glm::dvec3 world) const;
    /// Trilinear colour (0..255 per channel), for RGB8 volumes.
    glm::vec3 sampleColorLinear(glm::vec3 voxel) const;
    /// Central-difference gradient of the scalar, per millimetre along the voxel axes (one-sided at
    /// the border). Multiply by direction() for the world-space gradient.
    glm::vec3 gradientVoxel(int i, int j, int k) const;
    /// Gradient at a continuous voxel coordinate, central differences of sampleLinear one voxel
    /// apart, per millimetre along the voxel axes.
    glm::vec3 gradientAt(glm::vec3 voxel) const;

    /// Minimum and maximum finite scalar; (0, 0) for an empty or all-NaN volume.
    glm::dvec2 valueRange() const;
    Histogram histogram(int bins) const;
    Histogram histogram(int bins, double lower, double upper) const;

    const std::uint8_t* bytes() const { return data_ ? data_->data() : nullptr; }
    /// Writable voxels: a copy of its own first when another volume shares them. Threads that
    /// write one volume at once must call it once before they start (so none copies).
    std::uint8_t* bytes();
    std::size_t byteCount() const { return data_ ? data_->size() : 0; }
    /// Whether this volume and other read the same voxel memory.
    bool sharesVoxelsWith(const Volume& other) const { return data_ && data_ == other.data_; }

    /// Free-form description (file name, phantom name) shown to the user.
    std::string description;
    /// The voxels are label numbers (a segmentation), not measurements: the renderers classify
    /// them by per-label indicators (core/LabelOptics.h), never by interpolating the numbers.
    bool labelMap = false;

private:
    glm::ivec3 dims_{0};
    ScalarType type_ = ScalarType::UInt8;
    glm::dvec3 spacing_{1.0};
    glm::dvec3 origin_{0.0};
    glm::dmat3 direction_{1.0};
    using Bytes = std::vector<std::uint8_t, VoxelAllocator<std::uint8_t>>;
    std::shared_ptr<Bytes> data_;
};

}  // namespace diaphane
