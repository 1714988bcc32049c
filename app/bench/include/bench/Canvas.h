#pragma once
// A small RGB raster for the benchmark's plot: anti-aliased lines and discs, filled rectangles
// and text. Text is rendered with VTK's FreeType tools (fonts built into VTK, no GL, no display);
// without VTK, text() draws nothing and hasText() says so.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/Image.h"

namespace diaphane::bench {

class Canvas {
public:
    enum class Align { Start, Centre, End };

    Canvas(int width, int height, glm::vec3 background = glm::vec3(1.0f));

    int width() const { return width_; }
    int height() const { return height_; }

    /// A segment of the given width in pixels; coordinates are pixel units, y down.
    void line(glm::dvec2 a, glm::dvec2 b, glm::vec3 color, double width = 1.0);
    void disc(glm::dvec2 centre, double radius, glm::vec3 color);
    void rectangle(glm::dvec2 lo, glm::dvec2 hi, glm::vec3 color);
    /// Text anchored at p: h and v say which side of the text p is on. vertical: rotated 90
    /// degrees counter-clockwise (an axis title). Returns the text's width and height.
    glm::ivec2 text(glm::dvec2 p, const std::string& s, int sizePx, glm::vec3 color,
                    Align h = Align::Start, Align v = Align::Start, bool vertical = false);
    /// Size text() would take.
    glm::ivec2 measure(const std::string& s, int sizePx) const;
    static bool hasText();

    Rgba8Image toRgba8() const;

private:
    void blend(int x, int y, glm::vec3 color, float coverage);

    int width_;
    int height_;
    std::vector<glm::vec3> pixels_;  ///< sRGB-encoded values in [0, 1]
};

}  // namespace diaphane::bench
