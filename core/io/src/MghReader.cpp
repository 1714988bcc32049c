// FreeSurfer MGH (.mgh) and its gzip form (.mgz): a 284-byte big-endian header (dimensions,
// type, and when goodRASFlag is set the voxel sizes, direction cosines and the RAS of the
// volume's centre) followed by the voxels, x fastest. World space is converted from RAS to
// LPS. Format: https://surfer.nmr.mgh.harvard.edu/fswiki/FsTutorial/MghFormat

#include <cmath>
#include <cstring>

#include "FileUtil.h"
#include "PayloadFiles.h"
#include "Readers.h"
#include "core/Error.h"

namespace diaphane::io {
namespace {

constexpr std::size_t kHeaderBytes = 284;  // the voxels start here
constexpr std::size_t kFieldsBytes = 90;   // version .. c_ras, the part that is read

std::int32_t bigInt32(const std::uint8_t* p) {
    return std::int32_t(std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 |
                        std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]));
}

std::int16_t bigInt16(const std::uint8_t* p) {
    return std::int16_t(std::uint16_t(p[0]) << 8 | std::uint16_t(p[1]));
}

float bigFloat(const std::uint8_t* p) {
    const std::uint32_t u = std::uint32_t(bigInt32(p));
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

ElementType elementOf(std::int32_t type, const std::string& subject) {
    switch (type) {
        case 0:
            return ElementType::UInt8;
        case 1:
            return ElementType::Int32;
        case 3:
            return ElementType::Float32;
        case 4:
            return ElementType::Int16;
        default:
            throw Error(subject, "unsupported MGH data type " + std::to_string(type) +
                                     " (0 uchar, 1 int, 3 float and 4 short are volumes)");
    }
}

}  // namespace

LoadedVolume loadMgh(const std::string& path, LoadContext& context) {
    const bool gz = extensionOf(path) == ".mgz" || extensionOf(path) == ".gz";
    std::uint8_t h[kFieldsBytes] = {};
    std::size_t got = 0;
    {
        std::unique_ptr<ByteSource> src = std::make_unique<FileByteSource>(path, 0);
        if (gz) src = std::make_unique<InflateByteSource>(std::move(src));
        got = src->readSome(h, kFieldsBytes);
    }
    if (got < kFieldsBytes) throw Error(path, "file is too short for an MGH header");
    const std::int32_t version = bigInt32(h);
    if (version != 1) {
        throw Error(path, "not an MGH file (version " + std::to_string(version) + ", not 1)");
    }
    const glm::ivec3 dims(bigInt32(h + 4), bigInt32(h + 8), bigInt32(h + 12));
    const std::int32_t frames = bigInt32(h + 16);
    for (int a = 0; a < 3; ++a) {
        if (dims[a] < 1 || dims[a] > (1 << 30)) {
            throw Error(path, "MGH dimension " + std::to_string(a + 1) + " = " +
                                  std::to_string(dims[a]) + " is out of range");
        }
    }
    RawPayload payload;
    payload.element = elementOf(bigInt32(h + 20), path);
    payload.bigEndian = true;
    payload.dims = dims;
    checkPayloadSize(payload, path);

    std::vector<std::string> warnings;
    if (frames > 1) {
        warnings.push_back("the file holds " + std::to_string(frames) +
                           " frames; the first was loaded");
    }
    // FreeSurfer's defaults when the header has no RAS: 1 mm voxels in coronal order.
    glm::dvec3 size(1.0);
    glm::dmat3 cosines(glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
    glm::dvec3 centre(0.0);
    const bool goodRas = bigInt16(h + 28) > 0;
    if (goodRas) {
        for (int a = 0; a < 3; ++a) size[a] = bigFloat(h + 30 + 4 * std::size_t(a));
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                cosines[c][r] = bigFloat(h + 42 + 12 * std::size_t(c) + 4 * std::size_t(r));
        for (int r = 0; r < 3; ++r) centre[r] = bigFloat(h + 78 + 4 * std::size_t(r));
        for (int a = 0; a < 3; ++a) {
            if (!(size[a] > 0) || !std::isfinite(size[a])) {
                throw Error(path, "MGH voxel size " + std::to_string(size[a]) + " is not positive");
            }
        }
    } else {
        warnings.push_back(
            "MGH header has no RAS (goodRASFlag 0): orientation unknown, FreeSurfer's coronal "
            "default assumed; the anatomy may be shown flipped or turned");
    }
    // vox2ras: columns cosines * size; the centre voxel (dims / 2) sits at c_ras.
    const glm::dvec3 rasToLps(-1.0, -1.0, 1.0);
    glm::dmat3 axes;
    for (int c = 0; c < 3; ++c) axes[c] = cosines[c] * size[c];
    const glm::dvec3 originRas = centre - axes * (glm::dvec3(dims) / 2.0);
    for (int c = 0; c < 3; ++c) axes[c] *= rasToLps;
    SourceGrid grid;
    grid.dims = dims;
    gridFromAxes(axes, originRas * rasToLps, grid, warnings, path);

    DataLayout layout;
    layout.encoding = gz ? Encoding::Gzip : Encoding::Raw;
    layout.files = {path};
    layout.byteSkip = std::int64_t(kHeaderBytes);

    VolumeMetadata meta;
    meta.format = VolumeFormat::Mgh;
    meta.warnings = warnings;
    meta.orientationAssumed = !goodRas;
    meta.fileCount = 1;
    auto source = openData(layout, payload, path);
    return assemblePayload(payload, grid, *source, meta, context, path);
}

}  // namespace diaphane::io
