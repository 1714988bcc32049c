#include "core/Material.h"

#include <algorithm>

namespace diaphane {

float Material::membership(double s) const {
    if (!(s == s)) return 0.0f;
    if (edge <= 0.0) return (s >= lower && s <= upper) ? 1.0f : 0.0f;
    const double half = 0.5 * edge;
    const double rise = std::clamp((s - (lower - half)) / edge, 0.0, 1.0);
    const double fall = std::clamp(((upper + half) - s) / edge, 0.0, 1.0);
    return float(std::min(rise, fall));
}

}  // namespace diaphane
