#include "core/Project.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "ProjectJsonReader.h"
#include "ProjectSlices.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/ModalityInference.h"
#include "core/Phantoms.h"
#include "core/ProjectDataMissing.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;
using Json = ProjectJsonReader::Json;
using Range = ProjectJsonReader::Range;

constexpr std::string_view kMagic = "diaphane-project";
// A project is a few kilobytes; anything this large is not one (and is not read into memory).
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(64) << 20;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The readers that the io bridge maps to io::VolumeFormat (raw needs a layout a project does
// not carry, so it is not offered).
const std::vector<std::string>& formatNames() {
    static const std::vector<std::string> kNames = {"auto",      "dicom", "slices", "nrrd",
                                                    "metaimage", "nifti", "mgh"};
    return kNames;
}

// --- writing ---------------------------------------------------------------------------------

// A float as the double with the float's shortest decimal digits, so the file shows 0.1 for
// 0.1f rather than 0.10000000149011612, and reading it back rounds to the same float.
double shortFloat(float f) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    const double d = std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
    return float(d) == f ? d : double(f);
}

Json vec(glm::dvec3 v) { return Json::array({v.x, v.y, v.z}); }
Json vecf(glm::vec3 v) { return Json::array({shortFloat(v.x), shortFloat(v.y), shortFloat(v.z)}); }

// Crop bounds: null stands for "unbounded" (the default infinities), which JSON cannot hold.
Json bound(glm::dvec3 v) {
    Json a = Json::array();
    for (int i = 0; i < 3; ++i) a.push_back(std::isinf(v[i]) ? Json(nullptr) : Json(v[i]));
    return a;
}

