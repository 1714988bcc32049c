#pragma once
// Builds the output volume slice by slice from a source grid, applying the region of interest
// and the memory budget (box-filter downsampling or a centred crop) as slices arrive, so that
// the full-resolution volume is never held in memory.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "SliceSink.h"
#include "core/Volume.h"
#include "io/OverBudget.h"
#include "io/VolumeMetadata.h"
#include "io/VoxelBox.h"

namespace diaphane::io {

/// The source's voxel grid: dims and world placement (mm, LPS).
struct SourceGrid {
    glm::ivec3 dims{0};
    glm::dvec3 spacing{1.0};
    glm::dvec3 origin{0.0};
    glm::dmat3 direction{1.0};
};

/// Box averages (intensities, colours); Nearest keeps one voxel per box (labels).
enum class SampleFilter { Box, Nearest };

struct AssemblyOptions {
    std::size_t budgetBytes = std::size_t(4) << 30;
    OverBudget policy = OverBudget::Downsample;
    std::optional<VoxelBox> roi;
    SampleFilter filter = SampleFilter::Box;
    /// Streams the slices to this sink at full resolution instead of assembling a volume: the
    /// budget policy does not apply (the sink keeps its own budget), the region of interest
    /// does, and finish() returns a volume without voxels that carries the geometry.
    SliceSink* sink = nullptr;
};

/// What part of the source is kept and how it is reduced.
struct AssemblyPlan {
    VoxelBox box;          ///< source voxels kept
    glm::ivec3 factor{1};  ///< downsampling per axis
    glm::ivec3 targetDims{0};
    std::vector<std::string> messages;
};

/// Decides the plan; throws diaphane::Error (naming subject) for an overflowing size, a bad
/// region of interest, or a volume over budget with OverBudget::Refuse.
AssemblyPlan planAssembly(const SourceGrid& grid, ScalarType type, const AssemblyOptions& options,
                          const std::string& subject);
/// The same for volumes that travel together (an image and its labels): bytesPerVoxel is their
/// sum, typeName names them in messages.
AssemblyPlan planAssembly(const SourceGrid& grid, std::size_t bytesPerVoxel,
                          const std::string& typeName, const AssemblyOptions& options,
                          const std::string& subject);

/// A float32 volume of integer-valued data (an integer source whose declared range does not fit
/// 16 bits, e.g. signed 16-bit CT with an intercept) stored as int16 or uint16 when its values
/// fit (rounded to the nearest integer); otherwise the volume itself.
std::shared_ptr<Volume> compactIntegral(const std::shared_ptr<Volume>& volume);

class VolumeAssembler {
public:
    VolumeAssembler(const SourceGrid& grid, ScalarType type, const AssemblyOptions& options,
                    std::string subject);
    /// With a plan made elsewhere (so that an image and its labels share one); with a sink,
    /// the slices stream to it (see AssemblyOptions::sink).
    VolumeAssembler(const SourceGrid& grid, ScalarType type, const AssemblyPlan& plan,
                    SampleFilter filter, std::size_t budgetBytes, std::string subject,
                    SliceSink* sink = nullptr);

    const AssemblyPlan& plan() const { return plan_; }
    ScalarType type() const { return type_; }
    /// Whether source slice k contributes; the others need not be decoded.
    bool wantsSlice(int k) const;
    /// A source slice: dims.x * dims.y scalars, i fastest. Thread-safe; each k at most once.
    void addSlice(int k, const float* values);
    /// A source slice of RGB8 colour (3 bytes per voxel), for an RGB8 target.
    void addColorSlice(int k, const std::uint8_t* rgb);
    /// Where the voxels of source slice k go when it is kept as it is (no downsampling, no crop
    /// within the slice, no sink): its target slice, dims.x * dims.y voxels of type(), for a
    /// reader to write straight into and then call sliceStored(k); else null (use addSlice).
    std::uint8_t* sliceBytes(int k);
    void sliceStored(int k);
    /// The finished volume with its geometry; throws if a wanted slice was never added.
    std::shared_ptr<Volume> finish();
    /// Source grid, crop and downsampling, and the budget messages.
    void describe(VolumeMetadata& metadata) const;

private:
    struct Accumulator {
        std::vector<float> sum;
        int slices = 0;
    };
    void allocate(std::size_t budgetBytes);
    void add(int k, const float* values, const std::uint8_t* rgb);
    void store(int kz, const float* values);
    int expectedSlices(int kz) const;

    SourceGrid grid_;
    ScalarType type_;
    SampleFilter filter_;
    std::string subject_;
    AssemblyPlan plan_;
    std::shared_ptr<Volume> volume_;
    std::uint8_t* voxels_ = nullptr;  // volume_'s bytes, taken once (bytes() copies on write)
    SliceSink* sink_ = nullptr;
    int channels_ = 1;
    std::vector<Accumulator> acc_;
    std::unique_ptr<std::mutex[]> locks_;
    std::vector<std::uint8_t> finished_;
};

}  // namespace diaphane::io
