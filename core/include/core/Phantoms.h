#pragma once
// Deterministic procedural phantoms for tests, benchmarks and the demo.
//   head:  skin, fat, skull and brain in an ellipsoid, a neck, and two thin ears (the thin-part
//          case of METHOD.md §4 item 3)
//   hand:  a palm and five fingers separated by air, each with bone inside soft tissue and skin
//   slab:  a homogeneous block filling the grid, for closed forms
// Scalar phantoms are int16 in HU-like units; colour phantoms are RGB8 cryosection-like colours
// classified by luminance.

#include <string>
#include <string_view>
#include <vector>

#include "core/Scene.h"

namespace diaphane {

struct PhantomOptions {
    bool color = false;
    int size = 128;  ///< voxels along the largest axis; physical size does not change
};

/// Phantom names: head, hand, slab.
const std::vector<std::string>& phantomNames();

/// Builds the phantom with its default materials, light and a framing camera. Throws
/// diaphane::Error for an unknown name or a size below 4.
Scene makePhantom(std::string_view name, const PhantomOptions& options = {});

/// The HU-like scalar values the scalar phantoms use.
namespace phantom_hu {
inline constexpr float kAir = -1000.0f;
inline constexpr float kFat = -90.0f;
inline constexpr float kBrain = 35.0f;
inline constexpr float kMuscle = 50.0f;
inline constexpr float kSkin = 100.0f;
inline constexpr float kBone = 900.0f;
inline constexpr float kSlab = 100.0f;
}  // namespace phantom_hu

}  // namespace diaphane
