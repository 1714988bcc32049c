#pragma once
// The built-in demo the application opens on: the colour head phantom rendered with scatterer
// templates, so a first start shows the method (translucent skin, ears lit through).

#include "core/RenderSettings.h"
#include "core/Scene.h"
#include "ui/VolumeInfo.h"

namespace diaphane::ui {

struct DemoScene {
    Scene scene;
    RenderSettings settings;
    VolumeInfo info;
};

/// size: voxels along the largest axis (the phantom's physical size does not change).
DemoScene makeDemoScene(int size = 128);

}  // namespace diaphane::ui
