#include "bench/ParetoPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "bench/Canvas.h"
#include "core/Image.h"
#include "core/Methods.h"

namespace diaphane::bench {
namespace {

constexpr int kPanelW = 640, kPanelH = 500, kLegendH = 40, kCaptionH = 26;
constexpr int kMarginL = 70, kMarginR = 16, kMarginT = 34, kMarginB = 50;

// The legend's families: every method of the table, then our GPU renderer and VTK's mappers.
const std::vector<std::pair<std::string, glm::vec3>>& families() {
    static const std::vector<std::pair<std::string, glm::vec3>> all = [] {
        std::vector<std::pair<std::string, glm::vec3>> f;
        for (const MethodInfo& m : methods()) f.emplace_back(std::string(m.name), m.plotColor);
        f.emplace_back("gpu", glm::vec3(0.09f, 0.75f, 0.81f));
        f.emplace_back("vtk", glm::vec3(0.55f, 0.34f, 0.29f));
        return f;
    }();
    return all;
}

glm::vec3 familyColor(const std::string& name) {
    for (const auto& [family, color] : families()) {
        if (family == name) return color;
    }
    return glm::vec3(0.0f);
}

std::string tickLabel(double v) {
    char buf[32];
    if (v >= 1e-3 && v < 1e6) {
        std::snprintf(buf, sizeof buf, "%g", v);
    } else {
        std::snprintf(buf, sizeof buf, "%.0e", v);
    }
    return buf;
}

struct Axis {
    double lo, hi;  // log10
    // The largest 1-2-5 value below the data and the smallest above, so points spread out.
    void fit(double minV, double maxV) {
        const double steps[] = {1.0, 2.0, 5.0, 10.0};
        const double dlo = std::floor(std::log10(minV * 0.97));
        lo = dlo;
        for (double m : steps) {
            if (m * std::pow(10.0, dlo) <= minV * 0.97) lo = std::log10(m * std::pow(10.0, dlo));
        }
        const double dhi = std::floor(std::log10(maxV * 1.03));
        hi = dhi + 1.0;
        for (int i = 3; i >= 0; --i) {
            if (steps[i] * std::pow(10.0, dhi) >= maxV * 1.03)
                hi = std::log10(steps[i] * std::pow(10.0, dhi));
        }
        if (hi - lo < std::log10(5.0)) hi = lo + std::log10(5.0);
    }
    double at(double v, double p0, double p1) const {
        return p0 + (std::log10(v) - lo) / (hi - lo) * (p1 - p0);
    }
};

struct Box {
    double x0, y0, x1, y1;
    bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

void drawPanel(Canvas& c, int ox, int oy, const PlotPanel& panel, const std::string& xTitle,
               const std::string& yTitle) {
    const glm::vec3 black(0.0f), grid(0.88f);
    const double px0 = ox + kMarginL, px1 = ox + kPanelW - kMarginR;
    const double py0 = oy + kMarginT, py1 = oy + kPanelH - kMarginB;
    c.text({ox + kPanelW / 2.0, oy + 8.0}, panel.title, 15, black, Canvas::Align::Centre);
    std::vector<PlotPoint> pts;
    for (const PlotPoint& p : panel.points) {
        if (p.ms > 0.0 && p.error > 0.0 && std::isfinite(p.ms) && std::isfinite(p.error)) {
            pts.push_back(p);
        }
    }
    if (pts.empty()) return;
    double xmin = 1e300, xmax = 0, ymin = 1e300, ymax = 0;
    for (const PlotPoint& p : pts) {
        xmin = std::min(xmin, p.ms);
        xmax = std::max(xmax, p.ms);
        ymin = std::min(ymin, p.error);
        ymax = std::max(ymax, p.error);
    }
    Axis ax, ay;
    ax.fit(xmin, xmax);
    ay.fit(ymin, ymax);
    // Grid at 1, 2 and 5 of each decade, labels at each decade (and 2, 5 for short axes).
    for (int dec = int(std::floor(ax.lo)); dec <= int(std::ceil(ax.hi)); ++dec)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, dec);
            if (std::log10(v) < ax.lo - 1e-9 || std::log10(v) > ax.hi + 1e-9) continue;
            const double x = ax.at(v, px0, px1);
            c.line({x, py0}, {x, py1}, m == 1.0 ? glm::vec3(0.8f) : grid, 1.0);
            if (m == 1.0 || ax.hi - ax.lo <= 2.5) {
                c.text({x, py1 + 6}, tickLabel(v), 12, black, Canvas::Align::Centre);
            }
        }
    for (int dec = int(std::floor(ay.lo)); dec <= int(std::ceil(ay.hi)); ++dec)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, dec);
            if (std::log10(v) < ay.lo - 1e-9 || std::log10(v) > ay.hi + 1e-9) continue;
            const double y = ay.at(v, py1, py0);
            c.line({px0, y}, {px1, y}, m == 1.0 ? glm::vec3(0.8f) : grid, 1.0);
            if (m == 1.0 || ay.hi - ay.lo <= 2.5) {
                c.text({px0 - 6, y}, tickLabel(v), 12, black, Canvas::Align::End,
                       Canvas::Align::Centre);
            }
        }
    c.line({px0, py0}, {px0, py1}, black, 1.2);
    c.line({px0, py1}, {px1, py1}, black, 1.2);
    c.text({(px0 + px1) / 2, py1 + 26}, panel.xTitle.empty() ? xTitle : panel.xTitle, 13, black,
           Canvas::Align::Centre);
    c.text({ox + 6.0, (py0 + py1) / 2}, panel.yTitle.empty() ? yTitle : panel.yTitle, 13, black,
           Canvas::Align::Start, Canvas::Align::Centre, true);

    if (panel.series) {
        // Each label's points joined in x order, the label written once, at its last point.
        std::map<std::string, std::vector<std::size_t>> byLabel;
        for (std::size_t i = 0; i < pts.size(); ++i) byLabel[pts[i].label].push_back(i);
        std::vector<PlotPoint> labelled;
        for (auto& [label, idx] : byLabel) {
            std::sort(idx.begin(), idx.end(),
                      [&](std::size_t a, std::size_t b) { return pts[a].ms < pts[b].ms; });
            for (std::size_t k = 1; k < idx.size(); ++k) {
                const PlotPoint &a = pts[idx[k - 1]], &b = pts[idx[k]];
                c.line({ax.at(a.ms, px0, px1), ay.at(a.error, py1, py0)},
                       {ax.at(b.ms, px0, px1), ay.at(b.error, py1, py0)}, familyColor(a.family),
                       1.5);
            }
            labelled.push_back(pts[idx.back()]);
        }
        for (PlotPoint& p : pts) {
            if (std::none_of(labelled.begin(), labelled.end(), [&](const PlotPoint& l) {
                    return l.label == p.label && l.ms == p.ms && l.error == p.error;
                })) {
                p.label.clear();
            }
        }
    }
    // The Pareto front as a staircase: nothing below-left of it was measured.
    const std::vector<std::size_t> fr =
        panel.front ? ParetoPlot::front(pts) : std::vector<std::size_t>{};
    for (std::size_t k = 1; k < fr.size(); ++k) {
        const PlotPoint &a = pts[fr[k - 1]], &b = pts[fr[k]];
        const glm::dvec2 pa(ax.at(a.ms, px0, px1), ay.at(a.error, py1, py0));
        const glm::dvec2 pb(ax.at(b.ms, px0, px1), ay.at(b.error, py1, py0));
        c.line(pa, {pb.x, pa.y}, glm::vec3(0.6f), 1.5);
        c.line({pb.x, pa.y}, pb, glm::vec3(0.6f), 1.5);
    }
    std::vector<Box> used;
    for (const PlotPoint& p : pts) {
        const glm::dvec2 q(ax.at(p.ms, px0, px1), ay.at(p.error, py1, py0));
        used.push_back({q.x - 4, q.y - 4, q.x + 4, q.y + 4});
    }
    // Points, then labels where they overlap nothing placed so far (else the least bad spot).
    for (const PlotPoint& p : pts) {
        const glm::dvec2 q(ax.at(p.ms, px0, px1), ay.at(p.error, py1, py0));
        c.disc(q, 4.0, familyColor(p.family));
    }
    for (const PlotPoint& p : pts) {
        if (p.label.empty()) continue;
        const glm::dvec2 q(ax.at(p.ms, px0, px1), ay.at(p.error, py1, py0));
        const glm::ivec2 size = c.measure(p.label, 10);
        const glm::dvec2 offsets[] = {{7, -size.y / 2.0},           {-7 - size.x, -size.y / 2.0},
                                      {-size.x / 2.0, -6 - size.y}, {-size.x / 2.0, 6},
                                      {7, -size.y - 3.0},           {7, 3.0},
                                      {-7 - size.x, -size.y - 3.0}, {-7 - size.x, 3.0},
                                      {7, -2 * size.y - 2.0},       {7, size.y + 2.0}};
        Box best{};
        int bestHits = 1 << 30;
        for (const glm::dvec2& o : offsets) {
            Box b{q.x + o.x, q.y + o.y, q.x + o.x + size.x, q.y + o.y + size.y};
            int hits = 0;
            for (const Box& u : used) hits += b.overlaps(u) ? 1 : 0;
            if (b.x0 < px0 || b.x1 > px1 || b.y0 < py0 || b.y1 > py1) hits += 2;
            if (hits < bestHits) {
                bestHits = hits;
                best = b;
            }
            if (hits == 0) break;
        }
        used.push_back(best);
        c.text({best.x0, best.y0}, p.label, 10, glm::mix(familyColor(p.family), black, 0.35f));
    }
}

}  // namespace

