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
    Method method = Method::Phong;
    Camera camera;
    double renderMs = 0.0;  ///< the render itself
    /// Classification and template work done before this frame, and what it did to the
    /// templates (valid when templatesUpdated).
    double classificationMs = 0.0;
    bool templatesUpdated = false;
    TemplateLibrary::UpdateStats templateUpdate;
    /// Path tracing: samples per pixel so far in this (progressive) image; 0 for ray casting.
    int samplesPerPixel = 0;
    /// Path tracing: more passes of this image will follow.
    bool refining = false;
    QString error;  ///< set when the frame could not be rendered (image then empty)
};

}  // namespace diaphane::ui

Q_DECLARE_METATYPE(diaphane::ui::RenderedFrame)
Q_DECLARE_METATYPE(diaphane::TemplateLibrary::UpdateStats)
