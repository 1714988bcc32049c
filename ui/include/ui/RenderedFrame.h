#pragma once
// A frame a renderer finished, with what it took: shown by the viewport, reported in the
// status bar and checked by tests.

#include <QImage>
#include <QMetaType>
#include <QSize>
#include <QString>

#include "core/Camera.h"
#include "core/RenderSettings.h"
#include "core/TemplateLibrary.h"

namespace diaphane::ui {

struct RenderedFrame {
    quint64 requestId = 0;
    QImage image;  ///< tone-mapped sRGB over the background, opaque (CPU frames only)
    QSize size;    ///< pixels rendered
    bool preview = false;
    Method method = Method::Phong;  ///< settings.method
    RenderSettings settings;        ///< what the frame was rendered (or prepared) with
    Camera camera;
    double renderMs = 0.0;  ///< the render itself
    /// Classification and template work done before this frame, and what it did to the
    /// templates (valid when templatesUpdated).
    double classificationMs = 0.0;
    bool templatesUpdated = false;
    TemplateLibrary::UpdateStats templateUpdate;
    /// Path tracing: samples per pixel so far in this (progressive) image; 0 for ray casting.
    int samplesPerPixel = 0;
    /// Voxels per cell of the light volume the frame read (0: none); after a light or material
    /// edit the first frame reads a coarse one.
    int lightVolumeDownsample = 0;
    /// Method fluence: what the solve chose for the fluence the frame read (FluencePlan::describe;
    /// empty for other methods).
    QString fluencePlan;
    /// GPU frames whose light volume the GPU built for this frame: what that took.
    QString gpuLighting;
    /// More of this image will follow: path-tracing passes, or a finer light volume.
    bool refining = false;
    /// The user cancelled the work that would have refined (or replaced) this image: it stays
    /// as it is until the next edit.
    bool cancelled = false;
    /// Counts the render worker's preparation steps: a request's coarse and fine steps differ
    /// (what the GPU has uploaded is known by it).
    quint64 preparedStep = 0;
    /// The exposure image was tone mapped with (CPU frames): with automatic exposure, a full
    /// frame's own (AutoExposure.h), which the viewport hands back to the document.
    float exposure = 1.0f;
    QString error;  ///< set when the frame could not be rendered (image then empty)
};

}  // namespace diaphane::ui

Q_DECLARE_METATYPE(diaphane::ui::RenderedFrame)
Q_DECLARE_METATYPE(diaphane::TemplateLibrary::UpdateStats)