std::vector<std::size_t> ParetoPlot::front(const std::vector<PlotPoint>& points) {
    std::vector<std::size_t> order(points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return points[a].ms != points[b].ms ? points[a].ms < points[b].ms
                                            : points[a].error < points[b].error;
    });
    std::vector<std::size_t> out;
    double best = 1e300;
    for (std::size_t i : order) {
        if (points[i].error < best) {
            out.push_back(i);
            best = points[i].error;
        }
    }
    return out;
}

void ParetoPlot::write(const std::string& path, const std::string& caption) const {
    const int cols = std::max(1, std::min(columns_, int(panels_.size())));
    const int rows = int((panels_.size() + cols - 1) / cols);
    const int width = cols * kPanelW;
    // Legend entries and caption words wrap onto as many lines as the width needs.
    const Canvas probe(1, 1);
    std::vector<std::vector<std::string>> legendLines(1);
    double x = 12;
    for (const auto& [f, color] : families()) {
        const double w = 14 + probe.measure(f, 13).x + 18;
        if (x + w > width && !legendLines.back().empty()) {
            legendLines.emplace_back();
            x = 12;
        }
        legendLines.back().push_back(f);
        x += w;
    }
    std::vector<std::string> captionLines(1);
    std::size_t pos = 0;
    while (pos < caption.size()) {
        std::size_t next = caption.find(' ', pos);
        if (next == std::string::npos) next = caption.size();
        const std::string word = caption.substr(pos, next - pos);
        const std::string trial =
            captionLines.back().empty() ? word : captionLines.back() + " " + word;
        if (probe.measure(trial, 12).x > width - 16 && !captionLines.back().empty()) {
            captionLines.push_back(word);
        } else {
            captionLines.back() = trial;
        }
        pos = next + 1;
    }
    const int legendH = kLegendH / 2 * int(legendLines.size()) + kLegendH / 2;
    const int captionH = kCaptionH * int(captionLines.size());
    Canvas c(width, legendH + std::max(1, rows) * kPanelH + captionH);
    for (std::size_t line = 0; line < legendLines.size(); ++line) {
        const double y = kLegendH / 2.0 * (line + 1);
        x = 12;
        for (const std::string& f : legendLines[line]) {
            c.disc({x + 5, y}, 5.0, familyColor(f));
            x += 14 +
                 c.text({x + 14, y}, f, 13, glm::vec3(0.0f), Canvas::Align::Start,
                        Canvas::Align::Centre)
                     .x +
                 18;
        }
    }
    for (std::size_t i = 0; i < panels_.size(); ++i) {
        drawPanel(c, int(i % cols) * kPanelW, legendH + int(i / cols) * kPanelH, panels_[i], x_,
                  y_);
    }
    for (std::size_t line = 0; line < captionLines.size(); ++line) {
        c.text({8.0, double(c.height() - captionH + 6 + int(line) * kCaptionH)}, captionLines[line],
               12, glm::vec3(0.25f));
    }
    writePng(path, c.toRgba8());
}

}  // namespace diaphane::bench
