#include <cstdio>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "SceneSource.h"
#include "core/Error.h"
#include "core/ModalityInference.h"
#include "io/LabelMapDetection.h"
#include "io/LoadCancelled.h"
#include "io/SceneBuilder.h"
#include "io/VolumeLoader.h"

namespace diaphane::cli {
namespace {

// The loader hands out UTF-8 text; a series id or an error naming a file whose name is not
// UTF-8 is printed with U+FFFD rather than ending the command with an internal error.
std::string jsonText(const nlohmann::json& j) {
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json volumeJson(const Volume& v) {
    const glm::ivec3 d = v.dims();
    const glm::dvec3 s = v.spacing();
    const glm::dvec3 o = v.origin();
    const glm::dmat3 m = v.direction();
    const glm::dvec2 r = v.valueRange();
    nlohmann::json j;
    j["dims"] = {d.x, d.y, d.z};
    j["spacing"] = {s.x, s.y, s.z};
    j["type"] = std::string(scalarTypeName(v.type()));
    j["range"] = {r.x, r.y};
    j["origin"] = {o.x, o.y, o.z};
    // Unit world directions (LPS) of the i, j and k axes.
    j["direction"] = {{m[0].x, m[0].y, m[0].z}, {m[1].x, m[1].y, m[1].z}, {m[2].x, m[2].y, m[2].z}};
    j["description"] = v.description;
    return j;
}

void addMetadata(nlohmann::json& j, const io::LoadedVolume& lv) {
    const io::VolumeMetadata& m = lv.metadata;
    j["format"] = std::string(io::formatName(m.format));
    if (!m.modality.empty()) j["modality"] = m.modality;
    if (!m.modalityInferredFrom.empty()) j["modalityInferredFrom"] = m.modalityInferredFrom;
    j["preset"] = io::suitedPreset(lv);
    if (const io::LabelMapEvidence labels = io::detectLabelMap(lv); labels.isLabelMap) {
        j["labelMap"] = {{"labels", labels.labels}, {"reason", labels.reason}};
    }
    if (!m.units.empty()) j["units"] = m.units;
    if (!m.seriesDescription.empty()) j["seriesDescription"] = m.seriesDescription;
    if (!m.transferSyntax.empty()) j["transferSyntax"] = m.transferSyntax;
    if (m.windowCenter && m.windowWidth) j["window"] = {*m.windowCenter, *m.windowWidth};
    j["files"] = m.fileCount;
    j["warnings"] = m.warnings;
}

void printVolume(const Volume& v, const io::LoadedVolume* lv, const char* indent) {
    const io::VolumeMetadata* m = lv ? &lv->metadata : nullptr;
    const glm::ivec3 d = v.dims();
    const glm::dvec3 s = v.spacing(), o = v.origin();
    const glm::dmat3 dir = v.direction();
    const glm::dvec2 r = v.valueRange();
    std::printf("%sdimensions  %d x %d x %d\n", indent, d.x, d.y, d.z);
    std::printf("%sspacing     %g x %g x %g mm\n", indent, s.x, s.y, s.z);
    std::printf("%stype        %s\n", indent, std::string(scalarTypeName(v.type())).c_str());
    std::printf("%srange       %g .. %g%s\n", indent, r.x, r.y,
                m && !m->units.empty() ? (" " + m->units).c_str() : "");
    std::printf("%sorigin      %g, %g, %g mm (LPS)\n", indent, o.x, o.y, o.z);
    std::printf("%sdirection   i (%g, %g, %g)  j (%g, %g, %g)  k (%g, %g, %g)\n", indent, dir[0].x,
                dir[0].y, dir[0].z, dir[1].x, dir[1].y, dir[1].z, dir[2].x, dir[2].y, dir[2].z);
    if (m) {
        if (!m->modality.empty()) {
            std::printf("%smodality    %s%s\n", indent, modalityTitle(m->modality).c_str(),
                        m->modalityInferredFrom.empty()
                            ? ""
                            : (" (inferred from " + m->modalityInferredFrom + ")").c_str());
        }
        if (const io::LabelMapEvidence labels = io::detectLabelMap(*lv); labels.isLabelMap) {
            std::printf("%slabel map   %s: shown as labels (--preset %s shows the values)\n",
                        indent, labels.reason.c_str(), io::suitedPreset(*lv).c_str());
        } else {
            std::printf("%spreset      %s\n", indent, io::suitedPreset(*lv).c_str());
        }
        if (!m->transferSyntax.empty()) {
            std::printf("%ssyntax      %s\n", indent, m->transferSyntax.c_str());
        }
        if (m->windowCenter && m->windowWidth) {
            std::printf("%swindow      %g / %g\n", indent, *m->windowCenter, *m->windowWidth);
        }
        for (const auto& w : m->warnings) std::printf("%swarning     %s\n", indent, w.c_str());
    }
}

int infoPhantom(const Args& args) {
    const Scene scene = loadScene(args);
    const Volume& v = *scene.volume;
    if (args.flag("json")) {
        std::printf("%s\n", jsonText(volumeJson(v)).c_str());
        return 0;
    }
    std::printf("%s\n", v.description.c_str());
    printVolume(v, nullptr, "");
    std::printf("materials  ");
    for (const Material& m : scene.materials) std::printf(" %s", m.name.c_str());
    std::printf("\n");
    return 0;
}

}  // namespace

int runInfo(const ArgList& argv) {
    std::set<std::string> valued = kSceneValued;
    std::set<std::string> flags = kSceneFlags;
    flags.insert("json");
    const Args args(argv, valued, flags, 1);
    if (args.has("phantom")) return infoPhantom(args);

    io::LoadRequest request = loadRequest(args);
    const bool json = args.flag("json");
    const std::vector<io::SeriesInfo> series =
        request.seriesId.empty() ? io::scanSeries(request) : std::vector<io::SeriesInfo>{};
    if (series.size() <= 1) {
        const io::LoadedVolume lv = io::loadVolume(request);
        if (json) {
            nlohmann::json j = volumeJson(*lv.volume);
            addMetadata(j, lv);
            if (!lv.metadata.seriesUid.empty()) j["uid"] = lv.metadata.seriesUid;
            std::printf("%s\n", jsonText(j).c_str());
        } else {
            std::printf("%s\n", lv.volume->description.c_str());
            printVolume(*lv.volume, &lv, "");
        }
        return 0;
    }
    // Several series: describe each, loading them one at a time.
    nlohmann::json list = nlohmann::json::array();
    int loadedCount = 0;
    std::string firstError;
    for (const io::SeriesInfo& s : series) {
        request.seriesId = s.id;
        nlohmann::json j;
        try {
            const io::LoadedVolume lv = io::loadVolume(request);
            ++loadedCount;
            j = volumeJson(*lv.volume);
            addMetadata(j, lv);
            if (!json) {
                std::printf("series %s: %s (%zu files)\n", s.id.c_str(), s.description.c_str(),
                            s.fileCount);
                printVolume(*lv.volume, &lv, "  ");
            }
        } catch (const io::LoadCancelled&) {
            throw;
        } catch (const Error& e) {
            if (firstError.empty()) firstError = e.what();
            j["error"] = e.reason();
            j["dims"] = {s.dims.x, s.dims.y, s.dims.z};
            if (!json) {
                std::printf("series %s: %s (%zu files)\n  error       %s\n", s.id.c_str(),
                            s.description.c_str(), s.fileCount, e.reason().c_str());
            }
        }
        j["uid"] = s.id;
        j["description"] = s.description;
        if (!s.modality.empty()) j["modality"] = s.modality;
        list.push_back(j);
    }
    if (loadedCount == 0) throw Error(firstError);
    if (json) std::printf("%s\n", jsonText(nlohmann::json{{"series", list}}).c_str());
    return 0;
}

}  // namespace diaphane::cli
