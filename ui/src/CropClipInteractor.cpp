#include "ui/CropClipInteractor.h"

#include <algorithm>
#include <cmath>

namespace diaphane::ui {
namespace {

// Minimum crop box thickness, mm: a box cannot be dragged inside out.
constexpr double kMinThickness = 1.0;

}  // namespace

CropClipInteractor::CropClipInteractor(glm::dvec3 boundsMin, glm::dvec3 boundsMax)
    : lo_(boundsMin), hi_(boundsMax) {}

void CropClipInteractor::effectiveCrop(const Clipping& c, glm::dvec3& lo, glm::dvec3& hi) const {
    lo = glm::clamp(c.cropMin, lo_, hi_);
    hi = glm::clamp(c.cropMax, lo_, hi_);
}

std::vector<CropClipInteractor::Handle> CropClipInteractor::handles(
    const Clipping& clipping, const ViewProjection& view) const {
    std::vector<Handle> out;
    if (clipping.cropEnabled) {
        glm::dvec3 lo, hi;
        effectiveCrop(clipping, lo, hi);
        const glm::dvec3 mid = 0.5 * (lo + hi);
        for (int id = 0; id < 6; ++id) {
            const int axis = id / 2;
            glm::dvec3 p = mid;
            p[axis] = (id % 2) ? hi[axis] : lo[axis];
            Handle h{id, p, {}};
            if (view.toView(p, h.pixel)) out.push_back(h);
        }
    }
    if (clipping.planeEnabled) {
        const std::vector<glm::dvec3> outline = planeOutline(clipping);
        glm::dvec3 centre = clipping.planePoint;
        if (!outline.empty()) {
            centre = glm::dvec3(0.0);
            for (const auto& p : outline) centre += p;
            centre /= double(outline.size());
        }
        Handle h{kPlaneHandle, centre, {}};
        if (view.toView(centre, h.pixel)) out.push_back(h);
    }
    return out;
}

int CropClipInteractor::handleAt(const Clipping& clipping, const ViewProjection& view,
                                 QPointF pixel) const {
    int best = -1;
    double bestDistance = kPickRadiusPixels;
    for (const Handle& h : handles(clipping, view)) {
        const QPointF d = h.pixel - pixel;
        const double dist = std::hypot(d.x(), d.y());
        if (dist <= bestDistance) {
            bestDistance = dist;
            best = h.id;
        }
    }
    return best;
}

Clipping CropClipInteractor::drag(const Clipping& start, const ViewProjection& view, int id,
                                  QPointF from, QPointF to) const {
    Clipping c = start;
    glm::dvec3 origin, axis;
    if (id == kPlaneHandle) {
        origin = start.planePoint;
        axis = glm::normalize(start.planeNormal);
    } else if (id >= 0 && id < 6) {
        glm::dvec3 lo, hi;
        effectiveCrop(start, lo, hi);
        origin = 0.5 * (lo + hi);
        origin[id / 2] = (id % 2) ? hi[id / 2] : lo[id / 2];
        axis = glm::dvec3(0.0);
        axis[id / 2] = 1.0;
    } else {
        return c;
    }
    // The axis's image on screen: mm of motion per pixel along it.
    const double reference = 0.1 * glm::length(hi_ - lo_);
    QPointF a, b;
    if (!view.toView(origin, a) || !view.toView(origin + reference * axis, b)) return c;
    const QPointF screenAxis = b - a;
    const double len2 = screenAxis.x() * screenAxis.x() + screenAxis.y() * screenAxis.y();
    if (len2 < 1e-6) return c;  // the axis points at the viewer: no sensible motion
    const QPointF m = to - from;
    const double mm = reference * (m.x() * screenAxis.x() + m.y() * screenAxis.y()) / len2;
    if (id == kPlaneHandle) {
        glm::dvec3 p = start.planePoint + mm * axis;
        c.planePoint = glm::clamp(p, lo_, hi_);
        return c;
    }
    glm::dvec3 lo, hi;
    effectiveCrop(start, lo, hi);
    const int ax = id / 2;
    if (id % 2) {
        hi[ax] = std::clamp(hi[ax] + mm, lo[ax] + kMinThickness, hi_[ax]);
    } else {
        lo[ax] = std::clamp(lo[ax] + mm, lo_[ax], hi[ax] - kMinThickness);
    }
    c.cropMin = lo;
    c.cropMax = hi;
    return c;
}

std::vector<glm::dvec3> CropClipInteractor::planeOutline(const Clipping& clipping) const {
    // Intersect the plane with the 12 box edges, then order the points around their centre.
    const glm::dvec3 n = glm::normalize(clipping.planeNormal);
    const double d0 = glm::dot(n, clipping.planePoint);
    std::vector<glm::dvec3> pts;
    for (int axis = 0; axis < 3; ++axis) {
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        for (int c1 = 0; c1 < 2; ++c1)
            for (int c2 = 0; c2 < 2; ++c2) {
                glm::dvec3 p0, p1;
                p0[a1] = p1[a1] = c1 ? hi_[a1] : lo_[a1];
                p0[a2] = p1[a2] = c2 ? hi_[a2] : lo_[a2];
                p0[axis] = lo_[axis];
                p1[axis] = hi_[axis];
                const double s0 = glm::dot(n, p0) - d0, s1 = glm::dot(n, p1) - d0;
                if ((s0 < 0.0) == (s1 < 0.0) || s0 == s1) continue;
                pts.push_back(p0 + (s0 / (s0 - s1)) * (p1 - p0));
            }
    }
    if (pts.size() < 3) return {};
    glm::dvec3 centre(0.0);
    for (const auto& p : pts) centre += p;
    centre /= double(pts.size());
    const glm::dvec3 u = glm::normalize(pts[0] - centre), v = glm::cross(n, u);
    std::sort(pts.begin(), pts.end(), [&](const glm::dvec3& a, const glm::dvec3& b) {
        return std::atan2(glm::dot(a - centre, v), glm::dot(a - centre, u)) <
               std::atan2(glm::dot(b - centre, v), glm::dot(b - centre, u));
    });
    return pts;
}

}  // namespace diaphane::ui
