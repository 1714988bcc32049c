#pragma once
// Helpers for the brick store tests: small generated volumes written as NRRD, whole levels
// read back brick by brick, and an independent 2x reference downsampling.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/ScalarType.h"
#include "io/BrickStore.h"

namespace diaphane::test {

/// Voxels of a generated volume: smooth structure plus hashed noise, stored as type (uint8,
/// int16 with negative values, uint16 above 32767, or RGB8), i fastest.
std::vector<std::uint8_t> generatedVoxels(glm::ivec3 dims, ScalarType type, unsigned seed = 1);

/// An attached little-endian NRRD of those voxels; axes[a] is voxel axis a in world LPS mm.
void writeNrrd(const std::string& path, glm::ivec3 dims, ScalarType type,
               const std::vector<std::uint8_t>& voxels, const glm::dmat3& axes, glm::dvec3 origin);

/// A whole level assembled from its bricks (readBrick, or readLabelBrick).
std::vector<std::uint8_t> readLevel(const io::BrickStore& store, int level, bool labels = false);

/// The next level of a 2x pyramid: each voxel the rounded (half away from zero) mean of the
/// 2x2x2 box (clipped at the far edges; flat axes not halved), or for labels its most frequent
/// value (ties to the smallest). Channels are interleaved; esize 1 or 2; isSigned for int16.
std::vector<std::uint8_t> referenceHalf(const std::vector<std::uint8_t>& in, glm::ivec3 dims,
                                        int channels, int esize, bool isSigned, bool labels,
                                        glm::ivec3& outDims);

/// Overwrites 40 bytes inside the compressed chunk of setup 0 at a level's voxel `at` (a brick's
/// first voxel) with junk; false when HDF5 does not know the chunk.
bool corruptChunk(const std::string& h5Path, int level, glm::ivec3 at);

}  // namespace diaphane::test
