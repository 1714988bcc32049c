#pragma once
// The document the application edits: the Scene (volume, transfer function, materials, lighting,
// camera), the render settings (method, template parameters, crop and clip) and what is known
// about the data. Every user edit goes through the undo stack as one command (ChangeValue); the
// camera is navigation and is not undoable. Renderers read serials to learn what changed.

#include <QObject>
#include <QUndoStack>
#include <glm/glm.hpp>
#include <vector>

#include "core/Histogram.h"
#include "core/Image.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"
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
    };
    static constexpr int kHistogramBins = 256;

    explicit SceneDocument(QObject* parent = nullptr);

    /// New data: replaces everything and clears the undo history (loading is not an edit).
    void replaceScene(Scene scene, const RenderSettings& settings, VolumeInfo info);

    const Scene& scene() const { return scene_; }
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

    /// Navigation: not undoable.
    void setCamera(const Camera& camera);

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
    void classificationChanged();
    void lightingChanged();
    void renderSettingsChanged();
    void cameraChanged();
    void interactionChanged(bool interacting);

private:
    void applyTransferFunction(const TransferFunction& tf);
    void applyMaterials(const std::vector<Material>& materials);
    void applyLighting(const Lighting& lighting);
    void applyRenderSettings(const RenderSettings& settings);

    Scene scene_;
    RenderSettings settings_;
    VolumeInfo info_;
    ToneMapping tone_;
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
