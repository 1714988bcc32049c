#pragma once
// The six standard views of patient space (LPS): anterior looks from -y, posterior from +y,
// left from +x, right from -x, superior from +z, inferior from -z.

#include <QString>
#include <array>

namespace diaphane::ui {

enum class StandardView { Anterior, Posterior, Left, Right, Superior, Inferior };

inline constexpr std::array<StandardView, 6> kStandardViews = {
    StandardView::Anterior, StandardView::Posterior, StandardView::Left,
    StandardView::Right,    StandardView::Superior,  StandardView::Inferior};

QString standardViewName(StandardView view);

}  // namespace diaphane::ui
