// NIfTI-1 and NIfTI-2 (.nii, .nii.gz, .hdr/.img pairs) and plain Analyze 7.5 headers. World
// space from the sform (preferred) or the qform, converted from RAS to LPS.

#include <algorithm>
#include <cmath>
#include <cstring>

#include "FileUtil.h"
#include "PayloadFiles.h"
#include "Readers.h"
#include "core/Error.h"

namespace diaphane::io {
namespace {

struct Header {
    bool nifti2 = false;
    bool swap = false;
    bool pair = false;  // .hdr/.img
    bool analyze = false;
    std::int64_t dim[8] = {};
    double pixdim[8] = {};
    int datatype = 0;
    double voxOffset = 0;
    double sclSlope = 0, sclInter = 0;
    int qformCode = 0, sformCode = 0;
    double quatern[3] = {}, qoffset[3] = {};
    double srow[3][4] = {};
    int xyztUnits = 0;
    std::string description;
    std::string intentName;
    int intentCode = 0;  ///< NIFTI_INTENT_*: 1002 is NIFTI_INTENT_LABEL
};

constexpr int kIntentLabel = 1002;  // NIFTI_INTENT_LABEL

template <typename T>
T get(const std::uint8_t* h, std::size_t off, bool swap) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, h + off, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

Header parseHeader(const std::uint8_t* h, std::size_t size, const std::string& subject) {
    if (size < 348) throw Error(subject, "file is too short for a NIfTI header");
    Header r;
    const std::int32_t s1 = get<std::int32_t>(h, 0, false);
    const std::int32_t s1s = get<std::int32_t>(h, 0, true);
    if (s1 == 348 || s1s == 348) {
        r.swap = s1 != 348;
        const bool single = std::memcmp(h + 344, "n+1\0", 4) == 0;
        const bool pair = std::memcmp(h + 344, "ni1\0", 4) == 0;
        r.pair = pair || (!single);
        r.analyze = !single && !pair;
        for (int i = 0; i < 8; ++i)
            r.dim[i] = get<std::int16_t>(h, 40 + 2 * std::size_t(i), r.swap);
        r.datatype = get<std::int16_t>(h, 70, r.swap);
        for (int i = 0; i < 8; ++i) r.pixdim[i] = get<float>(h, 76 + 4 * std::size_t(i), r.swap);
        r.voxOffset = get<float>(h, 108, r.swap);
        r.sclSlope = get<float>(h, 112, r.swap);
        r.sclInter = get<float>(h, 116, r.swap);
        r.xyztUnits = h[123];
        r.description.assign(reinterpret_cast<const char*>(h + 148), 80);
        if (!r.analyze) {
            r.intentName.assign(reinterpret_cast<const char*>(h + 328), 16);
            r.intentCode = get<std::int16_t>(h, 68, r.swap);
            r.qformCode = get<std::int16_t>(h, 252, r.swap);
            r.sformCode = get<std::int16_t>(h, 254, r.swap);
            for (int i = 0; i < 3; ++i)
                r.quatern[i] = get<float>(h, 256 + 4 * std::size_t(i), r.swap);
            for (int i = 0; i < 3; ++i)
                r.qoffset[i] = get<float>(h, 268 + 4 * std::size_t(i), r.swap);
            for (int row = 0; row < 3; ++row)
                for (int c = 0; c < 4; ++c)
                    r.srow[row][c] =
                        get<float>(h, 280 + 16 * std::size_t(row) + 4 * std::size_t(c), r.swap);
        }
    } else if (get<std::int32_t>(h, 0, false) == 540 || get<std::int32_t>(h, 0, true) == 540) {
        if (size < 540) throw Error(subject, "file is too short for a NIfTI-2 header");
        r.nifti2 = true;
        r.swap = get<std::int32_t>(h, 0, false) != 540;
        if (std::memcmp(h + 4, "n+2\0", 4) != 0 && std::memcmp(h + 4, "ni2\0", 4) != 0) {
            throw Error(subject, "NIfTI-2 header has a bad magic string");
        }
        r.pair = std::memcmp(h + 4, "ni2\0", 4) == 0;
        r.datatype = get<std::int16_t>(h, 12, r.swap);
        for (int i = 0; i < 8; ++i)
            r.dim[i] = get<std::int64_t>(h, 16 + 8 * std::size_t(i), r.swap);
        for (int i = 0; i < 8; ++i) r.pixdim[i] = get<double>(h, 104 + 8 * std::size_t(i), r.swap);
        r.voxOffset = double(get<std::int64_t>(h, 168, r.swap));
        r.sclSlope = get<double>(h, 176, r.swap);
        r.sclInter = get<double>(h, 184, r.swap);
        r.description.assign(reinterpret_cast<const char*>(h + 240), 80);
        r.intentName.assign(reinterpret_cast<const char*>(h + 508), 16);
        r.intentCode = get<std::int32_t>(h, 504, r.swap);
        r.qformCode = get<std::int32_t>(h, 344, r.swap);
        r.sformCode = get<std::int32_t>(h, 348, r.swap);
        for (int i = 0; i < 3; ++i) r.quatern[i] = get<double>(h, 352 + 8 * std::size_t(i), r.swap);
        for (int i = 0; i < 3; ++i) r.qoffset[i] = get<double>(h, 376 + 8 * std::size_t(i), r.swap);
        for (int row = 0; row < 3; ++row)
            for (int c = 0; c < 4; ++c)
                r.srow[row][c] =
                    get<double>(h, 400 + 32 * std::size_t(row) + 8 * std::size_t(c), r.swap);
        r.xyztUnits = get<std::int32_t>(h, 500, r.swap);
    } else {
        throw Error(subject, "not a NIfTI file (header size is neither 348 nor 540)");
    }
    r.description = r.description.substr(0, r.description.find('\0'));
    r.intentName = r.intentName.substr(0, r.intentName.find('\0'));
    return r;
}

// The element type and components of a NIfTI datatype code.
void datatypeOf(int code, RawPayload& p, const std::string& subject) {
    switch (code) {
        case 2:
            p.element = ElementType::UInt8;
            return;
        case 4:
            p.element = ElementType::Int16;
            return;
        case 8:
            p.element = ElementType::Int32;
            return;
        case 16:
            p.element = ElementType::Float32;
            return;
        case 64:
            p.element = ElementType::Float64;
            return;
        case 256:
            p.element = ElementType::Int8;
            return;
        case 512:
            p.element = ElementType::UInt16;
            return;
        case 768:
            p.element = ElementType::UInt32;
            return;
        case 1024:
            p.element = ElementType::Int64;
            return;
        case 1280:
            p.element = ElementType::UInt64;
            return;
        case 128:
            p.element = ElementType::UInt8;
            p.components = 3;
            return;  // RGB24
        case 2304:
            p.element = ElementType::UInt8;
            p.components = 4;
            return;  // RGBA32
        default:
            throw Error(subject, "unsupported NIfTI datatype " + std::to_string(code) +
                                     " (complex and 128-bit types are not volumes we render)");
    }
}

// The qform rotation from its quaternion (b, c, d) and qfac, as in nifti1_io's
// quatern_to_mat44.
glm::dmat3 quaternionMatrix(double b, double c, double d) {
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {
        const double n = 1.0 / std::sqrt(b * b + c * c + d * d);
        b *= n, c *= n, d *= n;
        a = 0.0;
    } else {
        a = std::sqrt(a);
    }
    glm::dmat3 r;  // columns
    r[0] = {a * a + b * b - c * c - d * d, 2 * b * c + 2 * a * d, 2 * b * d - 2 * a * c};
    r[1] = {2 * b * c - 2 * a * d, a * a + c * c - b * b - d * d, 2 * c * d + 2 * a * b};
    r[2] = {2 * b * d + 2 * a * c, 2 * c * d - 2 * a * b, a * a + d * d - c * c - b * b};
    return r;
}

}  // namespace

LoadedVolume loadNifti(const std::string& path, LoadContext& context) {
    const bool gz = extensionOf(path) == ".gz";
    // The header: first 540 bytes (decompressed for .gz).
    std::uint8_t h[540] = {};
    std::size_t got = 0;
    {
        std::unique_ptr<ByteSource> src = std::make_unique<FileByteSource>(path, 0);
        if (gz) src = std::make_unique<InflateByteSource>(std::move(src));
        got = src->readSome(h, 348);
        if (got == 348 &&
            (get<std::int32_t>(h, 0, false) == 540 || get<std::int32_t>(h, 0, true) == 540)) {
            got += src->readSome(h + 348, 540 - 348);
        }
    }
    const Header hdr = parseHeader(h, got, path);
    std::vector<std::string> warnings;

    const std::int64_t nd = hdr.dim[0];
    if (nd < 1 || nd > 7)
        throw Error(path, "NIfTI dim[0] = " + std::to_string(nd) + " is not 1..7");
    for (int i = 1; i <= nd; ++i) {
        if (hdr.dim[i] < 1 || hdr.dim[i] > (std::int64_t(1) << 31) - 1) {
            throw Error(path, "NIfTI dim[" + std::to_string(i) +
                                  "] = " + std::to_string(hdr.dim[i]) + " is out of range");
        }
    }
    RawPayload payload;
    datatypeOf(hdr.datatype, payload, path);
    payload.bigEndian = hdr.swap;  // data follows the header's byte order (host is little)
    payload.dims =
        glm::ivec3(int(hdr.dim[1]), nd >= 2 ? int(hdr.dim[2]) : 1, nd >= 3 ? int(hdr.dim[3]) : 1);
    std::int64_t extra = 1;
    for (int i = 4; i <= nd; ++i) extra *= hdr.dim[i];
    if (nd >= 5 && hdr.dim[5] > 1) {
        throw Error(path, "NIfTI vector data (dim[5] = " + std::to_string(hdr.dim[5]) +
                              ") is not supported");
    }
    if (extra > 1) {
        warnings.push_back("the file holds " + std::to_string(extra) +
                           " volumes; the first was loaded");
    }
    if (std::isfinite(hdr.sclSlope) && hdr.sclSlope != 0.0 && payload.components == 1) {
        payload.slope = hdr.sclSlope;
        payload.intercept = std::isfinite(hdr.sclInter) ? hdr.sclInter : 0.0;
    }

    // Units: spatial in mm (2), m (1) or micrometres (3).
    double unit = 1.0;
    switch (hdr.xyztUnits & 7) {
        case 1:
            unit = 1000.0;
            break;
        case 3:
            unit = 0.001;
            break;
        default:
            break;
    }
    glm::dmat3 axes(1.0);
    glm::dvec3 origin(0.0);
    const glm::dvec3 rasToLps(-1.0, -1.0, 1.0);
    if (hdr.sformCode > 0) {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) axes[c][r] = hdr.srow[r][c] * unit * rasToLps[r];
        for (int r = 0; r < 3; ++r) origin[r] = hdr.srow[r][3] * unit * rasToLps[r];
    } else if (hdr.qformCode > 0) {
        const glm::dmat3 rot = quaternionMatrix(hdr.quatern[0], hdr.quatern[1], hdr.quatern[2]);
        const double qfac = hdr.pixdim[0] < 0 ? -1.0 : 1.0;
        const glm::dvec3 sp(std::abs(hdr.pixdim[1]), std::abs(hdr.pixdim[2]),
                            std::abs(hdr.pixdim[3]) * qfac);
        for (int c = 0; c < 3; ++c) axes[c] = rot[c] * sp[c] * unit * rasToLps;
        origin = glm::dvec3(hdr.qoffset[0], hdr.qoffset[1], hdr.qoffset[2]) * unit * rasToLps;
    } else {
        for (int a = 0; a < 3; ++a) {
            double s = std::abs(hdr.pixdim[a + 1]);
            if (!(s > 0) || !std::isfinite(s)) s = 1.0;
            axes[a] = glm::dvec3(0.0);
            axes[a][a] = s * unit;
        }
        // NIfTI "method 1": no orientation; i along +x (RAS), which is -x in LPS.
        axes[0] *= -1.0;
        axes[1] *= -1.0;
        warnings.push_back(
            std::string(hdr.analyze ? "Analyze 7.5 header" : "NIfTI header has no qform or sform") +
            ": orientation unknown, axes taken as RAS x, y, z; the anatomy may be shown flipped "
            "or turned");
    }
    for (int a = 0; a < 3; ++a) {
        if (glm::length(axes[a]) == 0.0 && a >= int(nd)) axes[a][a] = 1.0;
    }
    SourceGrid grid;
    grid.dims = payload.dims;
    gridFromAxes(axes, origin, grid, warnings, path);

