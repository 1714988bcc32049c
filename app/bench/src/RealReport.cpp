#include "bench/RealReport.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/Error.h"

namespace diaphane::bench {
namespace {

constexpr double kLoadGoal = 0.8;  // our load throughput at least this x DCMTK's decode

std::string f(double v, int digits = 3) { return formatNumber(v, digits); }
std::string ms(double v) {
    if (std::isnan(v)) return "";
    return v >= 1000.0 ? std::to_string(std::lround(v)) : f(v, v >= 100 ? 4 : 3);
}
std::string mib(double b) { return std::isnan(b) ? "" : f(b / 1048576.0, 4); }

const ResultRow* find(const BenchReport& r, const std::string& scene, const std::string& method,
                      int size) {
    for (const ResultRow& row : r.table.rows()) {
        if (row.scene == scene && row.method == method && row.width == size &&
            (row.group == "real" || row.group == "peer")) {
            return &row;
        }
    }
    return nullptr;
}

std::set<int> sizesOf(const BenchReport& r) {
    std::set<int> sizes;
    for (const ResultRow& row : r.table.rows()) {
        if (row.group == "real" || row.group == "peer") sizes.insert(row.width);
    }
    return sizes;
}

}  // namespace

std::vector<GoalResult> RealReport::goals(const BenchReport& r) {
    std::vector<GoalResult> out;
    for (const RealSceneSummary& s : r.real) {
        if (s.loadMs <= 0.0) continue;
        GoalResult g;
        g.goal = "load throughput >= 80% of DCMTK's decode of the same files";
        g.scene = s.id;
        if (s.dcmtkRan) {
            const double ratio = s.dcmtkMs / s.loadMs;
            g.measured = "ours " + ms(s.loadMs) + " ms, DCMTK " + ms(s.dcmtkMs) +
                         " ms: " + f(100.0 * ratio, 3) + "%";
            g.met = ratio >= kLoadGoal;
            // DCMTK read other files (an uncompressed copy): a floor, not the same work.
            if (!s.dcmtkNote.empty()) {
                g.measurable = false;
                g.measured += " (" + s.dcmtkNote + ")";
            }
        } else {
            g.measurable = false;
            g.measured = s.dcmtkNote;
        }
        out.push_back(g);
    }
    for (int size : sizesOf(r)) {
        for (const RealSceneSummary& s : r.real) {
            for (const auto& [ours, peer] :
                 {std::pair<std::string, std::string>{"unlit", "vtk-cpu"},
                  {"phong", "vtk-cpu-shaded"}}) {
                const ResultRow* o = find(r, s.id, ours, size);
                if (!o) continue;
                GoalResult g;
                g.goal = ours + " camera-move frame <= " + peer + " (" + std::to_string(size) +
                         "x" + std::to_string(size) + ")";
                g.scene = s.id;
                const ResultRow* p = find(r, s.id, peer, size);
                if (p && !std::isnan(p->ratioToUnlit)) {
                    const double ratio = o->ratioToUnlit / p->ratioToUnlit;
                    g.measured = ours + " " + ms(o->msMedian) + " ms, " + peer + " " +
                                 ms(p->msMedian) + " ms: ratio " + f(ratio) +
                                 " (median of per-frame ratios, interleaved)";
                    g.met = ratio <= 1.0;
                } else {
                    g.measurable = false;
                    g.measured = "no " + peer + " row" +
                                 (r.vtkReason.empty() ? std::string() : ": " + r.vtkReason);
                }
                out.push_back(g);
            }
        }
    }
    return out;
}

void RealReport::write(const std::string& path, const BenchReport& r,
                       const std::vector<std::string>& plots) {
    std::ostringstream s;
    const BenchPlan& p = r.plan;
    s << "# Diaphane benchmark (`--real`): real-size scenes\n\n";
    s << ReportWriter::runHeader(r);
    std::string sizes, methods;
    for (int n : p.realImageSizes) sizes += (sizes.empty() ? "" : ", ") + std::to_string(n);
    for (const std::string& m : p.realMethods) methods += (methods.empty() ? "" : ", ") + m;
    s << "- Plan: images " << sizes << " pixels square; methods " << methods << "; " << p.frames
      << " camera-move frames per row (an orbit of +-1..5 degrees), each interleaved "
      << "with an unlit frame of the same camera\n\n";

    s << "## How it was measured\n\n";
    s << "- Scenes as a user loads them (io::loadVolume), classified by the preset io::buildScene "
         "picks (the same classification for every method and handed to VTK as its transfer "
         "functions), ambient 0."
      << (p.realResample > 0 ? " Each also resampled to " + std::to_string(p.realResample) +
                                   "^3 (trilinear, "
                                   "cell-centred, same physical box; `resampledTo`)."
                             : "")
      << "\n";
    s << "- First frame: from the loaded volume, a fresh PreparedScene's prepare() (sampler, "
         "classification, templates, light volume or fluence as the method needs) and the frame; "
         "`ms_build` is the prepare() alone. VTK: the mapper set up with the volume and its first "
         "render.\n";
    s << "- Camera move: median of the orbit's frames, each through prepare() (a no-op) and "
         "render(), as the app renders; `x unlit` is the median of per-frame ratios to the "
         "interleaved unlit frames; ratios to VTK are ours/unlit over theirs/unlit.\n";
    s << "- Light change: the first light turned 30 degrees about the camera's up axis, then "
         "prepare() and the full-quality frame (no coarse-first preview). Material edit: the "
         "edited material's opacity x 0.8, the same. VTK: its lights replaced / its transfer "
         "functions rebuilt, then a frame.\n";
    s << "- Memory: "
      << (r.peakResetWorks
              ? "peak resident set (VmHWM) per method, measured in this process: freed heap "
                "returned (malloc_trim) and the peak reset (/proc/self/clear_refs) before each "
                "method; `peak RSS +` is that peak over the resident set before the method (the "
                "loaded volume and the unlit baseline are in the base). "
              : "the kernel refused to reset the peak (/proc/self/clear_refs), so the peak "
                "resident set is the process's since the start, not per method. ")
      << "`derived` is every buffer of the method's PreparedScene (PreparedScene::derivedBytes; "
         "the float sampler is in every method's), `own` the method's lighting data (templates, "
         "majorants, light volumes, fluence); VTK: its copy of the volume (its mapper's tables "
         "show only in the RSS).\n";
    s << "- Warm-up: one untimed build and frame of the first method on each scene before the "
         "first timed build.\n";
    s << "- Errors: the path-traced reference is traced once per scene at " << p.realReferenceSize
      << "x" << p.realReferenceSize << " (up to " << p.referenceMaxSpp << " spp, RMS noise goal "
      << f(p.referenceTargetNoise) << ") and cached; every image is box-filtered to that size "
      << "before the comparison. A box filter cannot raise an RMS difference, so these errors are "
         "a lower bound of the full-resolution error against a full-resolution reference: they "
         "measure the lighting (shadows, scattering, tone) and are blind to detail finer than "
         "(image size / reference size) pixels (sampling noise, aliasing, sharp edges).\n";
    s << "- VTK's GPU mapper runs on this machine's OpenGL"
      << (r.vtkGpuDescription.empty() ? std::string() : " (" + r.vtkGpuDescription + ")")
      << (r.vtkGpuDescription.find("llvmpipe") != std::string::npos
              ? ": Mesa llvmpipe, software rendering on the same cores, not a GPU"
              : "")
      << ".\n\n";

    s << "## Load\n\n";
    std::vector<std::vector<std::string>> load;
    for (const RealSceneSummary& x : r.real) {
        if (x.loadMs <= 0.0) continue;
        const double mb = x.sourceBytes / 1e6;
        load.push_back({x.id, x.format, std::to_string(x.files), f(mb, 4),
                        ms(x.loadMs) + " (min " + ms(x.loadMsMin) + ", " +
                            std::to_string(x.loadRuns) + " runs)",
                        f(mb / (x.loadMs / 1000.0), 4), x.dcmtkRan ? ms(x.dcmtkMs) : "",
                        x.dcmtkRan ? f(mb / (x.dcmtkMs / 1000.0), 4) : "",
                        x.dcmtkRan ? f(100.0 * x.dcmtkMs / x.loadMs, 3) + "%" : "", x.dcmtkNote});
    }
    s << ReportWriter::markdownTable(
             {"scene", "format", "files", "MB", "ours ms (median)", "ours MB/s", "DCMTK decode ms",
              "DCMTK MB/s", "ours / DCMTK throughput", "note"},
             load)
      << "\nOurs: io::loadVolume (parse, decode, sort, assemble the volume), median of the runs "
         "after the first; DCMTK: DcmFileFormat::loadFile and getUncompressedFrame per file on the "
         "same threads into one buffer for the series (nothing sorted, placed or rescaled), "
         "alternated with ours (DcmtkDecode.h). Goal: ours >= 80%.\n\n";

    s << "## Scenes\n\n";
    std::vector<std::vector<std::string>> scenes;
    for (const RealSceneSummary& x : r.real) {
        scenes.push_back({x.id, x.description, x.volume, f(x.voxels / 1e6, 4),
                          x.resampleMs > 0.0 ? ms(x.resampleMs) : "",
                          std::to_string(x.referenceSpp), f(x.referenceRmsNoise),
                          x.referenceFromCache ? "cached" : ms(x.referenceMs)});
    }
    s << ReportWriter::markdownTable({"scene", "what", "voxels", "Mvoxels", "resample ms",
                                      "reference spp", "reference noise", "reference ms"},
                                     scenes)
      << "\n";

    for (int size : sizesOf(r)) {
        for (const RealSceneSummary& x : r.real) {
            std::vector<std::vector<std::string>> rows;
            for (const ResultRow& row : r.table.rows()) {
                if (row.scene != x.id || row.width != size) continue;
                if (row.group != "real" && row.group != "peer") continue;
                rows.push_back({row.method, ms(row.msFirstFrame), ms(row.msBuild), ms(row.msMedian),
                                f(row.ratioToUnlit), ms(row.msLightFrame), ms(row.msEditFrame),
                                mib(row.rssDeltaBytes), mib(row.derivedBytes),
                                mib(row.lightingBytes), f(row.rmse), f(row.ssim),
                                f(row.ratioToVtkCpu), f(row.ratioToVtkCpuShaded),
                                f(row.ratioToVtkGpu), f(row.ratioToVtkGpuShaded)});
            }
            if (rows.empty()) continue;
            s << "### " << x.id << " at " << size << "x" << size << "\n\n";
            s << ReportWriter::markdownTable(
                     {"method", "first frame ms", "build ms", "camera move ms", "x unlit",
                      "light -> frame ms", "edit -> frame ms", "peak RSS + MiB", "derived MiB",
                      "own MiB", "RMSE", "SSIM", "x vtk-cpu", "x vtk-cpu-shaded", "x vtk-gpu",
                      "x vtk-gpu-shaded"},
                     rows)
              << "\n";
        }
    }

    s << "## Goals\n\n";
    std::vector<std::vector<std::string>> grows;
    for (const GoalResult& g : goals(r)) {
        grows.push_back({g.goal, g.scene, g.measured,
                         !g.measurable ? "n/a"
                         : g.met       ? "met"
                                       : "**missed**"});
    }
    s << ReportWriter::markdownTable({"goal", "scene", "measured", "verdict"}, grows) << "\n";
    double worst = 0.0;
    std::string worstText;
    for (const ResultRow& row : r.table.rows()) {
        if (row.group == "real" && row.msMedian > worst) {
            worst = row.msMedian;
            worstText = row.method + " on " + row.scene + " at " + std::to_string(row.width) + "x" +
                        std::to_string(row.height);
        }
    }
    if (worst > 0.0) {
        s << "Worst camera-move frame of ours: " << ms(worst) << " ms (" << worstText << ").\n\n";
    }

    if (!plots.empty()) {
        s << "## Plots\n\n";
        for (const std::string& name : plots) s << "![" << name << "](" << name << ")\n\n";
    }
    if (!r.notes.empty()) {
        s << "## Notes\n\n";
        for (const std::string& n : r.notes) s << "- " << n << "\n";
    }
    std::ofstream out(path);
    if (!out) throw Error(path, "cannot write the report");
    out << s.str();
    if (!out) throw Error(path, "writing the report failed");
}

}  // namespace diaphane::bench
