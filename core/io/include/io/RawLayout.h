#pragma once
// The layout of a headerless binary volume, given by the caller.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>

namespace diaphane::io {

struct RawLayout {
    glm::ivec3 dims{0};  ///< voxels along i, j, k (i fastest)
    /// Element type: int8, uint8, int16, uint16, int32, uint32, float32, float64, or rgb8
    /// (three interleaved bytes per voxel).
    std::string type = "uint16";
    bool bigEndian = false;
    std::uint64_t headerBytes = 0;  ///< bytes skipped at the start of the file
    bool gzip = false;              ///< the file is gzip- or zlib-compressed
    glm::dvec3 spacing{1.0};        ///< mm
    glm::dvec3 origin{0.0};         ///< world position (mm, LPS) of voxel (0, 0, 0)
};

}  // namespace diaphane::io
