#pragma once
// One frame the viewport asks a renderer for: a copy of everything the frame depends on, plus
// the document serials that tell a renderer which of its caches are stale.

#include <QtGlobal>

#include "core/Image.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"

namespace diaphane::ui {

struct RenderRequest {
    quint64 id = 0;  ///< increasing per request
    Scene scene;     ///< volume (shared), classification, lighting, camera
    RenderSettings settings;
    ToneMapping tone;
    int width = 0;  ///< pixels to render (a preview is smaller than the view)
    int height = 0;
    bool preview = false;
    quint64 volumeSerial = 0;
    quint64 classificationSerial = 0;
    quint64 lightingSerial = 0;
};

}  // namespace diaphane::ui
