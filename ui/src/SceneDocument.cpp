#include "ui/SceneDocument.h"

#include <utility>

#include "ui/CameraController.h"
#include "ui/ChangeValue.h"

namespace diaphane::ui {

SceneDocument::SceneDocument(QObject* parent) : QObject(parent) {
    // A dark blue-grey behind the volume: black hides dark tissue edges, white washes out.
    tone_.background = glm::vec3(0.018f, 0.022f, 0.03f);
    // Every method's frames exposed alike, with a filmic shoulder (core/AutoExposure.h).
    tone_.autoExposure = true;
}

void SceneDocument::replaceScene(Scene scene, const RenderSettings& settings, VolumeInfo info,
                                 const VolumeAxes& axes) {
    loaded_ = scene.volume;
    axes_ = axes;
    if (loaded_ && !axes_.isIdentity()) {
        scene.volume = std::make_shared<const Volume>(axes_.apply(*loaded_));
    }
    scene_ = std::move(scene);
    settings_ = settings;
    info_ = std::move(info);
    histogram_ = Histogram{};
    scalarRange_ = {0.0, 1.0};
    if (hasVolume()) {
        scalarRange_ = scene_.volume->valueRange();
        if (!(scalarRange_.y > scalarRange_.x)) scalarRange_.y = scalarRange_.x + 1.0;
        histogram_ = scene_.volume->histogram(kHistogramBins, scalarRange_.x, scalarRange_.y);
    }
    slices_ = SliceViewSettings{};
    measurements_ = Measurements{};
    undo_.clear();
    exposureMeasured_ = false;
    ++volumeSerial_;
    ++classificationSerial_;
    ++lightingSerial_;
    emit sceneReplaced();
    emit classificationChanged();
    emit lightingChanged();
    emit renderSettingsChanged();
    emit cameraChanged();
    emit sliceViewsChanged();
    emit measurementsChanged();
}

void SceneDocument::setTransferFunction(const TransferFunction& tf, const QString& text,
                                        quint64 mergeSerial) {
    if (tf == scene_.transferFunction) return;
    undo_.push(new ChangeValue<TransferFunction>(
        text, [this](const TransferFunction& v) { applyTransferFunction(v); },
        scene_.transferFunction, tf, kMergeTransferFunction, mergeSerial));
}

void SceneDocument::setMaterials(const std::vector<Material>& materials, const QString& text,
                                 quint64 mergeSerial) {
    if (materials == scene_.materials) return;
    undo_.push(new ChangeValue<std::vector<Material>>(
        text, [this](const std::vector<Material>& v) { applyMaterials(v); }, scene_.materials,
        materials, kMergeMaterials, mergeSerial));
}

void SceneDocument::setMaterial(int index, const Material& material, const QString& text,
                                quint64 mergeSerial) {
    if (index < 0 || index >= int(scene_.materials.size())) return;
    std::vector<Material> next = scene_.materials;
    next[std::size_t(index)] = material;
    setMaterials(next, text, mergeSerial);
}

void SceneDocument::setClassification(const TransferFunction& tf,
                                      const std::vector<Material>& materials, const QString& text) {
    if (tf == scene_.transferFunction && materials == scene_.materials) return;
    undo_.beginMacro(text);
    setTransferFunction(tf, text);
    setMaterials(materials, text);
    undo_.endMacro();
}

void SceneDocument::setLighting(const Lighting& lighting, const QString& text,
                                quint64 mergeSerial) {
    if (lighting == scene_.lighting) return;
    undo_.push(new ChangeValue<Lighting>(
        text, [this](const Lighting& v) { applyLighting(v); }, scene_.lighting, lighting,
        kMergeLighting, mergeSerial));
}

void SceneDocument::setRenderSettings(const RenderSettings& settings, const QString& text,
                                      quint64 mergeSerial) {
    undo_.push(new ChangeValue<RenderSettings>(
        text, [this](const RenderSettings& v) { applyRenderSettings(v); }, settings_, settings,
        kMergeRenderSettings, mergeSerial));
}

void SceneDocument::setClipping(const Clipping& clipping, const QString& text,
                                quint64 mergeSerial) {
    if (clipping == settings_.clipping) return;
    RenderSettings next = settings_;
    next.clipping = clipping;
    setRenderSettings(next, text, mergeSerial);
}

void SceneDocument::setVolumeAxes(const VolumeAxes& axes, const QString& text) {
    if (axes == axes_ || !hasVolume()) return;
    glm::dvec3 lo, hi;
    scene_.worldBounds(lo, hi);
    const Clipping clipping = VolumeAxes::moved(settings_.clipping, axes_, axes, 0.5 * (lo + hi));
    undo_.beginMacro(text);
    undo_.push(new ChangeValue<VolumeAxes>(
        text, [this](const VolumeAxes& v) { applyVolumeAxes(v); }, axes_, axes));
    setClipping(clipping, text);
    undo_.endMacro();
}

void SceneDocument::setModality(const QString& modality,
                                const std::vector<Material>& presetMaterials, const QString& text) {
    if (modality == info_.modality || !hasVolume()) return;
    undo_.beginMacro(text);
    undo_.push(new ChangeValue<QString>(
        text, [this](const QString& m) { applyModality(m); }, info_.modality, modality));
    setClassification(TransferFunction{}, presetMaterials, text);
    undo_.endMacro();
}

void SceneDocument::restoreModality(const QString& modality) {
    if (modality != info_.modality) applyModality(modality);
}

void SceneDocument::applyModality(const QString& modality) {
    info_.modality = modality;
    emit modalityChanged();
}

void SceneDocument::setToneMapping(const ToneMapping& tone, const QString& text,
                                   quint64 mergeSerial) {
    if (tone == tone_) return;
    undo_.push(new ChangeValue<ToneMapping>(
        text, [this](const ToneMapping& v) { restoreToneMapping(v); }, tone_, tone,
        kMergeToneMapping, mergeSerial));
}

void SceneDocument::restoreToneMapping(const ToneMapping& tone) {
    if (tone == tone_) return;
    // A fixed exposure, or an automatic one as saved, counts as measured: it is kept within
    // the dead band, so a reopened project looks as it was saved.
    exposureMeasured_ = true;
    tone_ = tone;
    emit toneMappingChanged();
}

void SceneDocument::setMeasuredExposure(float exposure) {
    if (!tone_.autoExposure || !(exposure > 0.0f)) return;
    exposureMeasured_ = true;
    if (exposure == tone_.exposure) return;
    tone_.exposure = exposure;
    emit toneMappingChanged();
}

void SceneDocument::setCamera(const Camera& camera) {
    if (camera == scene_.camera) return;
    scene_.camera = camera;
    emit cameraChanged();
}

void SceneDocument::setSliceViews(const SliceViewSettings& slices) {
    if (slices == slices_) return;
    slices_ = slices;
    emit sliceViewsChanged();
}

void SceneDocument::restoreSliceState(const SliceViewSettings& slices,
                                      const Measurements& measurements) {
    slices_ = slices;
    measurements_ = measurements;
    emit sliceViewsChanged();
    emit measurementsChanged();
}

void SceneDocument::setMeasurements(const Measurements& measurements, const QString& text) {
    if (measurements == measurements_) return;
    undo_.push(new ChangeValue<Measurements>(
        text,
        [this](const Measurements& v) {
            measurements_ = v;
            emit measurementsChanged();
        },
        measurements_, measurements));
}

void SceneDocument::setCut(std::shared_ptr<const CutMask> cut, const QString& text) {
    if (cut && cut->empty()) cut = nullptr;
    if (cut == scene_.cut) return;
    undo_.push(new ChangeValue<std::shared_ptr<const CutMask>>(
        text, [this](const std::shared_ptr<const CutMask>& v) { applyCut(v); }, scene_.cut,
        std::move(cut)));
}

void SceneDocument::applyCut(const std::shared_ptr<const CutMask>& cut) {
    scene_.cut = cut;
    // What is visible changed, as for a classification edit: every renderer draws anew.
    ++classificationSerial_;
    emit classificationChanged();
}

quint64 SceneDocument::beginGesture() {
    if (gestures_++ == 0) emit interactionChanged(true);
    return nextGesture_++;
}

void SceneDocument::endGesture() {
    if (gestures_ == 0) return;
    if (--gestures_ == 0) emit interactionChanged(false);
}

void SceneDocument::applyTransferFunction(const TransferFunction& tf) {
    scene_.transferFunction = tf;
    ++classificationSerial_;
    emit classificationChanged();
}

void SceneDocument::applyMaterials(const std::vector<Material>& materials) {
    scene_.materials = materials;
    ++classificationSerial_;
    emit classificationChanged();
}

void SceneDocument::applyLighting(const Lighting& lighting) {
    scene_.lighting = lighting;
    ++lightingSerial_;
    emit lightingChanged();
}

void SceneDocument::applyVolumeAxes(const VolumeAxes& axes) {
    axes_ = axes;
    scene_.volume = std::make_shared<const Volume>(axes_.apply(*loaded_));
    ++volumeSerial_;
    emit volumeGeometryChanged();
    // The view frames the volume as it now lies (a turned head faces the viewer upright).
    scene_.camera = CameraController::reset(scene_);
    emit cameraChanged();  // also when the framing is the same: every renderer takes the volume
}

void SceneDocument::applyRenderSettings(const RenderSettings& settings) {
    settings_ = settings;
    emit renderSettingsChanged();
}

}  // namespace diaphane::ui
