#include "bench/Canvas.h"

#include <algorithm>
#include <cmath>

#ifdef DIAPHANE_BENCH_HAVE_VTK
#include <vtkFreeTypeTools.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#endif

namespace diaphane::bench {
namespace {

struct Glyphs {
    int width = 0;
    int height = 0;
    std::vector<float> alpha;  ///< rows from the top
};

Glyphs render(const std::string& s, int sizePx) {
    Glyphs g;
#ifdef DIAPHANE_BENCH_HAVE_VTK
    if (s.empty()) return g;
    vtkNew<vtkTextProperty> prop;
    prop->SetFontFamilyToArial();
    prop->SetFontSize(sizePx);
    prop->SetColor(1.0, 1.0, 1.0);
    prop->SetJustificationToLeft();
    prop->SetVerticalJustificationToBottom();
    vtkNew<vtkImageData> image;
    int dims[2] = {0, 0};
    vtkFreeTypeTools* ft = vtkFreeTypeTools::GetInstance();
    ft->ScaleToPowerTwoOff();
    if (!ft->RenderString(prop.Get(), vtkStdString(s), 72, image.Get(), dims)) return g;
    int extent[6];
    image->GetExtent(extent);
    const int w = extent[1] - extent[0] + 1, h = extent[3] - extent[2] + 1;
    if (w <= 0 || h <= 0 || image->GetNumberOfScalarComponents() < 4) return g;
    g.width = w;
    g.height = h;
    g.alpha.resize(std::size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const auto* p = static_cast<const unsigned char*>(
                image->GetScalarPointer(extent[0] + x, extent[2] + y, 0));
            g.alpha[std::size_t(h - 1 - y) * w + x] = float(p[3]) / 255.0f;
        }
#else
    (void)s;
    (void)sizePx;
#endif
    return g;
}

double place(double p, int extent, Canvas::Align a) {
    switch (a) {
        case Canvas::Align::Start:
            return p;
        case Canvas::Align::Centre:
            return p - 0.5 * extent;
        case Canvas::Align::End:
            return p - extent;
    }
    return p;
}

}  // namespace

Canvas::Canvas(int width, int height, glm::vec3 background)
    : width_(width), height_(height), pixels_(std::size_t(width) * height, background) {}

bool Canvas::hasText() {
#ifdef DIAPHANE_BENCH_HAVE_VTK
    return true;
#else
    return false;
#endif
}

void Canvas::blend(int x, int y, glm::vec3 color, float coverage) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || coverage <= 0.0f) return;
    glm::vec3& p = pixels_[std::size_t(y) * width_ + x];
    p += std::min(coverage, 1.0f) * (color - p);
}

void Canvas::line(glm::dvec2 a, glm::dvec2 b, glm::vec3 color, double width) {
    const double r = 0.5 * width + 1.0;
    const int x0 = int(std::floor(std::min(a.x, b.x) - r)),
              x1 = int(std::ceil(std::max(a.x, b.x) + r));
    const int y0 = int(std::floor(std::min(a.y, b.y) - r)),
              y1 = int(std::ceil(std::max(a.y, b.y) + r));
    const glm::dvec2 d = b - a;
    const double len2 = glm::dot(d, d);
    for (int y = std::max(0, y0); y <= std::min(height_ - 1, y1); ++y)
        for (int x = std::max(0, x0); x <= std::min(width_ - 1, x1); ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
            const double dist = glm::length(p - (a + t * d));
            blend(x, y, color, float(std::clamp(0.5 * width + 0.5 - dist, 0.0, 1.0)));
        }
}

void Canvas::disc(glm::dvec2 c, double radius, glm::vec3 color) {
    for (int y = int(c.y - radius - 1); y <= int(c.y + radius + 1); ++y)
        for (int x = int(c.x - radius - 1); x <= int(c.x + radius + 1); ++x) {
            const double dist = glm::length(glm::dvec2(x + 0.5, y + 0.5) - c);
            blend(x, y, color, float(std::clamp(radius + 0.5 - dist, 0.0, 1.0)));
        }
}

void Canvas::rectangle(glm::dvec2 lo, glm::dvec2 hi, glm::vec3 color) {
    for (int y = std::max(0, int(lo.y)); y < std::min(height_, int(std::ceil(hi.y))); ++y)
        for (int x = std::max(0, int(lo.x)); x < std::min(width_, int(std::ceil(hi.x))); ++x) {
            blend(x, y, color, 1.0f);
        }
}

glm::ivec2 Canvas::measure(const std::string& s, int sizePx) const {
    const Glyphs g = render(s, sizePx);
    return {g.width, g.height};
}

glm::ivec2 Canvas::text(glm::dvec2 p, const std::string& s, int sizePx, glm::vec3 color, Align h,
                        Align v, bool vertical) {
    const Glyphs g = render(s, sizePx);
    if (g.width == 0) return {0, 0};
    // Vertical text: the bitmap turned a quarter counter-clockwise, so it reads bottom to top.
    const int w = vertical ? g.height : g.width, ht = vertical ? g.width : g.height;
    const int x0 = int(std::lround(place(p.x, w, h))), y0 = int(std::lround(place(p.y, ht, v)));
    for (int y = 0; y < ht; ++y)
        for (int x = 0; x < w; ++x) {
            const float a = vertical ? g.alpha[std::size_t(x) * g.width + (g.width - 1 - y)]
                                     : g.alpha[std::size_t(y) * g.width + x];
            blend(x0 + x, y0 + y, color, a);
        }
    return {w, ht};
}

Rgba8Image Canvas::toRgba8() const {
    Rgba8Image out;
    out.width = width_;
    out.height = height_;
    out.rgba.resize(std::size_t(width_) * height_ * 4);
    for (std::size_t i = 0; i < pixels_.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            out.rgba[4 * i + c] =
                std::uint8_t(std::lround(std::clamp(pixels_[i][c], 0.0f, 1.0f) * 255.0f));
        }
        out.rgba[4 * i + 3] = 255;
    }
    return out;
}

}  // namespace diaphane::bench
