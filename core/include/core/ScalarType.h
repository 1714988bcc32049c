#pragma once

#include <cstddef>
#include <string_view>

namespace diaphane {

/// Voxel storage types. RGB8 is a colour voxel (3 bytes); its scalar is the luminance.
enum class ScalarType { UInt8, Int16, UInt16, Float32, RGB8 };

std::size_t bytesPerVoxel(ScalarType type);
std::string_view scalarTypeName(ScalarType type);
/// Inverse of scalarTypeName; throws diaphane::Error for an unknown name.
ScalarType scalarTypeFromName(std::string_view name);

}  // namespace diaphane
