#include "bench/RealPlots.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "bench/ParetoPlot.h"

namespace diaphane::bench {
namespace {

bool realRow(const ResultRow& r) { return r.group == "real" || r.group == "peer"; }

std::string familyOf(const ResultRow& r) { return r.group == "peer" ? "vtk" : r.method; }

std::string caption(const BenchReport& r) {
    return "diaphane-cli bench --real, " + r.startedUtc + ", " + r.machine.cpuModel + " (" +
           std::to_string(r.machine.cores) + " cores, " + std::to_string(r.threads) +
           " threads), load " + formatNumber(r.loadBefore, 3) + "-" + formatNumber(r.loadMax, 3) +
           "; VTK's GPU mapper on " +
           (r.vtkGpuDescription.empty() ? std::string("(none)") : r.vtkGpuDescription);
}

}  // namespace

std::vector<std::string> RealPlots::write(const std::filesystem::path& folder,
                                          const BenchReport& report) {
    std::vector<std::string> files;
    std::set<int> sizes;
    for (const ResultRow& r : report.table.rows()) {
        if (realRow(r)) sizes.insert(r.width);
    }
    for (int size : sizes) {
        const std::string px = std::to_string(size) + "x" + std::to_string(size);
        ParetoPlot growth("voxels (log)", "ms (log)");
        PlotPanel frame, build;
        frame.title = "camera-move frame, median (" + px + ")";
        frame.yTitle = "ms per frame (log)";
        build.title = "build: prepare() from the loaded volume; VTK: set-up + first frame";
        build.yTitle = "ms (log)";
        for (PlotPanel* p : {&frame, &build}) {
            p->front = false;
            p->series = true;
        }
        for (const ResultRow& r : report.table.rows()) {
            if (!realRow(r) || r.width != size || std::isnan(r.voxels)) continue;
            frame.points.push_back({r.voxels, r.msMedian, r.method, familyOf(r)});
            const double b = r.group == "peer" ? r.msFirstFrame : r.msBuild;
            build.points.push_back({r.voxels, b, r.method, familyOf(r)});
        }
        growth.add(std::move(frame));
        growth.add(std::move(build));
        const std::string g = "growth-" + std::to_string(size) + ".png";
        growth.write((folder / g).string(), caption(report));
        files.push_back(g);

        ParetoPlot error("ms (log)", "RMSE vs reference (linear RGB, log)", 3);
        for (const RealSceneSummary& s : report.real) {
            PlotPanel move, light, edit;
            const std::string ref = ", reference " + std::to_string(s.referenceSize) + "^2";
            move.title = s.id + ": camera move (" + px + ref + ")";
            move.xTitle = "ms per camera-move frame, median (log)";
            light.title = s.id + ": light change to full quality";
            light.xTitle = "ms, light change to full-quality frame (log)";
            edit.title = s.id + ": material edit to full quality";
            edit.xTitle = "ms, opacity edit to full-quality frame (log)";
            for (const ResultRow& r : report.table.rows()) {
                if (!realRow(r) || r.width != size || r.scene != s.id) continue;
                move.points.push_back({r.msMedian, r.rmse, r.method, familyOf(r)});
                light.points.push_back({r.msLightFrame, r.rmse, r.method, familyOf(r)});
                edit.points.push_back({r.msEditFrame, r.rmse, r.method, familyOf(r)});
            }
            if (move.points.empty()) continue;
            error.add(std::move(move));
            error.add(std::move(light));
            error.add(std::move(edit));
        }
        if (error.empty()) continue;
        const std::string e = "error-vs-time-" + std::to_string(size) + ".png";
        error.write((folder / e).string(), caption(report));
        files.push_back(e);
    }
    return files;
}

}  // namespace diaphane::bench
