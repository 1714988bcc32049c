#pragma once
// The document the application edits: the Scene (volume, transfer function, materials, lighting,
// camera), the render settings (method, template parameters, crop and clip) and what is known
// about the data. Every user edit goes through the undo stack as one command (ChangeValue); the
// camera is navigation and is not undoable. Renderers read serials to learn what changed.

#include <QObject>
#include <QUndoStack>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/CutMask.h"
#include "core/Histogram.h"
#include "core/Image.h"
#include "core/Measurements.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"
#include "core/SliceViewSettings.h"
#include "core/VolumeAxes.h"
#include "ui/VolumeInfo.h"

namespace diaphane::ui {

class SceneDocument : public QObject {
    Q_OBJECT
public:
    /// Undo-merge ids, one per kind of value.
    enum MergeId {
        kMergeTransferFunction = 1,
        kMergeMaterials,
        kMergeLighting,
        kMergeRenderSettings,
        kMergeToneMapping,
    };
    static constexpr int kHistogramBins = 256;

    explicit SceneDocument(QObject* parent = nullptr);

    /// New data: replaces everything and clears the undo history (loading is not an edit).
    /// scene.volume is the volume as loaded; the document shows it turned by axes.
    void replaceScene(Scene scene, const RenderSettings& settings, VolumeInfo info,
                      const VolumeAxes& axes = {});

    const Scene& scene() const { return scene_; }
    /// The volume as loaded, before volumeAxes() turned it (scene().volume is the turned one).
    const std::shared_ptr<const Volume>& loadedVolume() const { return loaded_; }
    /// How the user turned the volume's axes (data without orientation); identity as loaded.
    const VolumeAxes& volumeAxes() const { return axes_; }
    const RenderSettings& renderSettings() const { return settings_; }
    const VolumeInfo& info() const { return info_; }
    const ToneMapping& toneMapping() const { return tone_; }
    /// Histogram of the scalar over its whole range, kHistogramBins bins (for the editor).
    const Histogram& histogram() const { return histogram_; }
    /// The volume's scalar range (min, max), the editor's horizontal axis.
    glm::dvec2 scalarRange() const { return scalarRange_; }
    bool hasVolume() const { return scene_.volume && !scene_.volume->empty(); }

    QUndoStack* undoStack() { return &undo_; }

    // Undoable edits; each is one command. Edits with the same non-zero mergeSerial (one
    // gesture, see beginGesture) merge into one undo step. An edit to the current value is
    // ignored.
    void setTransferFunction(const TransferFunction& tf, const QString& text,
                             quint64 mergeSerial = 0);
    void setMaterials(const std::vector<Material>& materials, const QString& text,
                      quint64 mergeSerial = 0);
    void setMaterial(int index, const Material& material, const QString& text,
                     quint64 mergeSerial = 0);
    /// Transfer function and materials together (a preset): one undo step.
    void setClassification(const TransferFunction& tf, const std::vector<Material>& materials,
                           const QString& text);
    void setLighting(const Lighting& lighting, const QString& text, quint64 mergeSerial = 0);
    void setRenderSettings(const RenderSettings& settings, const QString& text,
                           quint64 mergeSerial = 0);
    void setClipping(const Clipping& clipping, const QString& text, quint64 mergeSerial = 0);
    /// Exposure, automatic or fixed, tone curve and background (undoable).
    void setToneMapping(const ToneMapping& tone, const QString& text, quint64 mergeSerial = 0);
    /// A project's tone mapping as it opens (not an edit: no undo step).
    void restoreToneMapping(const ToneMapping& tone);
    /// With automatic exposure, what the viewport measured on a full frame (not an edit: it
    /// is not undoable and does not mark the project modified; a save keeps it). Ignored when
    /// the exposure is fixed.
    void setMeasuredExposure(float exposure);
    /// toneMapping().exposure has been measured on this scene (false after replaceScene).
    bool exposureMeasured() const { return exposureMeasured_; }
    /// Turns the volume's axes (one undo step): a new volume sharing the voxels; the crop box
    /// and plane follow the anatomy, and the camera frames the volume anew.
    void setVolumeAxes(const VolumeAxes& axes, const QString& text);

    /// What the data is, chosen by the user for data whose file does not say (an inferred
    /// modality, VolumeInfo): "CT", "MR", "PT", "OT" (core/ModalityInference.h), with the
    /// materials of the preset that suits it; one undo step.
    void setModality(const QString& modality, const std::vector<Material>& presetMaterials,
                     const QString& text);
    /// A project's modality as it opens (not an edit: no undo step).
    void restoreModality(const QString& modality);

    /// Rulers and ROIs on the slices (one undo step).
    void setMeasurements(const Measurements& measurements, const QString& text);
    const Measurements& measurements() const { return measurements_; }
    /// The 3D scissors' cut (null: nothing cut; one undo step); every renderer honours it.
    void setCut(std::shared_ptr<const CutMask> cut, const QString& text);

    /// Navigation: not undoable.
    void setCamera(const Camera& camera);
    /// The slice views' layout, cursor, zoom, window and overlay: navigation, not undoable,
    /// but saved in the project. replaceScene resets them (a project sets its own after).
    void setSliceViews(const SliceViewSettings& slices);
    const SliceViewSettings& sliceViews() const { return slices_; }
    /// A project's slice views and measurements, right after replaceScene: not an edit.
    void restoreSliceState(const SliceViewSettings& slices, const Measurements& measurements);

    /// Starts a gesture (a drag): returns the serial its edits merge under; while any gesture
    /// runs, interacting() is true and renderers show previews.
    quint64 beginGesture();
    void endGesture();
    bool interacting() const { return gestures_ > 0; }

    /// Bumped whenever the corresponding part changes (renderers compare them).
    quint64 volumeSerial() const { return volumeSerial_; }
    quint64 classificationSerial() const { return classificationSerial_; }
    quint64 lightingSerial() const { return lightingSerial_; }

signals:
    void sceneReplaced();
    /// The volume's geometry changed (setVolumeAxes): a new scene().volume, same voxels.
    void volumeGeometryChanged();
    void classificationChanged();
    void lightingChanged();
    void renderSettingsChanged();
    void cameraChanged();
    void sliceViewsChanged();
    void measurementsChanged();
    void interactionChanged(bool interacting);
    void toneMappingChanged();
    /// info().modality changed (setModality, its undo, restoreModality).
    void modalityChanged();

private:
    void applyTransferFunction(const TransferFunction& tf);
    void applyMaterials(const std::vector<Material>& materials);
    void applyLighting(const Lighting& lighting);
    void applyRenderSettings(const RenderSettings& settings);
    void applyVolumeAxes(const VolumeAxes& axes);
    void applyModality(const QString& modality);
    void applyCut(const std::shared_ptr<const CutMask>& cut);

    Scene scene_;
    std::shared_ptr<const Volume> loaded_;
    VolumeAxes axes_;
    RenderSettings settings_;
    VolumeInfo info_;
    ToneMapping tone_;
    SliceViewSettings slices_;
    Measurements measurements_;
    bool exposureMeasured_ = false;
    Histogram histogram_;
    glm::dvec2 scalarRange_{0.0, 1.0};
    QUndoStack undo_;
    quint64 nextGesture_ = 1;
    int gestures_ = 0;
    quint64 volumeSerial_ = 0;
    quint64 classificationSerial_ = 0;
    quint64 lightingSerial_ = 0;
};

}  // namespace diaphane::ui
