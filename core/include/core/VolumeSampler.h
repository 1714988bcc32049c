#pragma once
// The renderers' fast view of a volume: scalars as float and, for colour data, linear RGB, with
// inline trilinear sampling at continuous voxel coordinates (voxel centres at integers, clamped
// at the edges). Built once per volume; Volume itself stays in its storage type. Label maps are
// sampled through core/LabelOptics.h, which reads the same corners.

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "core/Volume.h"

namespace diaphane {

class VolumeSampler {
public:
    VolumeSampler() = default;
    explicit VolumeSampler(const Volume& volume);

    glm::ivec3 dims() const { return dims_; }
    bool hasColor() const { return !color_.empty(); }
    glm::dvec3 spacing() const { return spacing_; }
    /// Memory of the float scalars and the linear colours, bytes.
    std::size_t bytes() const {
        return scalars_.size() * sizeof(float) + color_.size() * sizeof(glm::vec3);
    }
    /// The volume is a label map (Volume::labelMap).
    bool isLabelMap() const { return labelMap_; }

    float scalar(glm::vec3 v) const {
        if (insideCells(v, 0.0f)) return trilinear(cornerOf(v), fractionOf(v));
        Weights w = weights(v);
        const float* s = scalars_.data();
        float r = 0.0f;
        for (int n = 0; n < 8; ++n) r += w.w[n] * s[w.idx[n]];
        return r;
    }
    /// Linear RGB colour of the data, 0..1 (white for scalar data).
    glm::vec3 color(glm::vec3 v) const {
        if (color_.empty()) return glm::vec3(1.0f);
        Weights w = weights(v);
        glm::vec3 r(0.0f);
        for (int n = 0; n < 8; ++n) r += w.w[n] * color_[w.idx[n]];
        return r;
    }
    /// Scalar gradient per millimetre along the voxel axes (central differences one voxel apart).
    glm::vec3 gradient(glm::vec3 v) const {
        if (insideCells(v, 1.0f)) {
            // v +- 1 along each axis stays inside: six trilinear samples around one corner.
            const float* c = cornerOf(v);
            const glm::vec3 f = fractionOf(v);
            const std::ptrdiff_t sy = dims_.x, sz = std::ptrdiff_t(dims_.x) * dims_.y;
            return {(trilinear(c + 1, f) - trilinear(c - 1, f)) * invTwoSpacing_.x,
                    (trilinear(c + sy, f) - trilinear(c - sy, f)) * invTwoSpacing_.y,
                    (trilinear(c + sz, f) - trilinear(c - sz, f)) * invTwoSpacing_.z};
        }
        return centralDifferences([&](glm::vec3 p) { return scalar(p); }, v, dims_, invTwoSpacing_);
    }
    /// Central differences of scalar(v) one voxel apart along each axis of a dims grid (axes
    /// of one voxel have none), per mm: every sampler's gradient near the edges.
    template <typename Scalar>
    static glm::vec3 centralDifferences(Scalar&& scalar, glm::vec3 v, glm::ivec3 dims,
                                        glm::vec3 invTwoSpacing) {
        glm::vec3 g(0.0f);
        for (int a = 0; a < 3; ++a) {
            if (dims[a] < 2) continue;
            glm::vec3 lo = v, hi = v;
            lo[a] -= 1.0f;
            hi[a] += 1.0f;
            g[a] = (scalar(hi) - scalar(lo)) * invTwoSpacing[a];
        }
        return g;
    }
    float voxelScalar(int i, int j, int k) const {
        return scalars_[(std::size_t(k) * dims_.y + j) * dims_.x + i];
    }
    float scalarAtIndex(std::size_t index) const { return scalars_[index]; }

    /// The 8 voxels around a continuous voxel coordinate and their trilinear weights.
    struct Weights {
        std::size_t idx[8];
        float w[8];
    };
    Weights weights(glm::vec3 v) const {
        Weights r;
        int i0[3], i1[3];
        float f[3];
        for (int a = 0; a < 3; ++a) {
            float x = v[a] < 0.0f ? 0.0f : (v[a] > maxIndex_[a] ? maxIndex_[a] : v[a]);
            if (x != x) x = 0.0f;
            int lo = int(x);
            if (lo > dims_[a] - 1) lo = dims_[a] - 1;
            i0[a] = lo;
            i1[a] = lo + 1 < dims_[a] ? lo + 1 : lo;
            f[a] = x - float(lo);
        }
        const std::size_t sx = 1, sy = std::size_t(dims_.x), sz = std::size_t(dims_.x) * dims_.y;
        int n = 0;
        for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    r.idx[n] = (dx ? i1[0] : i0[0]) * sx + (dy ? i1[1] : i0[1]) * sy +
                               (dz ? i1[2] : i0[2]) * sz;
                    r.w[n] =
                        (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
                    ++n;
                }
        return r;
    }

private:
    /// Whether v lies at least `margin` voxels inside the grid's cells on every axis (false for
    /// NaN): then the samples need no clamping and the fast paths below hold.
    bool insideCells(glm::vec3 v, float margin) const {
        return v.x >= margin && v.y >= margin && v.z >= margin && v.x < maxIndex_.x - margin &&
               v.y < maxIndex_.y - margin && v.z < maxIndex_.z - margin;
    }
    /// The lowest corner voxel of v's cell, and v's place in it (v inside the cells).
    const float* cornerOf(glm::vec3 v) const {
        const std::size_t i = std::size_t(v.x), j = std::size_t(v.y), k = std::size_t(v.z);
        return scalars_.data() + (k * std::size_t(dims_.y) + j) * std::size_t(dims_.x) + i;
    }
    static glm::vec3 fractionOf(glm::vec3 v) {
        return v - glm::vec3(float(int(v.x)), float(int(v.y)), float(int(v.z)));
    }
    /// Trilinear interpolation in the cell whose lowest corner is c.
    float trilinear(const float* c, glm::vec3 f) const {
        const std::ptrdiff_t sy = dims_.x, sz = std::ptrdiff_t(dims_.x) * dims_.y;
        auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
        const float c00 = lerp(c[0], c[1], f.x), c10 = lerp(c[sy], c[sy + 1], f.x);
        const float c01 = lerp(c[sz], c[sz + 1], f.x);
        const float c11 = lerp(c[sz + sy], c[sz + sy + 1], f.x);
        return lerp(lerp(c00, c10, f.y), lerp(c01, c11, f.y), f.z);
    }

    glm::ivec3 dims_{0};
    glm::vec3 maxIndex_{0.0f};
    glm::dvec3 spacing_{1.0};
    glm::vec3 invTwoSpacing_{0.5f};
    std::vector<float> scalars_;
    std::vector<glm::vec3> color_;
    bool labelMap_ = false;
};

}  // namespace diaphane
