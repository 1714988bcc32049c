#pragma once
// What the export dialogs ask for: a screenshot or a movie of the document.

#include <QString>
#include <vector>

#include "core/Camera.h"
#include "export/MovieSettings.h"

namespace diaphane::ui {

struct ScreenshotOptions {
    QString file;  ///< PNG
    int width = 0;
    int height = 0;
    bool transparentBackground = false;
};

struct MovieOptions {
    enum class Path { Turntable, Keyframes };
    Path path = Path::Turntable;
    double azimuthSweepDeg = 360.0;  ///< turntable: one turn
    double elevationSwingDeg = 0.0;  ///< turntable: up and down by this much
    std::vector<Camera> keys;        ///< keyframes, spread evenly over the duration
    double durationSec = 8.0;
    double fps = 30.0;
    int width = 1280;
    int height = 720;
    exporting::MovieFormat format = exporting::MovieFormat::Mp4;
    QString out;  ///< the MP4 file or the PNG folder
};

}  // namespace diaphane::ui
