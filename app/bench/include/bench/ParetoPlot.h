#pragma once
// pareto.png: error against time on log axes, one panel per scene, one labelled point per
// method and setting, the Pareto front (no point both faster and more accurate) joined. The real
// plan's plots use the same writer: growth panels (series: a method's points joined in x order,
// labelled once) and panels with their own axis titles, in as many columns as asked.

#include <string>
#include <vector>

namespace diaphane::bench {

struct PlotPoint {
    double ms = 0.0;
    double error = 0.0;
    std::string label;
    std::string family;  ///< picks the colour: unlit, phong, shadow, templates, ...
};

struct PlotPanel {
    std::string title;
    std::vector<PlotPoint> points;
    /// Axis titles of this panel; empty: the plot's.
    std::string xTitle, yTitle;
    /// Join the Pareto front (error against cost); else, with series, join each label's points.
    bool front = true;
    bool series = false;
};

class ParetoPlot {
public:
    ParetoPlot(std::string xTitle, std::string yTitle, int columns = 2)
        : x_(std::move(xTitle)), y_(std::move(yTitle)), columns_(columns) {}
    void add(PlotPanel panel) { panels_.push_back(std::move(panel)); }
    bool empty() const { return panels_.empty(); }
    /// Writes the PNG; throws diaphane::Error naming the file on failure.
    void write(const std::string& path, const std::string& caption) const;

    /// Indices of points on the Pareto front, fastest first.
    static std::vector<std::size_t> front(const std::vector<PlotPoint>& points);

private:
    std::string x_;
    std::string y_;
    int columns_ = 2;
    std::vector<PlotPanel> panels_;
};

}  // namespace diaphane::bench
