#include "DicomFile.h"

// DCMTK needs its configuration header first.
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfcache.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcxfer.h>
#include <dcmtk/dcmjpeg/djdecode.h>
#include <dcmtk/dcmjpls/djdecode.h>
#include <dcmtk/oflog/oflog.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>

#include "DicomFragments.h"
#include "DicomRle.h"
#include "DicomText.h"
#include "FileUtil.h"
#include "Jpeg2000.h"
#include "core/Error.h"

namespace diaphane::io {
namespace {

constexpr int kMaxFrames = 100000;

// Code strings, UIDs and numbers: the default repertoire (no conversion), padding removed.
std::string str(DcmItem* item, const DcmTagKey& tag) { return DicomText("").value(item, tag); }

// The first value of a multi-valued string attribute.
std::string first(DcmItem* item, const DcmTagKey& tag) {
    return DicomText("").firstValue(item, tag);
}

std::optional<double> number(DcmItem* item, const DcmTagKey& tag, unsigned long pos = 0) {
    Float64 v;
    if (!item || item->findAndGetFloat64(tag, v, pos).bad() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

std::optional<long> integer(DcmItem* item, const DcmTagKey& tag) {
    Uint16 u;
    if (item && item->findAndGetUint16(tag, u).good()) return long(u);
    const std::string s = first(item, tag);
    if (s.empty()) return std::nullopt;
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (end != s.c_str() + s.size()) return std::nullopt;
    return v;
}

std::optional<glm::dvec3> vec3(DcmItem* item, const DcmTagKey& tag, unsigned long offset = 0) {
    glm::dvec3 v;
    for (int a = 0; a < 3; ++a) {
        const auto x = number(item, tag, offset + unsigned(a));
        if (!x) return std::nullopt;
        v[a] = *x;
    }
    return v;
}

DcmItem* sequenceItem(DcmItem* item, const DcmTagKey& seq, unsigned long index = 0) {
    DcmItem* out = nullptr;
    if (!item || item->findAndGetSequenceItem(seq, out, long(index)).bad()) return nullptr;
    return out;
}

// Orientation from a 6-value ImageOrientationPatient; rejects degenerate values.
void readOrientation(DcmItem* item, DicomFrame& f) {
    const auto r = vec3(item, DCM_ImageOrientationPatient, 0);
    const auto c = vec3(item, DCM_ImageOrientationPatient, 3);
    if (!r || !c) return;
    const double lr = glm::length(*r), lc = glm::length(*c);
    if (lr < 0.5 || lc < 0.5 || lr > 2 || lc > 2) return;
    const glm::dvec3 rn = *r / lr, cn = *c / lc;
    if (std::abs(glm::dot(rn, cn)) > 0.05) return;  // not perpendicular: unusable
    f.rowDirection = rn;
    f.columnDirection = cn;
}

void readPixelSpacing(DcmItem* item, DicomFrame& f) {
    for (const DcmTagKey& tag :
         {DCM_PixelSpacing, DCM_ImagerPixelSpacing, DCM_NominalScannedPixelSpacing}) {
        const auto rowSpacing = number(item, tag, 0), colSpacing = number(item, tag, 1);
        if (rowSpacing && colSpacing && *rowSpacing > 0 && *colSpacing > 0) {
            f.pixelSpacing = glm::dvec2(*colSpacing, *rowSpacing);
            return;
        }
    }
}

void readRescale(DcmItem* item, DicomFrame& f) {
    const auto s = number(item, DCM_RescaleSlope), i = number(item, DCM_RescaleIntercept);
    if (s || i) {
        f.slope = s.value_or(1.0);
        f.intercept = i.value_or(0.0);
        f.hasRescale = true;
        if (f.slope == 0.0) f.slope = 1.0;  // a zero slope is a writer's bug, not data
    }
    const std::string t = str(item, DCM_RescaleType);
    if (!t.empty()) f.rescaleType = t;
}

void readWindow(DcmItem* item, DicomFrame& f) {
    const auto c = number(item, DCM_WindowCenter), w = number(item, DCM_WindowWidth);
    if (c && w && *w > 0) {
        f.windowCenter = c;
        f.windowWidth = w;
    }
}

std::string transferSyntaxName(E_TransferSyntax xfer, const std::string& uid) {
    if (xfer != EXS_Unknown) return DcmXfer(xfer).getXferName();
    const char* name = dcmFindNameOfUID(uid.c_str());
    return name ? name : (uid.empty() ? "unknown" : uid);
}

bool isJpeg2000(E_TransferSyntax x) {
    return x == EXS_JPEG2000LosslessOnly || x == EXS_JPEG2000 ||
           x == EXS_JPEG2000MulticomponentLosslessOnly || x == EXS_JPEG2000Multicomponent;
}

}  // namespace

struct ParsedDicom {
    DcmFileFormat file;
    DcmDataset* ds = nullptr;
    std::unique_ptr<DicomText> text;  // the dataset's Specific Character Set
    std::string damaged;              // why only the header could be read
    E_TransferSyntax xfer = EXS_Unknown;
    std::string tsUid;
    /// The file's first frame as readDicomHeader read it (kept with the file for the decode).
    std::vector<DicomFrame> first;
};

void ParsedDicomDeleter::operator()(ParsedDicom* p) const { delete p; }

namespace {

// Throws unless the file parses. With allowDamaged, a file whose header parsed but whose
// reading failed after it (a truncated copy ends inside its pixel data) is kept, with why in
// l.damaged, so that the series can say which of its slices is damaged.
void load(const std::string& path, ParsedDicom& l, bool allowDamaged = false,
          const std::string* knownPrefix = nullptr) {
    initDcmtk();
    const std::string prefix = knownPrefix ? *knownPrefix : readFilePrefix(path, 256);
    if (!looksLikeDicom(prefix)) {
        ReadOnlyFile probe(path);  // a clear error for missing or unreadable files
        throw Error(path, "not a DICOM file (no DICM marker and no DICOM tags at the start)");
    }
    // Values over 4 KiB (pixel data) stay in the file until they are used.
    const OFCondition st =
        l.file.loadFile(OFFilename(path.c_str()), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect);
    l.ds = l.file.getDataset();
    if (st.bad()) {
        const bool header = l.ds && l.ds->tagExists(DCM_PixelData) && l.ds->tagExists(DCM_Rows) &&
                            l.ds->tagExists(DCM_Columns);
        if (!allowDamaged || !header) {
            throw Error(path, std::string("cannot read the DICOM file: ") + st.text());
        }
        const std::string size = std::to_string(ReadOnlyFile(path).size());
        l.damaged =
            st == EC_StreamNotifyClient
                ? "truncated: the file ends after " + size + " bytes, inside its pixel data"
                : "the file (" + size + " bytes) breaks off in its pixel data (" + st.text() + ")";
    }
    l.text = std::make_unique<DicomText>(l.ds);
    l.xfer = l.ds->getOriginalXfer();
    l.tsUid = str(l.file.getMetaInfo(), DCM_TransferSyntaxUID);
    if (l.tsUid.empty() && l.xfer != EXS_Unknown) l.tsUid = DcmXfer(l.xfer).getXferID();
}

std::vector<DicomFrame> framesOf(ParsedDicom& l, const std::string& path, std::string& notImage) {
    DcmDataset* ds = l.ds;
    DicomFrame f;
    f.path = path;
    f.seriesUid = str(ds, DCM_SeriesInstanceUID);
    f.studyUid = str(ds, DCM_StudyInstanceUID);
    f.sopClassUid = str(ds, DCM_SOPClassUID);
    f.modality = str(ds, DCM_Modality);
    f.seriesDescription = l.text->value(ds, DCM_SeriesDescription);
    f.studyDescription = l.text->value(ds, DCM_StudyDescription);
    f.patientName = l.text->value(ds, DCM_PatientName);
    f.patientId = l.text->value(ds, DCM_PatientID);
    f.textProblem = l.text->problem();
    f.damaged = l.damaged;
    f.seriesNumber = int(integer(ds, DCM_SeriesNumber).value_or(0));
    f.instanceNumber = int(integer(ds, DCM_InstanceNumber).value_or(0));
    f.temporalPosition = int(integer(ds, DCM_TemporalPositionIdentifier).value_or(0));
    f.transferSyntaxUid = l.tsUid;
    f.transferSyntaxName = transferSyntaxName(l.xfer, l.tsUid);
    f.encapsulated = l.xfer != EXS_Unknown && DcmXfer(l.xfer).isEncapsulated();

    DcmElement* pixel = nullptr;
    f.hasPixelData = ds->findAndGetElement(DCM_PixelData, pixel).good();
    if (f.hasPixelData && !f.encapsulated) f.pixelDataLength = pixel->getLength();
    const auto rows = integer(ds, DCM_Rows), cols = integer(ds, DCM_Columns);
    if (!f.hasPixelData || !rows || !cols) {
        const bool floatPixels =
            ds->tagExists(DCM_FloatPixelData) || ds->tagExists(DCM_DoubleFloatPixelData);
        const std::string what =
            f.modality.empty() ? std::string("a DICOM object") : "a " + f.modality + " object";
        if (floatPixels) {
            notImage = "float pixel data (parametric maps) is not supported";
        } else if (f.hasPixelData) {
            notImage = "not a readable image: " + what + " with pixel data but no Rows/Columns";
        } else {
            notImage = "no image: " + what + " without pixel data";
        }
        return {};
    }
    f.rows = int(*rows);
    f.columns = int(*cols);
    f.samplesPerPixel = int(integer(ds, DCM_SamplesPerPixel).value_or(1));
    f.bitsAllocated = int(integer(ds, DCM_BitsAllocated).value_or(0));
    f.bitsStored = int(integer(ds, DCM_BitsStored).value_or(f.bitsAllocated));
    f.highBit = int(integer(ds, DCM_HighBit).value_or(f.bitsStored - 1));
    f.pixelRepresentation = int(integer(ds, DCM_PixelRepresentation).value_or(0));
    f.planarConfiguration = int(integer(ds, DCM_PlanarConfiguration).value_or(0));
    f.photometric = str(ds, DCM_PhotometricInterpretation);
    if (f.photometric.empty()) f.photometric = f.samplesPerPixel == 3 ? "RGB" : "MONOCHROME2";
    f.sliceThickness = number(ds, DCM_SliceThickness).value_or(0.0);
    f.spacingBetweenSlices = number(ds, DCM_SpacingBetweenSlices).value_or(0.0);
    f.hasModalityLut = ds->tagExists(DCM_ModalityLUTSequence);
    readRescale(ds, f);
    readWindow(ds, f);
    if (const auto scaling = number(ds, DCM_DoseGridScaling); scaling && *scaling > 0) {
        f.slope = *scaling;
        f.intercept = 0.0;
        f.hasRescale = true;
        f.rescaleType = "Gy";
    }
    f.position = vec3(ds, DCM_ImagePositionPatient);
    readOrientation(ds, f);
    readPixelSpacing(ds, f);

    long frames = 1;
    if (ds->tagExists(DCM_NumberOfFrames)) {
        const std::string text = first(ds, DCM_NumberOfFrames);
        char* end = nullptr;
        frames = std::strtol(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size()) {
            throw Error(path, "NumberOfFrames '" + text + "' is not a number");
        }
        if (frames < 1 || frames > kMaxFrames) {
            throw Error(path, "NumberOfFrames " + text + " is out of range");
        }
    }
    f.fileFrames = int(frames);

    // Enhanced multi-frame: per-frame functional groups override the shared ones.
    DcmItem* shared = sequenceItem(ds, DCM_SharedFunctionalGroupsSequence);
    DcmSequenceOfItems* perFrame = nullptr;
    if (ds->findAndGetSequence(DCM_PerFrameFunctionalGroupsSequence, perFrame).bad())
        perFrame = nullptr;
    if (perFrame && perFrame->card() != unsigned(frames)) {
        throw Error(path, "PerFrameFunctionalGroupsSequence has " +
                              std::to_string(perFrame->card()) + " items for " +
                              std::to_string(frames) + " frames");
    }
    // Legacy multi-frame geometry: GridFrameOffsetVector (RT dose, some NM/CT).
    std::vector<double> offsets;
    for (unsigned long k = 0; k < unsigned(frames); ++k) {
        const auto o = number(ds, DCM_GridFrameOffsetVector, k);
        if (!o) break;
        offsets.push_back(*o);
    }
    std::vector<DicomFrame> out;
    out.reserve(std::size_t(frames));
    for (long k = 0; k < frames; ++k) {
        DicomFrame fr = f;
        fr.frame = int(k);
        if (shared || perFrame) {
            DcmItem* own = perFrame ? perFrame->getItem(unsigned(k)) : nullptr;
            auto macro = [&](const DcmTagKey& seq) -> DcmItem* {
                if (DcmItem* m = sequenceItem(own, seq)) return m;
                return sequenceItem(shared, seq);
            };
            if (DcmItem* m = macro(DCM_PlanePositionSequence)) {
                if (auto p = vec3(m, DCM_ImagePositionPatient)) fr.position = p;
            }
            if (DcmItem* m = macro(DCM_PlaneOrientationSequence)) readOrientation(m, fr);
            if (DcmItem* m = macro(DCM_PixelMeasuresSequence)) {
                readPixelSpacing(m, fr);
                if (auto t = number(m, DCM_SliceThickness)) fr.sliceThickness = *t;
                if (auto s = number(m, DCM_SpacingBetweenSlices)) fr.spacingBetweenSlices = *s;
            }
            if (DcmItem* m = macro(DCM_PixelValueTransformationSequence)) readRescale(m, fr);
            if (DcmItem* m = macro(DCM_FrameVOILUTSequence)) readWindow(m, fr);
            if (DcmItem* m = macro(DCM_FrameContentSequence)) {
                if (auto t = integer(m, DCM_TemporalPositionIndex)) fr.temporalPosition = int(*t);
            }
        } else if (frames > 1 && fr.position && fr.rowDirection) {
            const glm::dvec3 n = glm::cross(*fr.rowDirection, *fr.columnDirection);
            double o;
            if (offsets.size() == std::size_t(frames)) {
                // Relative offsets start at 0; absolute ones at the first frame's position.
                o = offsets[std::size_t(k)] - (offsets[0] != 0.0 ? offsets[0] : 0.0);
            } else {
                double dz = f.spacingBetweenSlices > 0 ? f.spacingBetweenSlices : f.sliceThickness;
                if (!(dz > 0)) dz = 1.0;
                o = double(k) * dz;
                fr.positionDerived = true;
            }
            fr.position = *f.position + o * n;
        }
        out.push_back(std::move(fr));
    }
    return out;
}

bool isLossyJpeg(E_TransferSyntax x) { return x == EXS_JPEGProcess1 || x == EXS_JPEGProcess2_4; }

std::uint64_t expectedFrameBytes(const DicomFrame& h, bool native) {
    const std::uint64_t pixels = std::uint64_t(h.rows) * std::uint64_t(h.columns);
    if (h.bitsAllocated == 1) return (pixels + 7) / 8;
    std::uint64_t samples = pixels * std::uint64_t(h.samplesPerPixel);
    if (native && (h.photometric == "YBR_FULL_422" || h.photometric == "YBR_PARTIAL_422")) {
        samples = pixels * 2;
    }
    return samples * std::uint64_t(h.bitsAllocated / 8);
}

}  // namespace

void initDcmtk() {
    static std::once_flag once;
    std::call_once(once, [] {
        // The library reports through diaphane::Error; DCMTK's own log would print to stderr.
        OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
        DJDecoderRegistration::registerCodecs();
        DJLSDecoderRegistration::registerCodecs();
        // RLE is decoded by DicomRle.cpp, not by DCMTK's codec.
    });
}

void checkPixelData(const DicomFrame& h, std::size_t maxFrameBytes) {
    if (h.rows < 1 || h.columns < 1) throw Error(h.path, "image has no rows or columns");
    if (h.samplesPerPixel != 1 && h.samplesPerPixel != 3) {
        throw Error(h.path,
                    std::to_string(h.samplesPerPixel) + " samples per pixel are not supported");
    }
    if (h.bitsAllocated != 1 && h.bitsAllocated != 8 && h.bitsAllocated != 16 &&
        h.bitsAllocated != 32) {
        throw Error(h.path,
                    "BitsAllocated " + std::to_string(h.bitsAllocated) + " is not supported");
    }
    if (h.bitsStored < 1 || h.bitsStored > h.bitsAllocated || h.highBit >= h.bitsAllocated ||
        h.highBit + 1 < h.bitsStored) {
        throw Error(h.path, "BitsStored " + std::to_string(h.bitsStored) + " / HighBit " +
                                std::to_string(h.highBit) + " do not fit BitsAllocated " +
                                std::to_string(h.bitsAllocated));
    }
    const bool native = !h.encapsulated;
    const std::uint64_t frameBytes = expectedFrameBytes(h, native);
    if (frameBytes > maxFrameBytes || frameBytes > std::numeric_limits<Uint32>::max() - 8) {
        throw Error(h.path, "a " + std::to_string(h.columns) + "x" + std::to_string(h.rows) +
                                " frame needs " + std::to_string(frameBytes >> 20) +
                                " MiB, more than the memory budget allows");
    }
    if (native) {
        const std::uint64_t pixels = std::uint64_t(h.rows) * std::uint64_t(h.columns);
        const std::uint64_t need = h.bitsAllocated == 1
                                       ? (pixels * std::uint64_t(h.fileFrames) + 7) / 8
                                       : frameBytes * std::uint64_t(h.fileFrames);
        if (h.pixelDataLength < need) {
            throw Error(h.path, "pixel data holds " + std::to_string(h.pixelDataLength) +
                                    " bytes, the header declares " + std::to_string(h.fileFrames) +
                                    " frame(s) of " + std::to_string(h.columns) + "x" +
                                    std::to_string(h.rows) + "x" +
                                    std::to_string(h.samplesPerPixel) + " at " +
                                    std::to_string(h.bitsAllocated) + " bits (" +
                                    std::to_string(need) + " bytes)");
        }
    }
}

bool looksLikeDicom(const std::string& p) {
    if (p.size() >= 132 && p.compare(128, 4, "DICM") == 0) return true;
    if (p.size() < 8) return false;
    const auto b = [&](std::size_t i) { return unsigned(static_cast<unsigned char>(p[i])); };
    const unsigned groupLe = b(0) | b(1) << 8, groupBe = b(0) << 8 | b(1);
    const unsigned elemLe = b(2) | b(3) << 8, elemBe = b(2) << 8 | b(3);
    const bool le = (groupLe == 0x0002 || groupLe == 0x0008) && elemLe < 0x0100;
    const bool be = groupBe == 0x0008 && elemBe < 0x0100;
    if (!le && !be) return false;
    // Explicit VR: two upper-case letters; implicit: a 4-byte length well below 64 KiB.
    const bool vr = std::isupper(int(b(4))) && std::isupper(int(b(5)));
    const unsigned lenLe = b(4) | b(5) << 8 | b(6) << 16 | b(7) << 24;
    return vr || lenLe < 0x10000;
}

DicomHeader readDicomHeader(const std::string& path, bool keepParsed, const std::string* prefix) {
    ParsedDicomPtr parsed(new ParsedDicom);
    ParsedDicom& l = *parsed;
    load(path, l, true, prefix);
    DicomHeader h;
    h.frames = framesOf(l, path, h.notImage);
    // A damaged file is parsed again (strictly) if its frames are ever decoded.
    if (keepParsed && !h.frames.empty() && l.damaged.empty()) {
        l.first.assign(h.frames.begin(), h.frames.begin() + 1);
        h.parsed = std::move(parsed);
    }
    return h;
}

void decodeDicomFrames(const std::string& path, std::vector<int> frames, std::size_t maxFrameBytes,
                       const std::function<void(int, DecodedFrame&)>& sink, ParsedDicomPtr parsed,
                       const std::function<std::uint8_t*(int, std::size_t)>& place) {
    if (!parsed) {
        parsed.reset(new ParsedDicom);
        load(path, *parsed);
    }
    ParsedDicom& l = *parsed;
    std::string notImage;
    const std::vector<DicomFrame> header = l.first.empty() ? framesOf(l, path, notImage) : l.first;
    if (header.empty()) throw Error(path, notImage);
    const DicomFrame& h = header.front();
    const std::string ts = h.transferSyntaxName;
    checkPixelData(h, maxFrameBytes);
    for (int f : frames) {
        if (f < 0 || f >= h.fileFrames)
            throw Error(path, "frame " + std::to_string(f) + " does not exist");
    }
    std::sort(frames.begin(), frames.end());
    const bool native = !h.encapsulated;
    const std::uint64_t frameBytes = expectedFrameBytes(h, native);
    DcmElement* element = nullptr;
    if (l.ds->findAndGetElement(DCM_PixelData, element).bad() || !element) {
        throw Error(path, "no pixel data");
    }
    auto* pixelData = dynamic_cast<DcmPixelData*>(element);
    const int bps = h.bitsAllocated <= 8 ? 1 : h.bitsAllocated / 8;

    if (native) {
        const std::uint64_t pixels = std::uint64_t(h.rows) * std::uint64_t(h.columns);
        const std::uint64_t need = h.bitsAllocated == 1
                                       ? (pixels * std::uint64_t(h.fileFrames) + 7) / 8
                                       : frameBytes * std::uint64_t(h.fileFrames);
        const std::uint64_t have = element->getLength();
        // A deflated dataset is inflated in memory and may be larger than its file.
        std::error_code ec;
        std::uint64_t fileSize = std::filesystem::file_size(path, ec);
        if (ec) fileSize = ReadOnlyFile(path).size();  // an error naming the file, or the size
        const bool deflated = l.xfer == EXS_DeflatedLittleEndianExplicit;
        if (have < need || (!deflated && have > fileSize)) {
            throw Error(path, "pixel data holds " + std::to_string(have) +
                                  " bytes, the header declares " + std::to_string(h.fileFrames) +
                                  " frame(s) of " + std::to_string(h.columns) + "x" +
                                  std::to_string(h.rows) + "x" + std::to_string(h.samplesPerPixel) +
                                  " at " + std::to_string(h.bitsAllocated) + " bits (" +
                                  std::to_string(need) + " bytes)");
        }
        // The whole pixel data in memory, read by DCMTK when a frame first needs it.
        const std::uint8_t* all = nullptr;
        auto loaded = [&]() -> const std::uint8_t* {
            if (all) return all;
            if (bps == 1) {
                Uint8* d = nullptr;
                if (element->getUint8Array(d).bad() || !d)
                    throw Error(path, "cannot read the pixel data");
                all = d;
            } else {
                Uint16* d = nullptr;
                if (element->getUint16Array(d).bad() || !d)
                    throw Error(path, "cannot read the pixel data");
                all = reinterpret_cast<const std::uint8_t*>(d);
            }
            return all;
        };
        // DCMTK swaps 16-bit words to host order; 32-bit big-endian values then have their
        // two words in the wrong order.
        const bool swapWords = bps == 4 && DcmXfer(l.xfer).getByteOrder() == EBO_BigEndian;
        // Samples already in host order may be read from the file straight into the caller's
        // buffer (place), one frame at a time, without DCMTK's copy of the whole pixel data.
        const bool hostOrder = DcmXfer(l.xfer).getByteOrder() == gLocalByteOrder && bps <= 2;
        DcmFileCache cache;
        for (int f : frames) {
            DecodedFrame d;
            d.bytesPerSample = bps;
            d.photometric = h.photometric;
            d.planarConfiguration = h.planarConfiguration;
            d.bitsStored = h.bitsStored;
            d.chromaSubsampled =
                h.photometric == "YBR_FULL_422" || h.photometric == "YBR_PARTIAL_422";
            std::uint8_t* to = h.bitsAllocated != 1 && hostOrder && place
                                   ? place(f, std::size_t(frameBytes))
                                   : nullptr;
            if (to) {
                if (element
                        ->getPartialValue(to, Uint32(std::uint64_t(f) * frameBytes),
                                          Uint32(frameBytes), &cache)
                        .bad())
                    throw Error(path, "cannot read the pixel data");
                d.view = to;
                d.viewSize = std::size_t(frameBytes);
            } else if (h.bitsAllocated == 1) {
                const std::uint8_t* data = loaded();
                d.bytes.resize(std::size_t(pixels));
                const std::uint64_t bit0 = std::uint64_t(f) * pixels;
                for (std::uint64_t p = 0; p < pixels; ++p) {
                    const std::uint64_t bit = bit0 + p;
                    d.bytes[std::size_t(p)] = (data[bit >> 3] >> (bit & 7)) & 1;
                }
            } else if (!swapWords) {
                d.view = loaded() + std::size_t(f) * std::size_t(frameBytes);
                d.viewSize = std::size_t(frameBytes);
            } else {
                const std::uint8_t* src = loaded() + std::size_t(f) * std::size_t(frameBytes);
                d.bytes.assign(src, src + frameBytes);
                for (std::size_t i = 0; i + 3 < d.bytes.size(); i += 4) {
                    std::swap(d.bytes[i], d.bytes[i + 2]);
                    std::swap(d.bytes[i + 1], d.bytes[i + 3]);
                }
            }
            sink(f, d);
        }
        return;
    }

    if (!pixelData) throw Error(path, "pixel data is not in a form that can be decoded");
    const auto frameSubject = [&](int f) {
        return path + (h.fileFrames > 1 ? " frame " + std::to_string(f + 1) : "");
    };
    if (l.xfer == EXS_RLELossless) {
        const auto seq = pixelSequence(pixelData, l.xfer, path);
        const auto ranges = frameFragments(seq, h.fileFrames, path);
        const std::uint64_t pixels = std::uint64_t(h.rows) * std::uint64_t(h.columns);
        const bool bits = h.bitsAllocated == 1;
        for (int f : frames) {
            const std::vector<std::uint8_t> stream =
                frameStream(seq, ranges[std::size_t(f)], 2 * maxFrameBytes, path, "RLE");
            DecodedFrame d;
            d.bytesPerSample = bps;
            d.photometric = h.photometric;
            d.planarConfiguration = 0;
            d.bitsStored = h.bitsStored;
            d.bytes = decodeDicomRle(stream.data(), stream.size(),
                                     bits ? std::size_t((pixels + 7) / 8) : std::size_t(pixels),
                                     bits ? 1 : h.samplesPerPixel, bps, frameSubject(f));
            if (bits) d.bytes = unpackBits(d.bytes.data(), pixels);
            sink(f, d);
        }
        return;
    }
    if (isJpeg2000(l.xfer)) {
        const auto seq = pixelSequence(pixelData, l.xfer, path);
        const auto ranges = frameFragments(seq, h.fileFrames, path);
        for (int f : frames) {
            const std::vector<std::uint8_t> stream =
                frameStream(seq, ranges[std::size_t(f)], maxFrameBytes, path, "JPEG 2000");
            const Jpeg2000Image img = decodeJpeg2000(stream.data(), stream.size(), h.columns,
                                                     h.rows, h.samplesPerPixel, frameSubject(f));
            DecodedFrame d;
            d.bytesPerSample = bps;
            d.photometric =
                h.photometric == "YBR_RCT" || h.photometric == "YBR_ICT" ? "RGB" : h.photometric;
            d.planarConfiguration = 0;
            // Writers often declare a 16-bit codestream for 12-bit data; the codestream's
            // precision only matters when the values use it.
            const int bs = h.bitsStored;
            const double lo = img.isSigned ? -std::ldexp(1.0, bs - 1) : 0.0;
            const double hi =
                img.isSigned ? std::ldexp(1.0, bs - 1) - 1.0 : std::ldexp(1.0, bs) - 1.0;
            const bool fits =
                std::all_of(img.samples.begin(), img.samples.end(),
                            [&](std::int32_t v) { return double(v) >= lo && double(v) <= hi; });
            d.bitsStored = fits ? bs : std::max(bs, std::min(img.precision, h.bitsAllocated));
            d.bytes.resize(img.samples.size() * std::size_t(bps));
            for (std::size_t i = 0; i < img.samples.size(); ++i) {
                // The value's bits as the DICOM pixel module would store them; the common
                // conversion then applies BitsStored and PixelRepresentation.
                const std::uint32_t v = std::uint32_t(img.samples[i]);
                if (bps == 1) {
                    d.bytes[i] = std::uint8_t(v);
                } else if (bps == 2) {
                    const std::uint16_t w = std::uint16_t(v);
                    std::memcpy(&d.bytes[i * 2], &w, 2);
                } else {
                    std::memcpy(&d.bytes[i * 4], &v, 4);
                }
            }
            sink(f, d);
        }
        return;
    }

    if (l.xfer >= EXS_JPEGProcess1 && l.xfer <= EXS_JPEGProcess14SV1) {
        checkJpegFragments(pixelSequence(pixelData, l.xfer, path), path);
    }
    Uint32 frameSize = 0;
    if (pixelData->getUncompressedFrameSize(l.ds, frameSize).bad() || frameSize < frameBytes) {
        throw Error(path, "cannot determine the frame size");
    }
    std::vector<std::uint8_t> buffer((std::size_t(frameSize) + 1) & ~std::size_t(1));
    Uint32 startFragment = 0;
    int previous = -2;
    for (int f : frames) {
        if (f != previous + 1) startFragment = 0;  // let DCMTK find the fragment
        OFString colorModel;
        const OFCondition st = pixelData->getUncompressedFrame(
            l.ds, Uint32(f), startFragment, buffer.data(), Uint32(buffer.size()), colorModel);
        if (st.bad()) {
            if (st == EC_CannotChangeRepresentation)
                throw Error(path, "unsupported transfer syntax: " + ts);
            throw Error(path, "cannot decode frame " + std::to_string(f + 1) + " (" + ts +
                                  "): " + st.text());
        }
        previous = f;
        DecodedFrame d;
        d.bytesPerSample = bps;
        d.photometric = colorModel.empty() ? h.photometric : std::string(colorModel.c_str());
        d.planarConfiguration = int(integer(l.ds, DCM_PlanarConfiguration).value_or(0));
        d.bitsStored = h.bitsStored;
        // DCMTK converts streams labelled YBR; one labelled RGB it leaves alone.
        if (h.photometric == "RGB" && d.photometric == "RGB" && h.samplesPerPixel == 3 &&
            isLossyJpeg(l.xfer)) {
            DcmPixelSequence* seq = nullptr;
            DcmPixelItem* first = nullptr;
            Uint8* bytes = nullptr;
            if (pixelData->getEncapsulatedRepresentation(l.xfer, nullptr, seq).good() && seq &&
                seq->card() > 1 && seq->getItem(first, 1).good() &&
                first->getUint8Array(bytes).good() && bytes &&
                jpegStreamIsYcbcr(bytes, first->getLength())) {
                d.photometric = "YBR_FULL";
            }
        }
        if (h.bitsAllocated == 1) {
            d.bytes = unpackBits(buffer.data(), std::uint64_t(h.rows) * std::uint64_t(h.columns));
        } else {
            d.view = buffer.data();
            d.viewSize = std::size_t(frameBytes);
        }
        sink(f, d);
    }
}

}  // namespace diaphane::io
