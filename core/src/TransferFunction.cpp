#include "core/TransferFunction.h"

#include <algorithm>

#include "core/Check.h"

namespace diaphane {
namespace {

template <typename P, typename V, typename Get>
V piecewiseLinear(const std::vector<P>& pts, double s, V fallback, Get get) {
    if (pts.empty()) return fallback;
    if (s <= pts.front().scalar) return get(pts.front());
    if (s >= pts.back().scalar) return get(pts.back());
    const auto hi = std::upper_bound(pts.begin(), pts.end(), s,
                                     [](double v, const P& p) { return v < p.scalar; });
    const auto lo = hi - 1;
    const double span = hi->scalar - lo->scalar;
    const float f = span > 0.0 ? float((s - lo->scalar) / span) : 1.0f;
    return get(*lo) + f * (get(*hi) - get(*lo));
}

template <typename P>
int insertSorted(std::vector<P>& pts, P p) {
    const auto at = std::upper_bound(pts.begin(), pts.end(), p.scalar,
                                     [](double v, const P& q) { return v < q.scalar; });
    const auto inserted = pts.insert(at, p);
    return int(inserted - pts.begin());
}

}  // namespace

float TransferFunction::opacityAt(double s) const {
    return piecewiseLinear(opacity_, s, 1.0f, [](const OpacityPoint& p) { return p.opacity; });
}

glm::vec3 TransferFunction::colorAt(double s) const {
    return piecewiseLinear(colors_, s, glm::vec3(1.0f), [](const ColorStop& c) { return c.color; });
}

void TransferFunction::setOpacityPoints(std::vector<OpacityPoint> points) {
    for (auto& p : points) p.opacity = std::clamp(p.opacity, 0.0f, 1.0f);
    std::stable_sort(points.begin(), points.end(),
                     [](const auto& a, const auto& b) { return a.scalar < b.scalar; });
    opacity_ = std::move(points);
}

void TransferFunction::setColorStops(std::vector<ColorStop> stops) {
    std::stable_sort(stops.begin(), stops.end(),
                     [](const auto& a, const auto& b) { return a.scalar < b.scalar; });
    colors_ = std::move(stops);
}

int TransferFunction::addOpacityPoint(OpacityPoint p) {
    p.opacity = std::clamp(p.opacity, 0.0f, 1.0f);
    return insertSorted(opacity_, p);
}

void TransferFunction::removeOpacityPoint(int index) {
    DIAPHANE_CHECK(index >= 0 && index < int(opacity_.size()));
    opacity_.erase(opacity_.begin() + index);
}

int TransferFunction::addColorStop(ColorStop s) { return insertSorted(colors_, s); }

void TransferFunction::removeColorStop(int index) {
    DIAPHANE_CHECK(index >= 0 && index < int(colors_.size()));
    colors_.erase(colors_.begin() + index);
}

}  // namespace diaphane
