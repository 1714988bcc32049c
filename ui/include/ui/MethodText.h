#pragma once
// The table of methods (core/Methods.h) as the GUI shows it: labels and descriptions,
// translatable under the context "Methods".

#include <QString>

#include "core/Methods.h"
#include "ui/RenderedFrame.h"

namespace diaphane::ui {

/// "Templates, cached light volume".
QString methodLabel(Method m);
/// One line for a tooltip.
QString methodDescription(Method m);
/// The status bar's quality of a frame: "preview", "full quality", "coarse light volume (1/8),
/// refining", "... cancelled"; never "full quality" for a frame more refinement will replace.
QString frameQuality(const ui::RenderedFrame& f);

}  // namespace diaphane::ui
