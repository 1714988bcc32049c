#pragma once
// Piecewise-linear opacity over the scalar and piecewise-linear colour stops (METHOD.md §7).

#include <glm/glm.hpp>
#include <vector>

namespace diaphane {

struct OpacityPoint {
    double scalar = 0.0;
    float opacity = 0.0f;  ///< 0..1, multiplies the materials' opacity
    bool operator==(const OpacityPoint&) const = default;
};

struct ColorStop {
    double scalar = 0.0;
    glm::vec3 color{1.0f};  ///< linear RGB, 0..1
    bool operator==(const ColorStop&) const = default;
};

class TransferFunction {
public:
    /// Opacity 1 and white everywhere: the materials alone decide.
    TransferFunction() = default;

    /// Piecewise linear through the points, constant beyond the ends; 1 when there are none.
    float opacityAt(double scalar) const;
    /// Piecewise linear through the stops, constant beyond the ends; white when there are none.
    glm::vec3 colorAt(double scalar) const;

    const std::vector<OpacityPoint>& opacityPoints() const { return opacity_; }
    const std::vector<ColorStop>& colorStops() const { return colors_; }
    /// Replace all points; they are sorted by scalar and opacities clamped to [0, 1].
    void setOpacityPoints(std::vector<OpacityPoint> points);
    void setColorStops(std::vector<ColorStop> stops);
    /// Inserts in scalar order; returns the index of the new point.
    int addOpacityPoint(OpacityPoint p);
    void removeOpacityPoint(int index);
    int addColorStop(ColorStop s);
    void removeColorStop(int index);

    bool operator==(const TransferFunction&) const = default;

private:
    std::vector<OpacityPoint> opacity_;
    std::vector<ColorStop> colors_;
};

}  // namespace diaphane
