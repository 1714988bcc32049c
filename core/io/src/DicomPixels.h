#pragma once
// Stored DICOM samples -> volume values: BitsStored/HighBit and sign, MONOCHROME1 inversion,
// rescale slope/intercept, and colour models (RGB, YBR_FULL, YBR_FULL_422, YBR_PARTIAL_422,
// planar or interleaved) to RGB8. Pure functions on decoded buffers.

#include <cstdint>
#include <string>
#include <vector>

#include "DicomFile.h"
#include "DicomFrame.h"
#include "core/ScalarType.h"

namespace diaphane::io {

/// The range of stored values of a frame, before rescale.
void storedRange(const DicomFrame& h, double& lo, double& hi);

/// The storage type that holds every frame's modality values exactly (RGB8 for colour);
/// throws diaphane::Error for photometric interpretations that are not supported.
ScalarType chooseDicomType(const std::vector<DicomFrame>& frames, const std::string& subject);

/// Scalars of one frame (rows x columns, row-major) into out: stored value, inverted for
/// MONOCHROME1, times slope plus intercept.
void frameToScalars(const DicomFrame& h, const DecodedFrame& d, float* out,
                    const std::string& subject);

/// Voxels of one frame into out as type (UInt8, Int16, UInt16 or Float32): the values
/// frameToScalars gives, rounded to the nearest and clamped to the type as VolumeAssembler
/// stores a float slice, without the float slice (integer arithmetic where it is exact). d may
/// view out itself when its samples are as wide as the voxels (converted in place).
void frameToVoxels(const DicomFrame& h, const DecodedFrame& d, ScalarType type, std::uint8_t* out,
                   const std::string& subject);

/// RGB8 of one colour frame into out (3 bytes per pixel). Samples wider than 8 bits are
/// reduced to their top 8 bits.
void frameToRgb(const DicomFrame& h, const DecodedFrame& d, std::uint8_t* out,
                const std::string& subject);

}  // namespace diaphane::io
