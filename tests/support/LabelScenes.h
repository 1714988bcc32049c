#pragma once
// A label-map phantom (Volume::labelMap): a sphere of label 3 inside a cube of label 1 (so 1
// touches 3 directly) in a background of label 0, on a grid of size^3 voxels of 1 mm, with a
// material for label 2 that the volume never holds (its colour must never show). The colours
// are pure primaries so a pixel's share of green tells whether label 2 showed. The CPU label
// tests and the GPU-against-CPU tests share it.

#include <algorithm>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "core/Material.h"
#include "core/Scene.h"
#include "core/Volume.h"

namespace diaphane::test {

inline constexpr glm::vec3 kLabel1Red(0.9f, 0.0f, 0.0f);
inline constexpr glm::vec3 kLabel2Green(0.0f, 0.9f, 0.0f);
inline constexpr glm::vec3 kLabel3Blue(0.0f, 0.0f, 0.9f);

/// The material of one label, as io::LabelTable::materials makes it.
inline Material labelMaterial(int label, float opacity, glm::vec3 color) {
    return makeMaterial("label " + std::to_string(label), label - 0.5, label + 0.5, 0.0, opacity,
                        color, 0.9f, 1.4f);
}

/// The sphere's centre in voxel coordinates.
inline double labelSphereCentre(int size) { return 0.5 * (size - 1); }

/// The phantom: sphere radius in voxels; the cube (6 voxels in from the faces) only when
/// blockOpacity > 0. Framed by the camera, lit by the key light, ambient 0.1.
inline Scene labelPhantom(int size, double radius, float blockOpacity) {
    auto v = std::make_shared<Volume>(glm::ivec3(size), ScalarType::UInt8);
    v->labelMap = true;
    const double c = labelSphereCentre(size);
    for (int k = 0; k < size; ++k)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const double r = glm::length(glm::dvec3(i, j, k) - glm::dvec3(c));
                const bool inBlock = blockOpacity > 0.0f && std::min({i, j, k}) >= 6 &&
                                     std::max({i, j, k}) < size - 6;
                v->setScalar(i, j, k, r <= radius ? 3.0f : (inBlock ? 1.0f : 0.0f));
            }
    Scene s;
    s.volume = v;
    s.materials = {labelMaterial(1, std::max(blockOpacity, 0.01f), kLabel1Red),
                   labelMaterial(2, 0.6f, kLabel2Green), labelMaterial(3, 0.6f, kLabel3Blue)};
    glm::dvec3 lo, hi;
    s.worldBounds(lo, hi);
    s.camera.frame(lo, hi);
    s.lighting.ambient = glm::vec3(0.1f);
    s.lighting.lights = {keyLight(s.camera)};
    return s;
}

}  // namespace diaphane::test