fs::path absoluteNormal(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

fs::path projectFolder(const std::string& projectFile) {
    return absoluteNormal(fs::path(projectFile)).parent_path();
}

Json pathJson(const std::string& absolute, const fs::path& folder) {
    Json j = Json::object();
    const fs::path abs = absoluteNormal(absolute);
    const fs::path rel = abs.lexically_relative(folder);
    j["path"] = rel.empty() ? abs.generic_string() : rel.generic_string();
    j["absolutePath"] = abs.generic_string();
    return j;
}

Json dataJson(const ProjectDataSource& d, const fs::path& folder) {
    Json j = Json::object();
    // Only when the user turned the axes, so that files without it stay as they were.
    if (!d.axes.isIdentity()) j["axes"] = d.axes.code();
    if (d.kind == ProjectDataSource::Kind::Phantom) {
        j["phantom"] = d.phantom;
        j["color"] = d.phantomColor;
        j["size"] = d.phantomSize;
        return j;
    }
    const Json p = pathJson(d.path, folder);
    j["path"] = p["path"];
    j["absolutePath"] = p["absolutePath"];
    j["format"] = d.format;
    if (!d.seriesUid.empty()) j["series"] = d.seriesUid;
    if (d.spacing) j["spacing"] = vec(*d.spacing);
    j["orientation"] = d.orientation;
    j["maskBackground"] = d.maskBackground;
    j["resampleIrregularSpacing"] = d.resampleIrregularSpacing;
    j["correctGantryTilt"] = d.correctGantryTilt;
    if (!d.labelsPath.empty()) j["labels"] = pathJson(d.labelsPath, folder);
    if (!d.modality.empty()) j["modality"] = d.modality;
    if (!d.pacs.empty()) {
        j["pacs"] = Json{{"server", d.pacs.server},
                         {"studyInstanceUid", d.pacs.studyUid},
                         {"seriesInstanceUid", d.pacs.seriesUid}};
    }
    return j;
}

Json materialJson(const Material& m) {
    Json j = Json::object();
    j["name"] = m.name;
    j["lower"] = m.lower;
    j["upper"] = m.upper;
    j["edge"] = m.edge;
    j["opacity"] = shortFloat(m.opacity);
    j["color"] = vecf(m.color);
    j["albedo"] = shortFloat(m.albedo);
    j["refractiveIndex"] = shortFloat(m.refractiveIndex);
    j["visible"] = m.visible;
    const TemplateSettings& t = m.templates;
    j["templates"] = Json{{"count", t.count},
                          {"initialLights", t.initialLights},
                          {"threshold", shortFloat(t.threshold)},
                          {"seed", t.seed},
                          {"mergeGrid", shortFloat(t.mergeGrid)}};
    return j;
}

Json lightJson(const Light& l) {
    Json j = Json::object();
    j["type"] = l.type == LightType::Directional ? "directional" : "point";
    j["direction"] = vec(l.direction);
    j["position"] = vec(l.position);
    j["color"] = vecf(l.color);
    j["intensity"] = shortFloat(l.intensity);
    return j;
}

// Whether the project has anything of version 3: slice views set up, measurements, a cut.
bool usesSliceViews(const Project& p) {
    return !(p.slices == SliceViewSettings{}) || !p.measurements.empty() ||
           (p.cut && !p.cut->empty());
}

// The lowest version that holds the project, so that one using no newer feature stays readable
// by an older Diaphane: 2 for data retrieved from a PACS or turned axes, 3 for the slice views,
// measurements and the scissors' cut, and for a tone mapping other than a fixed exposure with the
// clip curve (what versions 1 and 2 meant), 4 for a modality the user chose.
bool usesToneCurveOrAutoExposure(const ToneMapping& t) {
    return t.autoExposure || t.curve != ToneCurve::Clip;
}

int formatVersionOf(const Project& p) {
    if (!p.data.modality.empty()) return 4;
    if (usesSliceViews(p) || usesToneCurveOrAutoExposure(p.toneMapping)) return 3;
    return p.data.pacs.empty() && p.data.axes.isIdentity() ? 1 : 2;
}

Json documentJson(const Project& p, const std::string& projectFile) {
    Json j = Json::object();
    j["format"] = kMagic;
    j["version"] = formatVersionOf(p);
    j["data"] = dataJson(p.data, projectFolder(projectFile));

    Json opacity = Json::array(), colors = Json::array();
    for (const OpacityPoint& o : p.transferFunction.opacityPoints()) {
        opacity.push_back(Json{{"scalar", o.scalar}, {"opacity", shortFloat(o.opacity)}});
    }
    for (const ColorStop& c : p.transferFunction.colorStops()) {
        colors.push_back(Json{{"scalar", c.scalar}, {"color", vecf(c.color)}});
    }
    j["transferFunction"] = Json{{"opacity", opacity}, {"color", colors}};

    Json materials = Json::array();
    for (const Material& m : p.materials) materials.push_back(materialJson(m));
    j["materials"] = materials;

    Json lights = Json::array();
    for (const Light& l : p.lighting.lights) lights.push_back(lightJson(l));
    j["lighting"] = Json{{"ambient", vecf(p.lighting.ambient)}, {"lights", lights}};

    const Camera& c = p.camera;
    j["camera"] = Json{
        {"projection", c.projection == Projection::Perspective ? "perspective" : "orthographic"},
        {"target", vec(c.target)},
        {"distance", c.distance},
        {"azimuthDeg", c.azimuthDeg},
        {"elevationDeg", c.elevationDeg},
        {"fovYDeg", c.fovYDeg},
        {"orthoHeight", c.orthoHeight}};

    const RenderSettings& s = p.settings;
    const PathTraceSettings& pt = p.pathTrace;
    j["render"] = Json{{"method", std::string(methodName(s.method))},
                       {"stepFactor", s.stepFactor},
                       {"jitter", s.jitter},
                       {"emptySpaceSkipping", s.emptySpaceSkipping},
                       {"earlyRayTermination", s.earlyRayTermination},
                       {"shadowStepFactor", s.shadowStepFactor},
                       {"thinPartMultiple", shortFloat(s.thinPartMultiple)},
                       {"earlyPhotonThreshold", shortFloat(s.earlyPhotonThreshold)},
                       {"templatesPerSample", s.templatesPerSample},
                       {"packedTemplates", s.packedTemplates},
                       {"templateBoundaries", s.templateBoundaries},
                       {"multipleScattering", s.multipleScattering},
                       {"lightVolume", Json{{"downsample", s.lightVolume.downsample},
                                            {"globalShadow", s.lightVolume.globalShadow},
                                            {"templatesPerCell", s.lightVolume.templatesPerCell}}},
                       {"fluence", Json{{"cellMm", s.fluence.cellMm},
                                        {"maxCells", s.fluence.maxCells},
                                        {"averagedSweeps", s.fluence.averagedSweeps},
                                        {"coarseCellsAcross", s.fluence.coarseCellsAcross},
                                        {"coarseIterations", s.fluence.coarseIterations},
                                        {"surfaceGain", s.fluence.surfaceGain}}},
                       {"pathTrace", Json{{"samplesPerPixel", pt.samplesPerPixel},
                                          {"seed", pt.seed},
                                          {"maxDepth", pt.maxDepth},
                                          {"rouletteDepth", pt.rouletteDepth},
                                          {"phaseG", shortFloat(pt.phaseG)}}}};

    const Clipping& cl = s.clipping;
    j["clipping"] = Json{
        {"crop",
         Json{{"enabled", cl.cropEnabled}, {"min", bound(cl.cropMin)}, {"max", bound(cl.cropMax)}}},
        {"plane", Json{{"enabled", cl.planeEnabled},
                       {"point", vec(cl.planePoint)},
                       {"normal", vec(cl.planeNormal)}}}};

    const ToneMapping& t = p.toneMapping;
    j["toneMapping"] = Json{{"exposure", shortFloat(t.exposure)},
                            {"background", vecf(t.background)},
                            {"transparentBackground", t.transparentBackground}};
    if (usesSliceViews(p)) {
        j["slices"] = projectjson::slicesJson(p.slices);
        j["measurements"] = projectjson::measurementsJson(p.measurements);
        if (p.cut && !p.cut->empty()) j["cut"] = projectjson::cutJson(*p.cut);
    }
    if (usesToneCurveOrAutoExposure(t)) {
        j["toneMapping"]["autoExposure"] = t.autoExposure;
        j["toneMapping"]["curve"] = std::string(toneCurveName(t.curve));
    }
    return j;
}

bool isScalar(const Json& j) { return !j.is_object() && !j.is_array(); }

// Two-space indentation with short arrays of numbers on one line ("[1, 0, 0]"), which
// nlohmann's dump() would spread over five.
void print(const Json& j, int indent, std::string& out) {
    const std::string pad(std::size_t(indent + 2), ' '), end(std::size_t(indent), ' ');
    if (j.is_object()) {
        if (j.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        bool first = true;
        for (const auto& item : j.items()) {
            if (!first) out += ",\n";
            first = false;
            out += pad + Json(item.key()).dump() + ": ";
            print(item.value(), indent + 2, out);
        }
        out += "\n" + end + "}";
        return;
    }
    if (j.is_array()) {
        bool flat = true;
        for (const Json& e : j) flat = flat && isScalar(e);
        if (j.empty() || flat) {
            out += "[";
            for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
            out += "]";
            return;
        }
        out += "[\n";
        for (std::size_t i = 0; i < j.size(); ++i) {
            out += pad;
            print(j[i], indent + 2, out);
            out += i + 1 < j.size() ? ",\n" : "\n";
        }
        out += end + "]";
        return;
    }
    out += j.dump();
}

// --- reading ---------------------------------------------------------------------------------

using Bad = ProjectJsonReader::BadValue;

// The path a "path"/"absolutePath" pair stands for: the relative one when it exists (the
// project moved with its data), else the absolute one when that exists (the project moved
// alone), else the relative one, which readProject reports as missing.
std::string resolvePath(ProjectJsonReader& r, const fs::path& folder) {
    const std::string rel = r.string("path", "");
    const std::string abs = r.string("absolutePath", "");
    if (rel.empty() && abs.empty()) r.fail("path", "a path is required");
    if (!abs.empty() && !fs::path(abs).is_absolute()) {
        r.fail("absolutePath", "expected an absolute path, got '" + abs + "'");
    }
    std::error_code ec;
    if (!rel.empty()) {
        const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : folder / rel;
        const fs::path candidate = p.lexically_normal();
        if (fs::exists(candidate, ec) || abs.empty()) return candidate.string();
        if (fs::exists(fs::path(abs), ec)) return fs::path(abs).lexically_normal().string();
        return candidate.string();
    }
    return fs::path(abs).lexically_normal().string();
}

ProjectDataSource readData(ProjectJsonReader r, const fs::path& folder) {
    ProjectDataSource d;
    const bool phantom = r.has("phantom"), path = r.has("path") || r.has("absolutePath");
    if (phantom == path) {
        r.fail("phantom",
               "the data is either a built-in phantom (\"phantom\") or a path "
               "(\"path\"), exactly one of them");
    }
    if (r.has("axes")) {
        const std::string code = r.string("axes", "LPS");
        const auto axes = VolumeAxes::fromCode(code);
        if (!axes) {
            r.fail("axes",
                   "expected three letters, one of L/R, P/A and S/I each, got '" + code + "'");
        }
        d.axes = *axes;
    }
    if (phantom) {
        d.kind = ProjectDataSource::Kind::Phantom;
        d.phantom = r.string("phantom", d.phantom);
        const auto& names = phantomNames();
        if (std::find(names.begin(), names.end(), d.phantom) == names.end()) {
            r.fail("phantom", "unknown phantom '" + d.phantom + "' (expected head, hand or slab)");
        }
        d.phantomColor = r.boolean("color", d.phantomColor);
        d.phantomSize = int(r.integer("size", d.phantomSize, 4, 1024));
        r.finish();
        return d;
    }
    d.kind = ProjectDataSource::Kind::Path;
    d.path = resolvePath(r, folder);
    d.format = r.string("format", d.format);
    const auto& formats = formatNames();
    if (std::find(formats.begin(), formats.end(), d.format) == formats.end()) {
        r.fail("format", "unknown format '" + d.format +
                             "' (expected auto, dicom, slices, nrrd, metaimage or nifti)");
    }
    d.seriesUid = r.string("series", "");
    if (r.has("spacing")) d.spacing = r.vec3("spacing", glm::dvec3(1.0), Range::above(0.0));
    d.orientation = r.string("orientation", d.orientation);
    d.maskBackground = r.boolean("maskBackground", d.maskBackground);
    d.resampleIrregularSpacing = r.boolean("resampleIrregularSpacing", d.resampleIrregularSpacing);
    d.correctGantryTilt = r.boolean("correctGantryTilt", d.correctGantryTilt);
    if (r.has("labels")) {
        ProjectJsonReader labels = r.object("labels");
        d.labelsPath = resolvePath(labels, folder);
        labels.finish();
    }
    if (r.has("modality")) {
        // Version 4: the modality the user chose for data that does not say.
        d.modality = r.string("modality", "");
        const auto& codes = modalityCodes();
        if (std::find(codes.begin(), codes.end(), d.modality) == codes.end()) {
            r.fail("modality",
                   "unknown modality '" + d.modality + "' (expected CT, MR, PT, XC or OT)");
        }
    }
    if (r.has("pacs")) {
        // Version 2: the PACS series the data was retrieved from.
        ProjectJsonReader pacs = r.object("pacs");
        d.pacs.server = pacs.string("server", "");
        d.pacs.studyUid = pacs.string("studyInstanceUid", "");
        d.pacs.seriesUid = pacs.string("seriesInstanceUid", "");
        if (d.pacs.seriesUid.empty()) pacs.fail("seriesInstanceUid", "the series is required");
        pacs.finish();
    }
    r.finish();
    return d;
}

TransferFunction readTransferFunction(ProjectJsonReader r) {
    TransferFunction tf;
    std::vector<OpacityPoint> opacity;
    const Json& points = r.array("opacity");
    for (std::size_t i = 0; i < points.size(); ++i) {
        ProjectJsonReader p(points[i], r.path("opacity[" + std::to_string(i) + "]"));
        OpacityPoint o;
        o.scalar = p.number("scalar", 0.0);
        o.opacity = p.number32("opacity", 0.0f, Range::closed(0.0, 1.0));
        p.finish();
        opacity.push_back(o);
    }
    std::vector<ColorStop> colors;
    const Json& stops = r.array("color");
    for (std::size_t i = 0; i < stops.size(); ++i) {
        ProjectJsonReader s(stops[i], r.path("color[" + std::to_string(i) + "]"));
        ColorStop c;
        c.scalar = s.number("scalar", 0.0);
        c.color = s.vec3f("color", c.color, Range::closed(0.0, 1.0));
        s.finish();
        colors.push_back(c);
    }
    r.finish();
    tf.setOpacityPoints(std::move(opacity));
    tf.setColorStops(std::move(colors));
    return tf;
}

Material readMaterial(ProjectJsonReader r) {
    Material m;
    m.name = r.string("name", m.name);
    m.lower = r.number("lower", m.lower);
    m.upper = r.number("upper", m.upper);
    if (m.upper < m.lower) {
        r.fail("upper", "the upper end must not be below the lower end");
    }
    m.edge = r.number("edge", m.edge, Range::atLeast(0.0));
    m.opacity = r.number32("opacity", m.opacity, Range::closed(0.0, 1.0));
    m.color = r.vec3f("color", m.color, Range::closed(0.0, 1.0));
    m.albedo = r.number32("albedo", m.albedo, Range::closed(0.0, 1.0));
    m.refractiveIndex = r.number32("refractiveIndex", m.refractiveIndex, Range::closed(1.0, 4.0));
    m.visible = r.boolean("visible", m.visible);
    ProjectJsonReader t = r.object("templates");
    TemplateSettings& s = m.templates;
    s.count = int(t.integer("count", s.count, 1, 1024));
    s.initialLights = int(t.integer("initialLights", s.initialLights, 1, 1024));
    s.threshold = t.number32("threshold", s.threshold, {0.0, 1.0, true, false});
    s.seed = std::uint32_t(t.integer("seed", s.seed, 0, 0xffffffffLL));
    s.mergeGrid = t.number32("mergeGrid", s.mergeGrid, Range::above(0.0));
    t.finish();
    r.finish();
    return m;
}

glm::dvec3 unitDirection(ProjectJsonReader& r, const char* key, glm::dvec3 fallback) {
    glm::dvec3 v = r.vec3(key, fallback);
    const double len = glm::length(v);
    if (!(len > 1e-12)) r.fail(key, "expected a non-zero direction");
    // Renormalize only what is not unit already, so that a saved unit vector keeps its bits.
    if (std::abs(len - 1.0) > 1e-12) v /= len;
    return v;
}

Light readLight(ProjectJsonReader r) {
    Light l;
    const std::string type = r.string("type", "directional");
    if (type == "directional") {
        l.type = LightType::Directional;
    } else if (type == "point") {
        l.type = LightType::Point;
    } else {
        r.fail("type", "unknown light type '" + type + "' (expected directional or point)");
    }
    l.direction = unitDirection(r, "direction", l.direction);
    l.position = r.vec3("position", l.position);
    l.color = r.vec3f("color", l.color, Range::atLeast(0.0));
    l.intensity = r.number32("intensity", l.intensity, Range::atLeast(0.0));
    r.finish();
    return l;
}

Camera readCamera(ProjectJsonReader r) {
    Camera c;
    const std::string projection = r.string("projection", "perspective");
    if (projection == "perspective") {
        c.projection = Projection::Perspective;
    } else if (projection == "orthographic") {
        c.projection = Projection::Orthographic;
    } else {
        r.fail("projection",
               "unknown projection '" + projection + "' (expected perspective or orthographic)");
    }
    c.target = r.vec3("target", c.target);
    c.distance = r.number("distance", c.distance, Range::above(0.0));
    c.azimuthDeg = r.number("azimuthDeg", c.azimuthDeg);
    c.elevationDeg = r.number("elevationDeg", c.elevationDeg, Range::closed(-90.0, 90.0));
    c.fovYDeg = r.number("fovYDeg", c.fovYDeg, {0.0, 180.0, true, true});
    c.orthoHeight = r.number("orthoHeight", c.orthoHeight, Range::above(0.0));
    r.finish();
    return c;
}

void readRender(ProjectJsonReader r, RenderSettings& s, PathTraceSettings& pt) {
    const std::string method = r.string("method", std::string(methodName(s.method)));
    const auto m = methodFromName(method);
    if (!m) {
        r.fail("method", "unknown method '" + method + "' (expected " + methodNameList() + ")");
    }
    s.method = *m;
    s.stepFactor = r.number("stepFactor", s.stepFactor, {0.0, 16.0, true, false});
    s.jitter = r.boolean("jitter", s.jitter);
    s.emptySpaceSkipping = r.boolean("emptySpaceSkipping", s.emptySpaceSkipping);
    s.earlyRayTermination = r.boolean("earlyRayTermination", s.earlyRayTermination);
    s.shadowStepFactor = r.number("shadowStepFactor", s.shadowStepFactor, {0.0, 16.0, true, false});
    s.thinPartMultiple = r.number32("thinPartMultiple", s.thinPartMultiple, Range::closed(1, 64));
    s.earlyPhotonThreshold =
        r.number32("earlyPhotonThreshold", s.earlyPhotonThreshold, Range::closed(0.0, 1.0));
    s.templatesPerSample = int(r.integer("templatesPerSample", s.templatesPerSample, 1, 64));
    s.packedTemplates = r.boolean("packedTemplates", s.packedTemplates);
    s.templateBoundaries = r.boolean("templateBoundaries", s.templateBoundaries);
    s.multipleScattering = r.boolean("multipleScattering", s.multipleScattering);
    ProjectJsonReader lv = r.object("lightVolume");
    s.lightVolume.downsample = int(lv.integer("downsample", s.lightVolume.downsample, 1, 4));
    if (s.lightVolume.downsample == 3) lv.fail("downsample", "expected 1, 2 or 4, got 3");
    s.lightVolume.globalShadow = lv.boolean("globalShadow", s.lightVolume.globalShadow);
    s.lightVolume.templatesPerCell =
        int(lv.integer("templatesPerCell", s.lightVolume.templatesPerCell, 1, 64));
    lv.finish();
    ProjectJsonReader fl = r.object("fluence");
    s.fluence.cellMm = fl.number("cellMm", s.fluence.cellMm, Range::closed(0.0, 1e4));
    s.fluence.maxCells = int(fl.integer("maxCells", s.fluence.maxCells, 0, 1 << 30));
    s.fluence.averagedSweeps = int(fl.integer("averagedSweeps", s.fluence.averagedSweeps, 0, 64));
    s.fluence.coarseCellsAcross =
        int(fl.integer("coarseCellsAcross", s.fluence.coarseCellsAcross, 0, 1024));
    s.fluence.coarseIterations =
        int(fl.integer("coarseIterations", s.fluence.coarseIterations, 1, 1000));
    s.fluence.surfaceGain = fl.boolean("surfaceGain", s.fluence.surfaceGain);
    fl.finish();
    ProjectJsonReader p = r.object("pathTrace");
    pt.samplesPerPixel = int(p.integer("samplesPerPixel", pt.samplesPerPixel, 1, 1 << 20));
    pt.seed = std::uint64_t(
        p.integer("seed", std::int64_t(pt.seed), 0, std::numeric_limits<std::int64_t>::max()));
    pt.maxDepth = int(p.integer("maxDepth", pt.maxDepth, 1, 1 << 20));
    pt.rouletteDepth = int(p.integer("rouletteDepth", pt.rouletteDepth, 0, 1 << 20));
    pt.phaseG = p.number32("phaseG", pt.phaseG, {-1.0, 1.0, true, true});
    p.finish();
    r.finish();
}

glm::dvec3 readBound(ProjectJsonReader& r, const char* key, double unbounded) {
    const Json* v = r.raw(key);
    if (!v) return glm::dvec3(unbounded);
    const std::string expected = "expected three numbers or nulls (unbounded), got ";
    if (!v->is_array() || v->size() != 3) r.fail(key, expected + v->dump());
    glm::dvec3 out;
    for (int a = 0; a < 3; ++a) {
        const Json& c = (*v)[std::size_t(a)];
        if (c.is_null()) {
            out[a] = unbounded;
        } else if (c.is_number() && std::isfinite(c.get<double>())) {
            out[a] = c.get<double>();
        } else {
            r.fail(key, expected + v->dump());
        }
    }
    return out;
}

Clipping readClipping(ProjectJsonReader r) {
    Clipping c;
    ProjectJsonReader crop = r.object("crop");
    c.cropEnabled = crop.boolean("enabled", c.cropEnabled);
    c.cropMin = readBound(crop, "min", -kInf);
    c.cropMax = readBound(crop, "max", kInf);
    for (int a = 0; a < 3; ++a) {
        if (c.cropMin[a] > c.cropMax[a]) crop.fail("max", "the box's max is below its min");
    }
    crop.finish();
    ProjectJsonReader plane = r.object("plane");
    c.planeEnabled = plane.boolean("enabled", c.planeEnabled);
    c.planePoint = plane.vec3("point", c.planePoint);
    c.planeNormal = plane.vec3("normal", c.planeNormal);
    if (!(glm::length(c.planeNormal) > 0.0)) plane.fail("normal", "the normal must not be zero");
    plane.finish();
    r.finish();
    return c;
}

ToneMapping readToneMapping(ProjectJsonReader r) {
    ToneMapping t;
    t.exposure = r.number32("exposure", t.exposure, Range::atLeast(0.0));
    // Absent (versions 1 and 2): the saved exposure is fixed and clipped, as it was then.
    t.autoExposure = r.boolean("autoExposure", false);
    const std::string curve = r.string("curve", "clip");
    const auto c = toneCurveFromName(curve);
    if (!c) r.fail("curve", "unknown curve '" + curve + "' (expected " + toneCurveNameList() + ")");
    t.curve = *c;
    t.background = r.vec3f("background", t.background, Range::atLeast(0.0));
    t.transparentBackground = r.boolean("transparentBackground", t.transparentBackground);
    r.finish();
    return t;
}

// The parse error without nlohmann's "[json.exception.parse_error.101] " prefix.
std::string parseMessage(const std::exception& e) {
    std::string s = e.what();
    const auto close = s.find("] ");
    if (s.rfind("[json.exception.", 0) == 0 && close != std::string::npos) s = s.substr(close + 2);
    return "not valid JSON (" + s + ")";
}

Project parseDocument(const Json& root, const std::string& projectFile) {
    ProjectJsonReader r(root, "");
    const Json* format = r.raw("format");
    if (!format || !format->is_string() || format->get<std::string>() != kMagic) {
        throw Bad("not a Diaphane project (no \"format\": \"diaphane-project\")");
    }
    // The version first: a newer file may hold keys this build does not know.
    const Json* version = r.raw("version");
    if (!version || !version->is_number_integer() || version->get<std::int64_t>() < 1) {
        throw Bad("version: expected a positive integer, got " +
                  (version ? version->dump() : std::string("nothing")));
    }
    if (version->get<std::int64_t>() > Project::kFormatVersion) {
        throw Bad("written by a newer Diaphane (project format version " + version->dump() +
                  "; this version reads up to " + std::to_string(Project::kFormatVersion) + ")");
    }
    Project p;
    if (!r.has("data")) throw Bad("data: the project names no data");
    p.data = readData(r.object("data"), projectFolder(projectFile));
    p.transferFunction = readTransferFunction(r.object("transferFunction"));
    const Json& materials = r.array("materials");
    for (std::size_t i = 0; i < materials.size(); ++i) {
        p.materials.push_back(
            readMaterial(ProjectJsonReader(materials[i], "materials[" + std::to_string(i) + "]")));
    }
    ProjectJsonReader lighting = r.object("lighting");
    p.lighting.ambient = lighting.vec3f("ambient", p.lighting.ambient, Range::atLeast(0.0));
    const Json& lights = lighting.array("lights");
    for (std::size_t i = 0; i < lights.size(); ++i) {
        p.lighting.lights.push_back(
            readLight(ProjectJsonReader(lights[i], "lighting.lights[" + std::to_string(i) + "]")));
    }
    lighting.finish();
    p.camera = readCamera(r.object("camera"));
    readRender(r.object("render"), p.settings, p.pathTrace);
    p.settings.clipping = readClipping(r.object("clipping"));
    p.toneMapping = readToneMapping(r.object("toneMapping"));
    // Version 3; an older file has none of them (a key this version does not know is refused
    // by finish() below, as always).
    p.slices = projectjson::readSlices(r.object("slices"));
    p.measurements = projectjson::readMeasurements(r.object("measurements"));
    if (r.has("cut")) p.cut = projectjson::readCut(r.object("cut"));
    r.finish();
    return p;
}

}  // namespace

PathTraceSettings Project::pathTraceSettings() const {
    PathTraceSettings pt = pathTrace;
    pt.clipping = settings.clipping;
    pt.threads = settings.threads;
    return pt;
}

std::string projectToJson(const Project& project, const std::string& projectFile) {
    std::string out;
    try {
        print(documentJson(project, projectFile), 0, out);
    } catch (const nlohmann::json::exception& e) {
        // Only strings can fail here: a name or path that is not UTF-8.
        throw Error(projectFile, std::string("cannot be saved: a name or path is not valid "
                                             "UTF-8 (") +
                                     e.what() + ")");
    }
    out += "\n";
    return out;
}

Project projectFromJson(std::string_view json, const std::string& projectFile) {
    Json root;
    try {
        root = Json::parse(json.begin(), json.end());
    } catch (const nlohmann::json::exception& e) {
        throw Error(projectFile, json.empty() ? std::string("the file is empty") : parseMessage(e));
    }
    try {
        return parseDocument(root, projectFile);
    } catch (const Bad& e) {
        throw Error(projectFile, e.what());
    } catch (const nlohmann::json::exception& e) {
        throw Error(projectFile, std::string("unexpected content (") + e.what() + ")");
    }
}

Project readProject(const std::string& projectFile) {
    std::error_code ec;
    const auto size = fs::file_size(projectFile, ec);
    if (ec) {
        throw Error(projectFile, fs::is_directory(projectFile) ? "is a folder, not a project file"
                                                               : "cannot be read: " + ec.message());
    }
    if (size > kMaxFileBytes) throw Error(projectFile, "is too large to be a project file");
    std::ifstream in(projectFile, std::ios::binary);
    if (!in) throw Error(projectFile, "cannot be opened for reading");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error(projectFile, "cannot be read");
    Project p = projectFromJson(text.str(), projectFile);
    const std::vector<std::string> missing = missingDataPaths(p);
    if (!missing.empty()) {
        const bool data = missing.front() == p.data.path;
        throw ProjectDataMissing(
            projectFile, std::move(p), missing.front(),
            data ? ProjectDataMissing::Role::Data : ProjectDataMissing::Role::Labels);
    }
    return p;
}

void writeProject(const Project& project, const std::string& projectFile) {
    const std::string text = projectToJson(project, projectFile);
    // Never write what this build could not read back (a NaN, an out-of-range value).
    try {
        (void)projectFromJson(text, projectFile);
    } catch (const Error& e) {
        throw Error(projectFile, "cannot be saved: " + e.reason());
    }
    AtomicFile file(projectFile);
    file.write(text);
    file.commit();
}

std::vector<std::string> missingDataPaths(const Project& project) {
    std::vector<std::string> missing;
    if (project.data.kind != ProjectDataSource::Kind::Path) return missing;
    std::error_code ec;
    if (project.data.path.empty() || !fs::exists(project.data.path, ec)) {
        missing.push_back(project.data.path);
    }
    if (!project.data.labelsPath.empty() && !fs::exists(project.data.labelsPath, ec)) {
        missing.push_back(project.data.labelsPath);
    }
    return missing;
}

}  // namespace diaphane