    DataLayout layout;
    layout.encoding = gz ? Encoding::Gzip : Encoding::Raw;
    if (hdr.pair) {
        // .hdr + .img (or .hdr.gz + .img.gz).
        const std::string base = gz ? path.substr(0, path.size() - 3) : path;
        if (extensionOf(base) != ".hdr") {
            throw Error(path, "a NIfTI/Analyze header without image data should be named .hdr");
        }
        const bool upper = base.back() == 'R';
        layout.files = {base.substr(0, base.size() - 4) + (upper ? ".IMG" : ".img") +
                        (gz ? ".gz" : "")};
        layout.byteSkip = std::int64_t(std::max(0.0, hdr.voxOffset));
    } else {
        const double minOffset = hdr.nifti2 ? 544.0 : 352.0;
        if (!(hdr.voxOffset >= minOffset - 4.0) || hdr.voxOffset > 1e12) {
            throw Error(path, "NIfTI vox_offset " + std::to_string(hdr.voxOffset) + " is invalid");
        }
        layout.files = {path};
        layout.byteSkip = std::int64_t(hdr.voxOffset);
    }

    VolumeMetadata meta;
    meta.format = VolumeFormat::Nifti;
    meta.warnings = warnings;
    meta.orientationAssumed = hdr.sformCode <= 0 && hdr.qformCode <= 0;
    meta.fileCount = hdr.pair ? 2 : 1;
    meta.seriesDescription = hdr.description;
    if (!hdr.intentName.empty()) meta.headerHints.push_back(hdr.intentName);
    // What io/LabelMapDetection.h reads as a label map's own word.
    if (hdr.intentCode == kIntentLabel) meta.headerHints.push_back("NIfTI intent label");
    checkPayloadSize(payload, path);
    auto source = openData(layout, payload, path);
    return assemblePayload(payload, grid, *source, meta, context, path);
}

}  // namespace diaphane::io
