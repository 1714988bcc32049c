#pragma once
// A volume larger than memory, rendered from a BrickSource through a BrickCache. frame() plans
// what a camera sees and returns what to render now:
//  - per level-0 brick in view whose stored range (and its neighbours') the classification
//    makes visible, the level whose voxel projects to at most `voxelPixels` pixels (camera
//    distance and field of view, or the orthographic height);
//  - in order of distance from the eye, each brick gets that level if it fits what the budget
//    leaves after the coarsest level, else the next coarser one that fits (near bricks fine,
//    far ones coarse);
//  - bricks whose range (with their neighbours') is transparent are never requested nor read;
//  - the cache is asked for the planned bricks, nearest first, and loads the missing ones on
//    its worker; the frame shows each brick at the finest resident level at or above its plan
//    (the coarsest level always is), so every frame completes and refines as bricks arrive.
// Methods unlit and phong (the gradient of the level sampled); the lighting methods need the
// whole volume. Not thread-safe: one thread plans frames (the frames themselves are immutable).

#include <cstddef>
#include <memory>
#include <vector>

#include "core/BrickCache.h"
#include "core/BrickSource.h"
#include "core/Camera.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"
#include "core/StreamedFrame.h"

namespace diaphane {

struct StreamOptions {
    std::size_t budgetBytes = std::size_t(1) << 30;
    /// The coarsest level a brick may be planned at is the one whose voxel covers at most this
    /// many pixels; 0 plans level 0 everywhere (as far as the budget allows).
    double voxelPixels = 1.0;
};

class StreamedVolume {
public:
    /// Reads the coarsest level (BrickCache). Throws diaphane::Error for bricks that are not
    /// cubes at level 0 or a budget below the coarsest level.
    StreamedVolume(std::shared_ptr<const BrickSource> source, const StreamOptions& options);

    /// Plans the frame for the scene's transfer function, materials and lighting (its volume
    /// is not read) seen by `camera` at width x height, requests the bricks it misses, and
    /// returns what is resident. Throws the Error of a brick that could not be read, and Error
    /// for a method it does not render.
    std::shared_ptr<const StreamedFrame> frame(const Scene& scene, const Camera& camera, int width,
                                               int height, const RenderSettings& settings);

    BrickCache& cache() { return *cache_; }
    const BrickCache& cache() const { return *cache_; }
    glm::ivec3 dims() const { return levels_.front().dims; }
    int levelCount() const { return int(levels_.size()); }
    const BrickLevel& level(int l) const { return levels_[std::size_t(l)]; }

private:
    void classify(const Scene& scene, double stepMm);

    std::shared_ptr<const BrickSource> source_;
    StreamOptions options_;
    std::vector<BrickLevel> levels_;
    std::unique_ptr<BrickCache> cache_;
    glm::dmat4 worldFromVoxel_{1.0};
    glm::dvec3 spacing_{1.0};
    glm::dvec2 valueRange_{0.0};
    double referenceStep_ = 1.0;
    /// Per level, per brick: its stored range widened by its 26 neighbours' (what trilinear
    /// samples inside it can read), and the middle of its own range (its constant value).
    std::vector<std::vector<glm::vec2>> apronRanges_;
    std::vector<std::vector<float>> middles_;
    /// The classification of the last frame and, per level and brick, whether it can show.
    TransferFunction transferFunction_;
    std::vector<Material> materials_;
    std::shared_ptr<Classification> classification_;
    std::vector<std::vector<std::uint8_t>> visible_;
    BlockGrid blocks_;
};

}  // namespace diaphane
