#pragma once
// VolumeSampler's twin for a streamed volume: the same scalar, colour and gradient at level-0
// voxel coordinates, read from the bricks of a BrickCache that one frame holds. Each level-0
// brick is sampled at the level StreamedVolume chose for it (the finest resident one up to the
// level its projected voxel size asks for); at level 0 a sample is bit-identical to
// VolumeSampler's (the same corners, the same arithmetic). A brick known to be transparent
// (StreamedVolume: its stored range classifies to nothing) is never read: it samples as one
// value inside that range. A sample whose corners reach a brick that is not resident is taken at
// the coarsest level, which always is. Scalar data only (no label maps).

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/BrickCache.h"
#include "core/BrickSource.h"
#include "core/Classification.h"

namespace diaphane {

class BrickedSampler {
public:
    enum State : std::uint8_t { kMissing = 0, kResident = 1, kConstant = 2 };
    /// One level's bricks as this frame sees them.
    struct Level {
        BrickLevel grid;
        std::vector<const float*> scalars;     ///< per brick, null unless kResident
        std::vector<const glm::vec3*> colors;  ///< the same, for colour data
        std::vector<float> constant;           ///< per brick: its value when kConstant
        std::vector<std::uint8_t> state;       ///< per brick
    };

    BrickedSampler() = default;
    /// levels: every level of the pyramid; chosen: per level-0 brick, the level it samples at
    /// (its brick there is resident or constant); held: the bricks the tables point into.
    BrickedSampler(glm::dvec3 spacing, bool color, std::vector<Level> levels,
                   std::vector<std::uint8_t> chosen,
                   std::vector<std::shared_ptr<const BrickCache::Brick>> held);

    glm::ivec3 dims() const { return dims_; }
    bool hasColor() const { return color_; }
    glm::dvec3 spacing() const { return spacing_; }
    bool isLabelMap() const { return false; }
    /// The level a level-0 coordinate samples at this frame.
    int levelAt(glm::vec3 v) const { return chosen_[std::size_t(blockOf(v))]; }

    float scalar(glm::vec3 v) const { return sampleScalar(levelAt(v), v); }
    glm::vec3 color(glm::vec3 v) const;
    glm::vec3 gradient(glm::vec3 v) const;

private:
    /// The 8 corners of a sample at one level (as VolumeSampler::weights clamps them).
    struct Corners {
        int lo[3], hi[3];
        float f[3];
        bool insideCells;  ///< no clamping happened: the lerp form applies
    };
    Corners cornersAt(const Level& l, glm::vec3 x) const;
    static glm::vec3 levelCoordinate(const Level& l, int level, glm::vec3 v);
    int blockOf(glm::vec3 v) const;
    /// Scalars of the 8 corners in VolumeSampler::Weights order; false when one is missing.
    bool gatherScalars(const Level& l, const Corners& c, float out[8]) const;
    float sampleScalar(int level, glm::vec3 v) const;
    float sampleAtLevel(int level, glm::vec3 v, bool& ok) const;

    glm::ivec3 dims_{0};
    glm::dvec3 spacing_{1.0};
    glm::vec3 invTwoSpacing_{0.5f};
    bool color_ = false;
    int blockSize_ = 1;
    glm::ivec3 blockDims_{1};
    std::vector<Level> levels_;
    std::vector<std::uint8_t> chosen_;
    std::vector<std::shared_ptr<const BrickCache::Brick>> held_;
};

/// The renderers' classification entries (core/LabelOptics.h) for a streamed volume.
inline Optics opticsAt(const BrickedSampler& s, const Classification& c, glm::vec3 v) {
    return c.lookup(s.scalar(v));
}
inline StepOptics stepOpticsAt(const BrickedSampler& s, const Classification& c, glm::vec3 v) {
    return c.lookupStep(s.scalar(v));
}
inline glm::vec3 shadingGradient(const BrickedSampler& s, const Classification&, glm::vec3 v) {
    return s.gradient(v);
}

}  // namespace diaphane
