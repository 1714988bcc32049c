// NRRD (teem.sourceforge.net/nrrd/format.html): attached (.nrrd) or detached (.nhdr) headers,
// raw/gzip/ascii encodings, either endianness, data split over files (LIST or a %d pattern),
// world space given as LPS, RAS or LAS.

#include <algorithm>
#include <cmath>
#include <map>

#include "FileUtil.h"
#include "PayloadFiles.h"
#include "Readers.h"
#include "core/Error.h"

namespace diaphane::io {
namespace {

constexpr std::size_t kMaxHeader = 1 << 20;
constexpr std::size_t kMaxFiles = 100000;

std::optional<ElementType> nrrdType(std::string t) {
    t = toLower(trim(t));
    static const std::map<std::string, ElementType> types = {
        {"signed char", ElementType::Int8},
        {"int8", ElementType::Int8},
        {"int8_t", ElementType::Int8},
        {"uchar", ElementType::UInt8},
        {"unsigned char", ElementType::UInt8},
        {"uint8", ElementType::UInt8},
        {"uint8_t", ElementType::UInt8},
        {"short", ElementType::Int16},
        {"short int", ElementType::Int16},
        {"signed short", ElementType::Int16},
        {"signed short int", ElementType::Int16},
        {"int16", ElementType::Int16},
        {"int16_t", ElementType::Int16},
        {"ushort", ElementType::UInt16},
        {"unsigned short", ElementType::UInt16},
        {"unsigned short int", ElementType::UInt16},
        {"uint16", ElementType::UInt16},
        {"uint16_t", ElementType::UInt16},
        {"int", ElementType::Int32},
        {"signed int", ElementType::Int32},
        {"int32", ElementType::Int32},
        {"int32_t", ElementType::Int32},
        {"uint", ElementType::UInt32},
        {"unsigned int", ElementType::UInt32},
        {"uint32", ElementType::UInt32},
        {"uint32_t", ElementType::UInt32},
        {"longlong", ElementType::Int64},
        {"long long", ElementType::Int64},
        {"long long int", ElementType::Int64},
        {"signed long long", ElementType::Int64},
        {"signed long long int", ElementType::Int64},
        {"int64", ElementType::Int64},
        {"int64_t", ElementType::Int64},
        {"ulonglong", ElementType::UInt64},
        {"unsigned long long", ElementType::UInt64},
        {"unsigned long long int", ElementType::UInt64},
        {"uint64", ElementType::UInt64},
        {"uint64_t", ElementType::UInt64},
        {"float", ElementType::Float32},
        {"double", ElementType::Float64},
    };
    const auto it = types.find(t);
    if (it == types.end()) return std::nullopt;
    return it->second;
}

// "(1,0,0) (0,1,0) none" -> vectors; "none" gives nullopt.
std::vector<std::optional<glm::dvec3>> parseVectors(const std::string& text,
                                                    const std::string& field,
                                                    const std::string& subject) {
    std::vector<std::optional<glm::dvec3>> out;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && std::isspace((unsigned char)text[i])) ++i;
        if (i >= text.size()) break;
        if (text[i] == '(') {
            const std::size_t close = text.find(')', i);
            if (close == std::string::npos) throw Error(subject, field + ": missing ')'");
            std::string inner = text.substr(i + 1, close - i - 1);
            std::vector<double> v;
            std::size_t start = 0;
            for (;;) {
                const std::size_t comma = inner.find(',', start);
                v.push_back(parseNumber(inner.substr(start, comma - start), field, subject, true));
                if (comma == std::string::npos) break;
                start = comma + 1;
                if (v.size() > 3) break;
            }
            if (v.size() != 3) throw Error(subject, field + ": vectors need 3 components");
            out.push_back(glm::dvec3(v[0], v[1], v[2]));
            i = close + 1;
        } else {
            std::size_t e = i;
            while (e < text.size() && !std::isspace((unsigned char)text[e])) ++e;
            if (toLower(text.substr(i, e - i)) != "none") {
                throw Error(subject, field + ": expected (x,y,z) or none");
            }
            out.push_back(std::nullopt);
            i = e;
        }
        if (out.size() > 16) throw Error(subject, field + ": too many vectors");
    }
    return out;
}

