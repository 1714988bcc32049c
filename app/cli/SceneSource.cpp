#include "SceneSource.h"

#include <algorithm>
#include <cstdio>

#include "core/Error.h"
#include "core/Phantoms.h"
#include "core/Presets.h"
#include "core/ProjectScene.h"
#include "export/ProjectVolume.h"
#include "io/LabelVolume.h"
#include "io/VolumeLoader.h"

namespace diaphane::cli {
namespace {

void printWarnings(const io::LoadedVolume& v) {
    for (const std::string& w : v.metadata.warnings) {
        std::fprintf(stderr, "diaphane-cli: warning: %s\n", w.c_str());
    }
}

Scene sceneOf(std::shared_ptr<const Volume> volume, std::vector<Material> materials) {
    Scene scene;
    scene.volume = std::move(volume);
    scene.materials = std::move(materials);
    scene.lighting.lights = {defaultLight()};
    scene.lighting.ambient = glm::vec3(0.1f);
    glm::dvec3 lo, hi;
    scene.worldBounds(lo, hi);
    scene.camera.frame(lo, hi);
    return scene;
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

Scene loadScene(const Args& args) {
    if (const auto phantom = args.get("phantom")) {
        if (!args.positional().empty()) {
            throw UsageError("give either --phantom or a PATH, not both");
        }
        PhantomOptions options;
        options.color = args.flag("color");
        options.size = args.getInt("resolution", options.size, 4, 1024);
        return makePhantom(*phantom, options);
    }
    const io::LoadRequest request = loadRequest(args);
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
        const std::vector<int> present = io::presentLabels(*labels);
        if (const auto t = args.get("label-table")) {
            table = io::LabelTable::read(*t);
        } else if (table.empty()) {
            table = io::LabelTable::numbered(present);
        }
        printWarnings(loaded);
        return sceneOf(labels, table.materials(present));
    }
    const std::string preset =
        args.getOr("preset", choosePreset(*loaded.volume, loaded.metadata.modality));
    const auto& names = presetNames();
    if (std::find(names.begin(), names.end(), preset) == names.end()) {
        throw UsageError("unknown preset '" + preset +
                         "' (expected ct-bone, ct-skin, ct-lung, mr, color or scalar)");
    }
    // Warnings only once the scene is complete, so a failure stays one line.
    printWarnings(loaded);
    return sceneOf(loaded.volume, presetMaterials(preset, *loaded.volume));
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

}  // namespace diaphane::cli
