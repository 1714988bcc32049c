#include "ui/SceneFromVolume.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <algorithm>

#include "core/Presets.h"
#include "io/LabelVolume.h"
#include "io/SceneBuilder.h"
#include "io/VolumeFormat.h"
#include "ui/SceneDocument.h"

namespace diaphane::ui {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("SceneFromVolume", text); }

QString q(const std::string& s) { return QString::fromStdString(s); }

// The method carries over; crop and clipping start afresh, the plane (off) through the centre
// of the new volume, so that turning it on cuts the volume in half wherever the data lies.
RenderSettings carryOver(const RenderSettings& current, const Scene& scene) {
    RenderSettings s = current;
    s.clipping = Clipping{};
    glm::dvec3 lo, hi;
    scene.worldBounds(lo, hi);
    s.clipping.planePoint = 0.5 * (lo + hi);
    return s;
}

}  // namespace

LoadedScene sceneFromVolume(const io::LoadedVolume& loaded, const QString& sourcePath,
                            const RenderSettings& current) {
    LoadedScene out;
    const io::BuiltScene built = io::buildScene(loaded);
    out.scene = built.scene;
    out.settings = carryOver(current, out.scene);
    out.info = volumeInfo(loaded.metadata, sourcePath, loaded.volume->isColor());
    out.info.headScan = isHeadScan(*loaded.volume, io::modalityHints(loaded));
    if (!built.emptyWarning.empty()) out.info.warnings.prepend(q(built.emptyWarning));
    if (!built.labelMapReason.empty()) {
        out.info.kind = DataKind::Labels;
        out.info.labelMapReason = q(built.labelMapReason);
        out.info.units = tr("label");
        out.info.warnings.prepend(
            tr("Shown as labels, one colour per label (%1 labels): the file holds %2. Show as "
               "scalar values above renders the numbers instead.")
                .arg(out.scene.materials.size())
                .arg(out.info.labelMapReason));
    }
    if (loaded.labels && !loaded.labelTable.empty()) {
        // A slice stack with a segmentation: offered through "materials from label volume".
        out.info.warnings << tr(
            "A segmentation came with the slices; use Materials from label "
            "volume to classify by it.");
    }
    return out;
}

VolumeInfo volumeInfo(const io::VolumeMetadata& md, const QString& sourcePath, bool color) {
    VolumeInfo info;
    const QFileInfo file(sourcePath);
    info.sourcePath = file.absoluteFilePath();
    info.title = file.fileName().isEmpty() ? sourcePath : file.fileName();
    if (!md.seriesDescription.empty())
        info.title += QStringLiteral(" - ") + q(md.seriesDescription);
    const std::string_view format = io::formatName(md.format);
    info.format = QString::fromUtf8(format.data(), int(format.size()));
    info.modality = q(md.modality);
    if (!md.modalityInferredFrom.empty()) {
        info.inferredModality = info.modality;
        info.modalityInferredFrom = q(md.modalityInferredFrom);
    } else {
        info.fileModality = info.modality;
    }
    info.patient = q(md.patientName);
    if (!md.patientId.empty()) info.patient += QStringLiteral(" (%1)").arg(q(md.patientId));
    info.study = q(md.studyDescription);
    info.series = q(md.seriesDescription);
    info.units = q(md.units);
    info.kind = color ? DataKind::Color : DataKind::Scalar;
    for (const std::string& w : md.warnings) info.warnings << q(w);
    info.orientationAssumed = md.orientationAssumed;
    return info;
}

LoadedScene sceneFromLabels(std::shared_ptr<const Volume> labels, const io::LabelTable& table,
                            const VolumeInfo& base, const QString& labelPath,
                            const RenderSettings& current) {
    LoadedScene out;
    out.scene = io::buildLabelScene(std::move(labels), table).scene;
    out.settings = carryOver(current, out.scene);
    out.info = base;
    out.info.kind = DataKind::Labels;
    out.info.title = tr("Labels %1 on %2").arg(QFileInfo(labelPath).fileName(), base.title);
    out.info.units = tr("label");
    out.info.warnings.prepend(
        tr("Classified by the label volume %1: one material per label (%2 labels); the colours "
           "are the label table's, not the data's.")
            .arg(labelPath)
            .arg(out.scene.materials.size()));
    return out;
}

void showVolumeAs(SceneDocument& document, DataKind kind) {
    const VolumeInfo& now = document.info();
    if (!document.hasVolume() || now.labelMapReason.isEmpty() || kind == DataKind::Color ||
        kind == now.kind) {
        return;
    }
    auto volume = std::make_shared<Volume>(*document.loadedVolume());  // shares the voxels
    volume->labelMap = kind == DataKind::Labels;
    Scene scene = document.scene();
    VolumeInfo info = now;
    info.kind = kind;
    scene.transferFunction = TransferFunction{};
    if (kind == DataKind::Labels) {
        scene.materials = io::buildLabelScene(volume, io::LabelTable{}).scene.materials;
        info.units = tr("label");
    } else {
        const std::string preset =
            choosePreset(*volume, info.modality.toStdString(), info.headScan);
        scene.materials = presetMaterials(preset, *volume);
        info.units.clear();
    }
    scene.volume = std::move(volume);
    document.replaceScene(std::move(scene), document.renderSettings(), info, document.volumeAxes());
}

}  // namespace diaphane::ui
