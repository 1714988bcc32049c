#include "SceneSource.h"

#include <algorithm>
#include <cstdio>

#include "core/Error.h"
#include "core/ModalityInference.h"
#include "core/Phantoms.h"
#include "core/Presets.h"
#include "core/ProjectScene.h"
#include "export/ProjectVolume.h"
#include "io/LabelVolume.h"
#include "io/SceneBuilder.h"
#include "io/VolumeLoader.h"

namespace diaphane::cli {
namespace {

void printWarnings(const io::LoadedVolume& v) {
    for (const std::string& w : v.metadata.warnings) {
        std::fprintf(stderr, "diaphane-cli: warning: %s\n", w.c_str());
    }
}

}  // namespace

io::LoadRequest loadRequest(const Args& args) {
    if (args.positional().empty()) {
        throw UsageError(
            "no data given: give a PATH (DICOM folder or file, slice folder, NRRD, "
            "MetaImage, NIfTI) or use --phantom head|hand|slab");
    }
    io::LoadRequest r;
    r.path = args.positional().front();
    r.seriesId = args.getOr("series", "");
    r.spacing = args.getVec3("spacing");
    if (r.spacing && !(r.spacing->x > 0 && r.spacing->y > 0 && r.spacing->z > 0)) {
        throw UsageError("option --spacing needs three positive numbers (mm)");
    }
    const int budgetMiB = args.getInt("memory-budget", 4096, 1, 1 << 20);
    r.memoryBudgetBytes = std::size_t(budgetMiB) << 20;
    r.resampleIrregularSpacing = args.flag("resample-spacing");
    r.correctGantryTilt = !args.flag("no-tilt-correction");
    r.stack.maskBackground = args.flag("mask-background");
    r.stack.orientation = args.getOr("orientation", r.stack.orientation);
    r.stack.segmentationPath = args.getOr("segmentation", "");
    r.stack.labelTablePath = args.getOr("label-table", "");
    return r;
}

Scene loadScene(const Args& args, std::optional<std::size_t> memoryBudgetBytes) {
    if (const auto phantom = args.get("phantom")) {
        if (!args.positional().empty()) {
            throw UsageError("give either --phantom or a PATH, not both");
        }
        PhantomOptions options;
        options.color = args.flag("color");
        options.size = args.getInt("resolution", options.size, 4, 1024);
        return makePhantom(*phantom, options);
    }
    io::LoadRequest request = loadRequest(args);
    if (memoryBudgetBytes) request.memoryBudgetBytes = *memoryBudgetBytes;
    const io::LoadedVolume loaded = io::loadVolume(request);

    std::shared_ptr<const Volume> labels = loaded.labels;
    io::LabelTable table = loaded.labelTable;
    if (const auto path = args.get("labels")) {
        io::LoadRequest lr;
        lr.path = *path;
        lr.memoryBudgetBytes = request.memoryBudgetBytes;
        labels = io::loadLabelVolume(lr, loaded);
        table = io::LabelTable();
    }
    if (labels) {
        if (const auto t = args.get("label-table")) table = io::LabelTable::read(*t);
        Scene scene = io::buildLabelScene(labels, table).scene;
        printWarnings(loaded);
        return scene;
    }
    io::BuiltScene built;
    try {
        built = io::buildScene(loaded, args.getOr("preset", ""));
    } catch (const Error& e) {
        throw UsageError(e.reason());  // an unknown --preset
    }
    // Warnings only once the scene is complete, so a failure stays one line.
    printWarnings(loaded);
    if (!built.emptyWarning.empty()) {
        std::fprintf(stderr, "diaphane-cli: warning: %s\n", built.emptyWarning.c_str());
    }
    if (!built.labelMapReason.empty()) {
        std::fprintf(stderr,
                     "diaphane-cli: a label map (%s): shown as labels, one colour per label; "
                     "--preset NAME shows the values\n",
                     built.labelMapReason.c_str());
    } else if (!loaded.metadata.modalityInferredFrom.empty()) {
        std::fprintf(stderr, "diaphane-cli: modality %s (inferred from %s): preset %s\n",
                     modalityTitle(loaded.metadata.modality).c_str(),
                     loaded.metadata.modalityInferredFrom.c_str(), built.preset.c_str());
    }
    return std::move(built.scene);
}

LoadedProject loadProject(const std::string& file) {
    LoadedProject p;
    p.project = readProject(file);
    std::vector<std::string> warnings;
    p.scene = sceneFromProject(p.project, exporting::projectVolumeLoader(&warnings), file);
    for (const std::string& w : warnings) {
        std::fprintf(stderr, "diaphane-cli: warning: %s\n", w.c_str());
    }
    return p;
}

void applyToneOptions(const Args& args, ToneMapping& tone) {
    if (args.has("exposure")) {
        tone.exposure = float(args.getDouble("exposure", 1.0, 0.0, 1e6));
        tone.autoExposure = false;
    }
    if (const auto name = args.get("tone-curve")) {
        const auto curve = toneCurveFromName(*name);
        if (!curve) {
            throw UsageError("option --tone-curve expects " + toneCurveNameList() + ", got '" +
                             *name + "'");
        }
        tone.curve = *curve;
    }
}

}  // namespace diaphane::cli