bool isRangeKind(std::string kind) {
    kind = toLower(kind);
    return kind == "rgb-color" || kind == "rgba-color" || kind == "3-color" || kind == "4-color" ||
           kind == "vector" || kind == "covariant-vector" || kind == "normal" ||
           kind == "3-vector" || kind == "4-vector" || kind == "list" || kind == "point" ||
           kind == "complex" || kind == "2-vector" || kind == "hsv-color" || kind == "xyz-color" ||
           kind == "quaternion" || kind == "scalar";
}

// Flips from the NRRD space to LPS; nullopt for a space we do not know.
std::optional<glm::dvec3> spaceToLps(std::string space) {
    space = toLower(trim(space));
    if (space == "left-posterior-superior" || space == "lps" || space == "scanner-xyz" ||
        space == "3d-right-handed") {
        return glm::dvec3(1, 1, 1);
    }
    if (space == "right-anterior-superior" || space == "ras") return glm::dvec3(-1, -1, 1);
    if (space == "left-anterior-superior" || space == "las") return glm::dvec3(1, -1, 1);
    return std::nullopt;
}

}  // namespace

LoadedVolume loadNrrd(const std::string& path, LoadContext& context) {
    const std::string text = readHeaderText(path, kMaxHeader);
    if (text.rfind("NRRD000", 0) != 0 || text.size() < 8 || text[7] < '1' || text[7] > '5') {
        throw Error(path, "not a NRRD file (no NRRD0001..NRRD0005 magic)");
    }
    // Header lines up to the first empty line (attached data follows) or the end.
    std::map<std::string, std::string> fields;
    std::vector<std::string> listedFiles;
    std::vector<std::string> keyValues;
    bool inList = false;
    std::size_t pos = text.find('\n');
    if (pos == std::string::npos) throw Error(path, "NRRD header has no fields");
    ++pos;
    std::uint64_t dataOffset = 0;
    bool headerEnded = false;
    while (pos < text.size()) {
        std::size_t eol = text.find('\n', pos);
        const bool last = eol == std::string::npos;
        if (last) eol = text.size();
        std::string line = text.substr(pos, eol - pos);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        pos = last ? text.size() : eol + 1;
        if (line.empty()) {
            dataOffset = pos;
            headerEnded = true;
            break;
        }
        if (inList) {
            listedFiles.push_back(trim(line));
            if (listedFiles.size() > kMaxFiles) throw Error(path, "too many listed data files");
            continue;
        }
        if (line[0] == '#') continue;
        if (line.find(":=") != std::string::npos) {  // key/value pairs: hints of what the data is
            if (keyValues.size() < 64) keyValues.push_back(line.substr(0, 200));
            continue;
        }
        const std::size_t colon = line.find(": ");
        if (colon == std::string::npos) {
            throw Error(path, "malformed NRRD header line '" + line.substr(0, 80) + "'");
        }
        std::string key = toLower(trim(line.substr(0, colon)));
        key.erase(std::remove(key.begin(), key.end(), ' '), key.end());
        const std::string value = trim(line.substr(colon + 2));
        if (fields.count(key)) throw Error(path, "NRRD field '" + key + "' appears twice");
        fields[key] = value;
        if (key == "datafile" &&
            toLower(splitWords(value).empty() ? "" : splitWords(value)[0]) == "list") {
            inList = true;
        }
    }
    if (!headerEnded && text.size() >= kMaxHeader) {
        throw Error(path, "NRRD header is longer than 1 MiB");
    }
    auto field = [&](const std::string& k) -> const std::string* {
        const auto it = fields.find(k);
        return it == fields.end() ? nullptr : &it->second;
    };

    const std::string* typeText = field("type");
    if (!typeText) throw Error(path, "NRRD header has no 'type'");
    const auto element = nrrdType(*typeText);
    if (!element) throw Error(path, "unsupported NRRD type '" + *typeText + "'");
    const std::string* dimText = field("dimension");
    if (!dimText) throw Error(path, "NRRD header has no 'dimension'");
    const long dimension = parseInteger(*dimText, "dimension", path);
    if (dimension < 1 || dimension > 16) {
        throw Error(path, "NRRD dimension " + std::to_string(dimension) + " is out of range");
    }
    const std::string* sizesText = field("sizes");
    if (!sizesText) throw Error(path, "NRRD header has no 'sizes'");
    const auto sizeWords = splitWords(*sizesText);
    if (long(sizeWords.size()) != dimension) {
        throw Error(path, "NRRD 'sizes' has " + std::to_string(sizeWords.size()) +
                              " values for dimension " + std::to_string(dimension));
    }
    std::vector<long> sizes;
    for (const auto& w : sizeWords) {
        const long s = parseInteger(w, "sizes", path);
        if (s < 1 || s > (1L << 31) - 1) throw Error(path, "NRRD size " + w + " is out of range");
        sizes.push_back(s);
    }
    std::vector<std::string> kinds;
    if (const auto* k = field("kinds")) kinds = splitWords(*k);
    std::vector<std::optional<glm::dvec3>> directions;
    if (const auto* d = field("spacedirections"))
        directions = parseVectors(*d, "space directions", path);
    if (!directions.empty() && long(directions.size()) != dimension) {
        throw Error(path, "NRRD 'space directions' has " + std::to_string(directions.size()) +
                              " entries for dimension " + std::to_string(dimension));
    }

    // Which axes are spatial: the others hold colour components (first axis) or time (last).
    std::vector<int> spatial;
    int componentAxis = -1;
    for (int a = 0; a < int(dimension); ++a) {
        bool isSpatial = true;
        if (!directions.empty()) isSpatial = directions[std::size_t(a)].has_value();
        if (std::size_t(a) < kinds.size() && isRangeKind(kinds[std::size_t(a)])) isSpatial = false;
        if (std::size_t(a) < kinds.size() && toLower(kinds[std::size_t(a)]) == "time") {
            isSpatial = false;
        }
        if (isSpatial) {
            spatial.push_back(a);
        } else if (a == 0) {
            componentAxis = 0;
        } else if (a != int(dimension) - 1) {
            throw Error(path, "NRRD axis " + std::to_string(a) +
                                  " is not spatial; only a first "
                                  "(colour) or last (time) axis may be");
        }
    }
    std::vector<std::string> warnings;
    if (spatial.size() > 3) {
        throw Error(path, std::to_string(spatial.size()) + " spatial axes (at most 3 supported)");
    }
    if (spatial.empty()) throw Error(path, "NRRD data has no spatial axis");
    const int lastAxis = int(dimension) - 1;
    const bool hasTime = lastAxis > 0 && lastAxis != componentAxis &&
                         std::find(spatial.begin(), spatial.end(), lastAxis) == spatial.end();
    if (hasTime && sizes[std::size_t(lastAxis)] > 1) {
        warnings.push_back("the file holds " + std::to_string(sizes[std::size_t(lastAxis)]) +
                           " volumes along its last axis; the first was loaded");
    }
    RawPayload payload;
    payload.element = *element;
    payload.components = componentAxis == 0 ? int(sizes[0]) : 1;
    payload.dims = glm::ivec3(1);
    for (std::size_t s = 0; s < spatial.size(); ++s)
        payload.dims[int(s)] = int(sizes[std::size_t(spatial[s])]);

    const std::string encoding = field("encoding") ? toLower(*field("encoding")) : "";
    DataLayout layout;
    if (encoding == "raw") {
        layout.encoding = Encoding::Raw;
    } else if (encoding == "gzip" || encoding == "gz") {
        layout.encoding = Encoding::Gzip;
    } else if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
        layout.encoding = Encoding::Ascii;
        payload.ascii = true;
    } else if (encoding.empty()) {
        throw Error(path, "NRRD header has no 'encoding'");
    } else {
        throw Error(path, "unsupported NRRD encoding '" + encoding + "' (raw, gzip and ascii are)");
    }
    if (const auto* e = field("endian")) {
        const std::string en = toLower(*e);
        if (en != "little" && en != "big")
            throw Error(path, "NRRD endian '" + *e + "' is not little or big");
        payload.bigEndian = en == "big";
    } else if (elementSize(payload.element) > 1 && !payload.ascii) {
        throw Error(path, "NRRD header has no 'endian' for multi-byte data");
    }
    if (const auto* l = field("lineskip"))
        layout.lineSkip = int(parseInteger(*l, "line skip", path));
    if (const auto* b = field("byteskip")) layout.byteSkip = parseInteger(*b, "byte skip", path);
    if (layout.lineSkip < 0) throw Error(path, "NRRD line skip is negative");

    // Data files.
    const std::string* dataFile = field("datafile");
    if (!dataFile) {
        if (!headerEnded) throw Error(path, "NRRD header has no data file and no attached data");
        layout.files = {path};
        layout.offset = dataOffset;
    } else {
        const auto words = splitWords(*dataFile);
        long subdim = dimension - 1;
        if (!words.empty() && toLower(words[0]) == "list") {
            if (words.size() > 1) subdim = parseInteger(words[1], "data file", path);
            for (auto& f : listedFiles) layout.files.push_back(resolveRelative(f, path));
        } else if (words.size() >= 4 && dataFile->find('%') != std::string::npos) {
            const long first = parseInteger(words[1], "data file", path);
            const long last = parseInteger(words[2], "data file", path);
            const long step = parseInteger(words[3], "data file", path);
            if (words.size() > 4) subdim = parseInteger(words[4], "data file", path);
            for (auto& f : expandFilePattern(words[0], first, last, step, kMaxFiles, path)) {
                layout.files.push_back(resolveRelative(f, path));
            }
        } else {
            layout.files = {resolveRelative(*dataFile, path)};
            subdim = dimension;
        }
        if (layout.files.empty()) throw Error(path, "NRRD data file list is empty");
        if (subdim < 1 || subdim > dimension)
            throw Error(path, "NRRD data file sub-dimension is out of range");
        if (layout.files.size() > 1) {
            std::uint64_t perFile = elementSize(payload.element);
            std::uint64_t filesNeeded = 1;
            for (long a = 0; a < dimension; ++a) {
                (a < subdim ? perFile : filesNeeded) *= std::uint64_t(sizes[std::size_t(a)]);
            }
            if (filesNeeded != layout.files.size()) {
                throw Error(path, "NRRD names " + std::to_string(layout.files.size()) +
                                      " data files, the sizes need " + std::to_string(filesNeeded));
            }
            layout.bytesPerFile = perFile;
        }
    }

    // Geometry.
    SourceGrid grid;
    grid.dims = payload.dims;
    glm::dmat3 axes(1.0);
    glm::dvec3 origin(0.0);
    glm::dvec3 flip(1.0);
    const std::string* space = field("space");
    if (space) {
        const auto f = spaceToLps(*space);
        if (!f) throw Error(path, "unsupported NRRD space '" + *space + "'");
        flip = *f;
    } else if (field("spacedimension")) {
        warnings.push_back("the NRRD space has no anatomical name; taken as LPS");
    }
    if (!directions.empty()) {
        for (std::size_t s = 0; s < spatial.size(); ++s) {
            axes[int(s)] = *directions[std::size_t(spatial[s])] * flip;
        }
        if (spatial.size() < 3) {
            // A 2-D image in 3-D space: the missing axis is the normal, one unit long.
            if (spatial.size() == 1) axes[1] = glm::dvec3(0, 1, 0);
            axes[2] = glm::normalize(glm::cross(axes[0], axes[1]));
        }
        if (const auto* o = field("spaceorigin")) {
            const auto v = parseVectors(*o, "space origin", path);
            if (v.size() != 1 || !v[0]) throw Error(path, "NRRD 'space origin' needs one vector");
            origin = *v[0] * flip;
        }
    } else {
        std::vector<double> spacings(std::size_t(dimension), std::nan(""));
        if (const auto* sp = field("spacings")) {
            const auto w = splitWords(*sp);
            if (long(w.size()) != dimension)
                throw Error(path, "NRRD 'spacings' has the wrong count");
            for (long a = 0; a < dimension; ++a)
                spacings[std::size_t(a)] = parseNumber(w[std::size_t(a)], "spacings", path, true);
        }
        bool missing = false;
        for (std::size_t s = 0; s < spatial.size(); ++s) {
            double v = spacings[std::size_t(spatial[s])];
            if (!std::isfinite(v)) {
                v = 1.0;
                missing = true;
            }
            axes[int(s)] = glm::dvec3(0.0);
            axes[int(s)][int(s)] = std::abs(v);
        }
        if (missing) warnings.push_back("NRRD spacing not given for every axis; 1 mm assumed");
        warnings.push_back(
            "NRRD header has no space directions: axes taken as LPS x, y, z with "
            "the origin at 0; the anatomy may be shown flipped or turned");
    }
    gridFromAxes(axes, origin, grid, warnings, path);

    VolumeMetadata meta;
    meta.format = VolumeFormat::Nrrd;
    meta.fileCount = 1 + (dataFile ? layout.files.size() : 0);
    meta.warnings = warnings;
    meta.orientationAssumed = directions.empty();
    if (const auto* c = field("content")) meta.seriesDescription = c->substr(0, 200);
    meta.headerHints = keyValues;
    if (const auto* u = field("units")) meta.headerHints.push_back(u->substr(0, 200));
    checkPayloadSize(payload, path);
    auto source = openData(layout, payload, path);
    return assemblePayload(payload, grid, *source, meta, context, path);
}

}  // namespace diaphane::io
