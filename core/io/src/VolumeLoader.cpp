#include "io/VolumeLoader.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <new>

#include "ByteSource.h"
#include "DicomFile.h"
#include "Dispatch.h"
#include "FileUtil.h"
#include "ImageDecoder.h"
#include "Progress.h"
#include "Readers.h"
#include "Utf8Text.h"
#include "core/Error.h"
#include "core/ModalityInference.h"
#include "io/LoadCancelled.h"
#include "io/SceneBuilder.h"

namespace diaphane::io {
namespace {

namespace fs = std::filesystem;

bool isImageExtension(const std::string& e) {
    return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".bmp" || e == ".tif" || e == ".tiff";
}

bool looksLikeNifti(const std::uint8_t* h, std::size_t n) {
    if (n < 348) return false;
    const std::uint32_t s = std::uint32_t(h[0]) | std::uint32_t(h[1]) << 8 |
                            std::uint32_t(h[2]) << 16 | std::uint32_t(h[3]) << 24;
    const std::uint32_t sb = std::uint32_t(h[3]) | std::uint32_t(h[2]) << 8 |
                             std::uint32_t(h[1]) << 16 | std::uint32_t(h[0]) << 24;
    if ((s == 348 || sb == 348) &&
        (std::memcmp(h + 344, "n+1", 4) == 0 || std::memcmp(h + 344, "ni1", 4) == 0))
        return true;
    return (s == 540 || sb == 540) &&
           (std::memcmp(h + 4, "n+2", 4) == 0 || std::memcmp(h + 4, "ni2", 4) == 0);
}

VolumeFormat detectFile(const std::string& path) {
    const std::string ext = extensionOf(path);
    const std::string dext = doubleExtensionOf(path);
    if (ext == ".nrrd" || ext == ".nhdr") return VolumeFormat::Nrrd;
    if (ext == ".mha" || ext == ".mhd") return VolumeFormat::MetaImage;
    if (ext == ".nii" || dext == ".nii.gz" || ext == ".hdr" || dext == ".hdr.gz")
        return VolumeFormat::Nifti;
    if (ext == ".mgh" || ext == ".mgz" || dext == ".mgh.gz") return VolumeFormat::Mgh;
    if (isImageExtension(ext)) return VolumeFormat::SliceStack;
    if (ext == ".dcm" || ext == ".dicom" || ext == ".ima") return VolumeFormat::Dicom;
    if (ext == ".h5" || ext == ".hdf5" || ext == ".hdf") return VolumeFormat::BrickStore;
    const std::string prefix = readFilePrefix(path, 1024);
    if (prefix.rfind("\x89HDF\r\n\x1a\n", 0) == 0) return VolumeFormat::BrickStore;
    if (ext == ".xml" && prefix.find("<SpimData") != std::string::npos)
        return VolumeFormat::BrickStore;
    const auto* p = reinterpret_cast<const std::uint8_t*>(prefix.data());
    if (prefix.rfind("NRRD000", 0) == 0) return VolumeFormat::Nrrd;
    if (looksLikeNifti(p, prefix.size())) return VolumeFormat::Nifti;
    if (prefix.size() >= 2 && p[0] == 0x1F && p[1] == 0x8B) {
        try {
            FileByteSource file(path, 0);
            InflateByteSource z(std::make_unique<FileByteSource>(path, 0));
            std::uint8_t h[352];
            const std::size_t got = z.readSome(h, sizeof h);
            if (looksLikeNifti(h, got)) return VolumeFormat::Nifti;
        } catch (const Error&) {
        }
    }
    if (looksLikeDicom(prefix)) return VolumeFormat::Dicom;
    if (imageFormatOf(p, prefix.size()) != ImageFormat::Unknown) return VolumeFormat::SliceStack;
    const std::string lower = toLower(prefix);
    if (lower.find("ndims") != std::string::npos &&
        lower.find("elementdatafile") != std::string::npos)
        return VolumeFormat::MetaImage;
    if (prefix.empty()) throw Error(path, "is empty or cannot be read");
    throw Error(path,
                "unrecognised file format (not DICOM, NRRD, MetaImage, NIfTI, MGH or an image)");
}

LoadedVolume dispatch(VolumeFormat format, LoadContext& ctx) {
    const LoadRequest& r = ctx.request;
    switch (format) {
        case VolumeFormat::Dicom:
            return loadDicom(ctx);
        case VolumeFormat::SliceStack:
            return loadSliceStack(ctx);
        case VolumeFormat::Nrrd:
            return loadNrrd(r.path, ctx);
        case VolumeFormat::MetaImage:
            return loadMetaImage(r.path, ctx);
        case VolumeFormat::Nifti:
            return loadNifti(r.path, ctx);
        case VolumeFormat::Raw:
            return loadRaw(r.path, ctx);
        case VolumeFormat::BrickStore:
            return loadBrickStore(r.path, ctx);
        case VolumeFormat::Mgh:
            return loadMgh(r.path, ctx);
        case VolumeFormat::Auto:
            break;
    }
    throw Error(r.path, "no format to read");
}

// The request with the format resolved and a single image turned into a one-file stack.
LoadRequest resolve(const LoadRequest& request, VolumeFormat& format) {
    LoadRequest r = request;
    format = r.format;
    if (format == VolumeFormat::Auto) {
        if (!r.files.empty()) {
            format = isImageExtension(extensionOf(r.files.front())) ? VolumeFormat::SliceStack
                                                                    : VolumeFormat::Dicom;
        } else {
            format = detectFormat(r.path);
        }
    }
    std::error_code ec;
    if (format == VolumeFormat::SliceStack && r.files.empty() && fs::is_regular_file(r.path, ec)) {
        r.files = {r.path};
    }
    if (r.path.empty() && r.files.empty()) throw Error("no file or folder given");
    if (format == VolumeFormat::Raw && glm::any(glm::lessThan(r.raw.dims, glm::ivec3(1)))) {
        throw Error(r.path, "raw data needs its layout (dimensions and element type)");
    }
    return r;
}

// Every string a reader returns becomes valid UTF-8 here, whatever the file held (a NRRD
// "content" field, a NIfTI description, a non-UTF-8 file name in a warning), so JSON, Qt and
// project files never see anything else. DICOM text is converted earlier, from its declared
// character set (DicomText).
void makeUtf8(std::string& s) { s = utf8OrLatin1(s); }

void makeUtf8(VolumeMetadata& m) {
    for (std::string* s : {&m.modality, &m.patientName, &m.patientId, &m.studyDescription,
                           &m.seriesDescription, &m.seriesUid, &m.transferSyntax, &m.units})
        makeUtf8(*s);
    for (std::string& w : m.warnings) makeUtf8(w);
    for (std::string& h : m.headerHints) makeUtf8(h);
}

// The id stays as it is: it is what LoadRequest::seriesId must give back.
void makeUtf8(SeriesInfo& s) {
    for (std::string* t : {&s.seriesUid, &s.description, &s.modality, &s.patientName,
                           &s.studyDescription, &s.problem})
        makeUtf8(*t);
    for (std::string& n : s.notes) makeUtf8(n);
}

std::string subjectOf(const LoadRequest& r) {
    return r.path.empty() && !r.files.empty() ? r.files.front() : r.path;
}

// Formats without a modality get the one their hints (the file name among them) and values
// point to, said as inferred.
void inferMissingModality(LoadedVolume& v, const LoadRequest& r) {
    if (!v.volume) return;
    v.metadata.headerHints.push_back(utf8OrLatin1(fs::path(subjectOf(r)).filename().string()));
    if (!v.metadata.modality.empty()) return;
    const InferredModality m = inferModality(*v.volume, modalityHints(v));
    v.metadata.modality = m.modality;
    v.metadata.modalityInferredFrom = m.reason;
}

}  // namespace

std::string_view formatName(VolumeFormat f) {
    switch (f) {
        case VolumeFormat::Auto:
            return "auto";
        case VolumeFormat::Dicom:
            return "dicom";
        case VolumeFormat::SliceStack:
            return "slices";
        case VolumeFormat::Nrrd:
            return "nrrd";
        case VolumeFormat::MetaImage:
            return "metaimage";
        case VolumeFormat::Nifti:
            return "nifti";
        case VolumeFormat::Raw:
            return "raw";
        case VolumeFormat::BrickStore:
            return "store";
        case VolumeFormat::Mgh:
            return "mgh";
    }
    return "?";
}

std::optional<VolumeFormat> formatFromName(std::string_view name) {
    for (VolumeFormat f : {VolumeFormat::Auto, VolumeFormat::Dicom, VolumeFormat::SliceStack,
                           VolumeFormat::Nrrd, VolumeFormat::MetaImage, VolumeFormat::Nifti,
                           VolumeFormat::Raw, VolumeFormat::BrickStore, VolumeFormat::Mgh}) {
        if (formatName(f) == name) return f;
    }
    return std::nullopt;
}

VolumeFormat detectFormat(const std::string& path) {
    std::error_code ec;
    if (path.empty()) throw Error("no file or folder given");
    if (!fs::exists(path, ec)) throw Error(path, "does not exist");
    if (!fs::is_directory(path, ec)) return detectFile(path);
    const std::vector<std::string> files = listFiles(path);
    const auto images = std::count_if(files.begin(), files.end(), [](const std::string& f) {
        return isImageExtension(extensionOf(f));
    });
    if (images >= 2) return VolumeFormat::SliceStack;
    std::size_t checked = 0;
    for (const auto& f : listFilesRecursive(path, 1000000)) {
        if (looksLikeDicom(readFilePrefix(f, 256))) return VolumeFormat::Dicom;
        if (++checked > 5000) break;
    }
    if (images == 1) return VolumeFormat::SliceStack;
    throw Error(path, "holds neither DICOM files nor PNG, JPEG, BMP or TIFF slices");
}

namespace {

// Reads with a reader, turning every failure into an Error naming the file.
LoadedVolume dispatchGuarded(VolumeFormat format, LoadContext& ctx) {
    const std::string subject = subjectOf(ctx.request);
    try {
        return dispatch(format, ctx);
    } catch (const std::bad_alloc&) {
        throw Error(subject, "out of memory (lower the memory budget to downsample)");
    } catch (const std::length_error&) {
        throw Error(subject, "out of memory (lower the memory budget to downsample)");
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        // A reader library's own exception on damaged input: still an error naming the file.
        throw Error(subject, std::string("could not be read (") + e.what() + ")");
    }
}

}  // namespace

LoadedVolume loadVolumeWith(const LoadRequest& request, SampleFilter filter) {
    VolumeFormat format;
    const LoadRequest r = resolve(request, format);
    Progress progress(r.progress, subjectOf(r));
    LoadContext ctx{r, progress, filter};
    LoadedVolume out = dispatchGuarded(format, ctx);
    progress.done();
    makeUtf8(out.metadata);
    makeUtf8(out.volume->description);
    inferMissingModality(out, r);
    return out;
}

LoadedVolume loadVolume(const LoadRequest& request) {
    return loadVolumeWith(request, SampleFilter::Box);
}

LoadedVolume streamVolume(const LoadRequest& request, SliceSink& image, SliceSink& labels,
                          Progress& progress) {
    VolumeFormat format;
    const LoadRequest r = resolve(request, format);
    LoadContext ctx{r, progress, SampleFilter::Box};
    ctx.imageSink = &image;
    ctx.labelSink = &labels;
    LoadedVolume out = dispatchGuarded(format, ctx);
    makeUtf8(out.metadata);
    return out;
}

namespace {

std::vector<SeriesInfo> scanSeriesUnguarded(const LoadRequest& request) {
    VolumeFormat format;
    const LoadRequest r = resolve(request, format);
    Progress progress(r.progress, subjectOf(r));
    LoadContext ctx{r, progress, SampleFilter::Box};
    if (format == VolumeFormat::Dicom) {
        auto out = scanDicom(ctx);
        progress.done();
        return out;
    }
    // Other formats hold one volume; describe it from a load.
    const LoadedVolume v = dispatch(format, ctx);
    progress.done();
    SeriesInfo s;
    s.id = "";
    s.description =
        v.metadata.seriesDescription.empty() ? v.volume->description : v.metadata.seriesDescription;
    s.modality = v.metadata.modality;
    s.fileCount = v.metadata.fileCount;
    s.frameCount = std::size_t(v.metadata.sourceDims.z);
    s.dims = v.metadata.sourceDims;
    s.spacing = glm::dvec3(glm::length(glm::dvec3(v.metadata.sourceWorldFromVoxel[0])),
                           glm::length(glm::dvec3(v.metadata.sourceWorldFromVoxel[1])),
                           glm::length(glm::dvec3(v.metadata.sourceWorldFromVoxel[2])));
    s.origin = glm::dvec3(v.metadata.sourceWorldFromVoxel[3]);
    s.direction = v.volume->direction();
    s.notes = v.metadata.warnings;
    return {s};
}

}  // namespace

std::vector<SeriesInfo> scanSeries(const LoadRequest& request) {
    try {
        std::vector<SeriesInfo> out = scanSeriesUnguarded(request);
        for (SeriesInfo& s : out) makeUtf8(s);
        return out;
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw Error(request.path, "out of memory");
    } catch (const std::exception& e) {
        throw Error(request.path, std::string("could not be read (") + e.what() + ")");
    }
}

glm::dmat3 directionFromAxisCodes(std::string_view codes) {
    if (codes.size() != 3)
        throw Error("orientation '" + std::string(codes) +
                    "' needs three letters of L/R, P/A, S/I");
    glm::dmat3 d(0.0);
    bool used[3] = {false, false, false};
    for (int a = 0; a < 3; ++a) {
        const char c = char(std::toupper((unsigned char)codes[std::size_t(a)]));
        int axis;
        double sign;
        switch (c) {
            case 'L':
                axis = 0, sign = 1;
                break;
            case 'R':
                axis = 0, sign = -1;
                break;
            case 'P':
                axis = 1, sign = 1;
                break;
            case 'A':
                axis = 1, sign = -1;
                break;
            case 'S':
                axis = 2, sign = 1;
                break;
            case 'I':
                axis = 2, sign = -1;
                break;
            default:
                throw Error("orientation '" + std::string(codes) + "': '" + std::string(1, c) +
                            "' is not one of L R P A S I");
        }
        if (used[axis]) throw Error("orientation '" + std::string(codes) + "' names an axis twice");
        used[axis] = true;
        d[a][axis] = sign;
    }
    return d;
}

}  // namespace diaphane::io
