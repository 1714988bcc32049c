#include "bench/ReportWriter.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Error.h"

namespace diaphane::bench {
namespace {

// DEVELOPERS' numbers (docs/BENCHMARKS.md repeats them).
constexpr double kAccuracyFactor = 2.0;        // templates' RMSE at most phong's / 2
constexpr double kSsimGoal = 0.95;             // and SSIM at least this
constexpr double kMotionRatioGoal = 1.25;      // camera moves with scattering, x unlit
constexpr double kExposureFitLow = 0.9;        // brightness right without fitting: the
constexpr double kExposureFitHigh = 1.1;       // least-squares gain within these
constexpr double kRegenerationMsGoal = 1.0;    // 4 materials x 8 templates
constexpr double kPaperBytes = 7680.0;         // the paper's 4 x 8 templates
constexpr double kEqualErrorTolerance = 0.02;  // packed within 2 % of float's RMSE
constexpr double kPaperRatioLo = 2.1, kPaperRatioHi = 2.3;

std::string f(double v, int digits = 3) { return formatNumber(v, digits); }

const ResultRow* find(const BenchReport& r, const std::string& scene, const std::string& method,
                      const std::string& settings, const std::string& group) {
    for (const ResultRow& row : r.table.rows()) {
        if (row.scene == scene && row.method == method && row.settings == settings &&
            row.group == group) {
            return &row;
        }
    }
    return nullptr;
}

std::string ms(double v) { return std::isnan(v) ? "" : f(v, v >= 100 ? 4 : 3); }

std::vector<std::string> mainCells(const ResultRow& r) {
    return {r.group == "gpu" ? "gpu " + r.method : r.method,
            r.settings,
            ms(r.msMedian),
            f(r.ratioToUnlit),
            f(r.rmse),
            f(r.rmseNoiseCorrected),
            f(r.rmseFit),
            f(r.ssim),
            f(r.psnr),
            ReportWriter::bytesText(r.lightingBytes),
            f(r.ratioToVtkCpuShaded),
            f(r.ratioToVtkGpuShaded)};
}

}  // namespace

std::vector<GoalResult> ReportWriter::goals(const BenchReport& r) {
    std::vector<GoalResult> out;
    for (const SceneSummary& s : r.scenes) {
        const ResultRow* t = find(r, s.id, "templates", "default", "main");
        const ResultRow* p = find(r, s.id, "phong", "default", "main");
        GoalResult g;
        g.goal = "templates: RMSE <= phong / 2 and SSIM >= 0.95";
        g.scene = s.id;
        if (t && p) {
            g.measured = "phong/templates RMSE " + f(p->rmse / t->rmse) + "x (" + f(p->rmse) +
                         " / " + f(t->rmse) + "), SSIM " + f(t->ssim);
            g.met = t->rmse * kAccuracyFactor <= p->rmse && t->ssim >= kSsimGoal;
        } else {
            g.measurable = false;
        }
        out.push_back(g);
    }
    // The same goal for the light volume at its finest measured resolution, global shadowing on
    // (the default), which is what an interactive view shows.
    for (const SceneSummary& s : r.scenes) {
        const ResultRow* p = find(r, s.id, "phong", "default", "main");
        const ResultRow* c = nullptr;
        for (const char* res : {"quarter", "half", "full"}) {
            const ResultRow* x =
                find(r, s.id, "templates-cached", std::string("res=") + res + ";global-shadow=on",
                     "templates-cached");
            if (x) c = x;
        }
        if (!p || !c) continue;
        GoalResult g;
        g.goal = "templates-cached (finest, global shadow): RMSE <= phong / 2 and SSIM >= 0.95";
        g.scene = s.id;
        g.measured = c->settings + ": phong/cached RMSE " + f(p->rmse / c->rmse) + "x (" +
                     f(p->rmse) + " / " + f(c->rmse) + "), SSIM " + f(c->ssim);
        g.met = c->rmse * kAccuracyFactor <= p->rmse && c->ssim >= kSsimGoal;
        out.push_back(g);
    }
    // The solved fluence (issue 15): accurate without fitting, and cheap to move.
    for (const SceneSummary& s : r.scenes) {
        const ResultRow* fl = find(r, s.id, "fluence", "default", "main");
        const ResultRow* p = find(r, s.id, "phong", "default", "main");
        const ResultRow* sh = find(r, s.id, "shadow", "default", "main");
        if (!fl || !p) continue;
        GoalResult g;
        g.goal =
            "fluence: RMSE <= phong / 2, SSIM >= 0.95, exposure fit within 0.9-1.1, raw RMSE "
            "<= shadow's fitted RMSE";
        g.scene = s.id;
        g.measured = "phong/fluence RMSE " + f(p->rmse / fl->rmse) + "x (" + f(p->rmse) + " / " +
                     f(fl->rmse) + "), SSIM " + f(fl->ssim) + ", exposure fit " +
                     f(fl->exposureFit) +
                     (sh ? ", shadow fitted RMSE " + f(sh->rmseFit) : std::string());
        g.met = fl->rmse * kAccuracyFactor <= p->rmse && fl->ssim >= kSsimGoal &&
                fl->exposureFit >= kExposureFitLow && fl->exposureFit <= kExposureFitHigh &&
                (!sh || fl->rmse <= sh->rmseFit);
        out.push_back(g);
        GoalResult m;
        m.goal = "camera moves with scattering (fluence) <= 1.25x unlit";
        m.scene = s.id;
        m.measured = "fluence " + f(fl->ratioToUnlit) + "x";
        m.met = fl->ratioToUnlit <= kMotionRatioGoal;
        out.push_back(m);
    }
    for (const SceneSummary& s : r.scenes) {
        GoalResult g;
        g.goal = "camera moves with scattering (templates-cached) <= 1.25x unlit";
        g.scene = s.id;
        std::string text, meetsAt;
        bool any = false;
        for (const char* res : {"full", "half", "quarter"}) {
            for (const char* gs : {"on", "off"}) {
                const std::string settings = std::string("res=") + res + ";global-shadow=" + gs;
                const ResultRow* c =
                    find(r, s.id, "templates-cached", settings, "templates-cached");
                if (!c) continue;
                const std::string name = std::string(res) + (std::string(gs) == "on" ? " +gs" : "");
                text += (text.empty() ? "" : ", ") + name + " " + f(c->ratioToUnlit) + "x";
                if (c->ratioToUnlit <= kMotionRatioGoal && meetsAt.empty()) meetsAt = name;
                any = true;
            }
        }
        const ResultRow* t = find(r, s.id, "templates", "default", "main");
        if (t) text += "; per-sample templates " + f(t->ratioToUnlit) + "x";
        g.measured = text;
        // Judged on the finest light volume with global shadowing (the default); a coarser one
        // that meets it is named.
        const ResultRow* finest = nullptr;
        for (const char* res : {"quarter", "half", "full"}) {
            const ResultRow* x =
                find(r, s.id, "templates-cached", std::string("res=") + res + ";global-shadow=on",
                     "templates-cached");
            if (x) finest = x;
        }
        g.met = finest && finest->ratioToUnlit <= kMotionRatioGoal;
        if (!g.met && !meetsAt.empty()) g.verdict = "**missed** (met only at " + meetsAt + ")";
        g.measurable = any;
        out.push_back(g);
    }
    for (const SceneSummary& s : r.scenes) {
        const ResultRow* t = find(r, s.id, "templates", "default", "main");
        GoalResult g;
        g.goal = "templates no slower than VTK's shaded ray casters (same volume, image)";
        g.scene = s.id;
        if (t && !std::isnan(t->ratioToVtkCpuShaded)) {
            g.measured = "templates/vtk-cpu-shaded " + f(t->ratioToVtkCpuShaded) +
                         "x, templates/vtk-gpu-shaded " + f(t->ratioToVtkGpuShaded) + "x";
            const ResultRow* c =
                find(r, s.id, "templates-cached", "res=half;global-shadow=off", "templates-cached");
            if (c) {
                g.measured += "; cached (half) " + f(c->ratioToVtkCpuShaded) + "x / " +
                              f(c->ratioToVtkGpuShaded) + "x";
            }
            g.met = t->ratioToVtkCpuShaded <= 1.0 &&
                    (std::isnan(t->ratioToVtkGpuShaded) || t->ratioToVtkGpuShaded <= 1.0);
        } else {
            g.measurable = false;
            g.measured = "no VTK rows: " + r.vtkReason;
        }
        out.push_back(g);
    }
    for (const RegenerationSummary& s : r.regeneration) {
        GoalResult g;
        g.goal = "all templates of 4 materials x 8 regenerate in <= 1 ms";
        g.scene = s.scene;
        g.measured = std::to_string(s.materials) + " x " + std::to_string(s.templatesPerMaterial) +
                     ": " + f(s.msMedian) + " ms median of " + std::to_string(s.runs) + " (min " +
                     f(s.msMin) + ")";
        g.met =
            s.msMedian <= kRegenerationMsGoal && s.materials >= 4 && s.templatesPerMaterial >= 8;
        out.push_back(g);
        GoalResult b;
        b.goal = "lighting data within the paper's 7.68 KB at equal error";
        b.scene = s.scene;
        const ResultRow* packed = find(r, s.scene, "templates", "packed", "templates-sweep");
        const ResultRow* flt = find(r, s.scene, "templates", "default", "main");
        b.measured = std::to_string(s.packedBytes) + " B packed (" + std::to_string(s.floatBytes) +
                     " B float)";
        bool equal = false;
        if (packed && flt) {
            const double rel = std::abs(packed->rmse - flt->rmse) / flt->rmse;
            b.measured += "; RMSE packed " + f(packed->rmse, 4) + " vs float " + f(flt->rmse, 4) +
                          " (" + f(100.0 * rel, 2) + "% apart)";
            equal = rel <= kEqualErrorTolerance;
        }
        b.met = double(s.packedBytes) <= kPaperBytes && equal;
        out.push_back(b);
    }
    for (const SceneSummary& s : r.scenes) {
        const ResultRow* t = find(r, s.id, "templates", "default", "main");
        if (!t) continue;
        GoalResult g;
        g.goal = "compared with the paper: templates cost 2.1-2.3x plain ray casting";
        g.scene = s.id;
        g.measured = "templates/unlit " + f(t->ratioToUnlit) + "x (CPU)";
        const ResultRow* gt = find(r, s.id, "templates", "default", "gpu");
        if (gt) g.measured += ", " + f(gt->ratioToUnlit) + "x (GPU renderer on " + "llvmpipe)";
        g.met = t->ratioToUnlit <= kPaperRatioHi;
        g.verdict = t->ratioToUnlit < kPaperRatioLo    ? "cheaper than the paper's"
                    : t->ratioToUnlit <= kPaperRatioHi ? "within the paper's range"
                                                       : "dearer than the paper's";
        out.push_back(g);
    }
    return out;
}

std::string ReportWriter::markdownTable(const std::vector<std::string>& header,
                                        const std::vector<std::vector<std::string>>& rows) {
    std::ostringstream s;
    s << "|";
    for (const auto& h : header) s << " " << h << " |";
    s << "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) s << " --- |";
    s << "\n";
    for (const auto& r : rows) {
        s << "|";
        for (const auto& c : r) s << " " << (c.empty() ? "-" : c) << " |";
        s << "\n";
    }
    return s.str();
}

std::string ReportWriter::bytesText(double b) {
    if (std::isnan(b)) return "";
    if (b < 1024.0) return f(b, 4) + " B";
    if (b < 1024.0 * 1024.0) return f(b / 1024.0, 3) + " KiB";
    return f(b / (1024.0 * 1024.0), 3) + " MiB";
}

std::string ReportWriter::runHeader(const BenchReport& r) {
    std::ostringstream s;
    s << "- Command: `" << r.options.commandLine << "`\n";
    s << "- Started: " << r.startedUtc << "; wall time " << f(r.wallSeconds, 4) << " s\n";
    s << "- Machine: " << r.machine.cpuModel << ", " << r.machine.cores << " cores, "
      << f(r.machine.memoryGiB, 3) << " GiB, " << r.machine.os << "; " << r.machine.compiler
      << "\n";
    s << "- CPU renderers and VTK's CPU mapper: " << r.threads << " threads\n";
    s << "- Machine load (1-minute average): " << f(r.loadBefore) << " before, " << f(r.loadMax)
      << " highest between steps, " << f(r.loadAfter) << " after"
      << (r.loadMax > r.machine.cores + 0.5
              ? " -- above the core count: other work competed, absolute times are inflated; "
                "the ratios are measured interleaved and hold better"
              : "")
      << "\n";
    s << "- GPU rows: "
      << (r.gpuDescription.empty() ? "skipped (" + r.gpuReason + ")" : r.gpuDescription) << "\n";
    s << "- VTK rows: "
      << (r.vtkReason.empty() ? "VTK " + std::string("9 mappers, offscreen") +
                                    (r.vtkGpuDescription.empty() ? "" : "; " + r.vtkGpuDescription)
                              : "skipped (" + r.vtkReason + ")")
      << "\n";
    return s.str();
}

void ReportWriter::write(const std::string& path, const BenchReport& r) {
    std::ostringstream s;
    s << "# Diaphane benchmark (`--" << r.plan.modeName << "`)\n\n";
    s << runHeader(r);
    s << "- Plan: images " << r.plan.imageSize << "x" << r.plan.imageSize << ", phantoms "
      << r.plan.phantomSize << " voxels along the largest axis, " << r.plan.frames
      << " timed frames per row after one warm-up (a camera orbit of +-1..3 degrees), ambient "
         "0, one directional light\n";
    s << "- Times are medians. `x unlit` is the median ratio over frames interleaved with "
         "unlit's on the same device; `x vtk-*` divides two such ratios (both against the same "
         "unlit frames), or the GPU times directly.\n\n";

    s << "## Goals\n\n";
    std::vector<std::vector<std::string>> grows;
    for (const GoalResult& g : goals(r)) {
        grows.push_back({g.goal, g.scene, g.measured,
                         !g.verdict.empty() ? g.verdict
                         : !g.measurable    ? "not measured"
                         : g.met            ? "met"
                                            : "**missed**"});
    }
    s << ReportWriter::markdownTable({"goal", "scene", "measured", "verdict"}, grows) << "\n";

    s << "## References\n\n";
    s << "Path-traced (delta tracking, next-event estimation, full multiple scattering), traced "
         "as two independent halves. `noise` is the RMS of the per-pixel standard error of the "
         "mean (what a perfect image's RMSE against the reference would be); `halves` is the "
         "halves' RMS difference, which should be 2x noise; `min RMSE / noise` is the smallest "
         "RMSE among our CPU rows divided by the noise.\n\n";
    std::vector<std::vector<std::string>> rrows;
    for (const SceneSummary& sc : r.scenes) {
        double minRmse = 1e300;
        for (const ResultRow& row : r.table.rows()) {
            if (row.scene == sc.id && row.device == "cpu" && !std::isnan(row.rmse) &&
                row.method != "pathtrace") {
                minRmse = std::min(minRmse, row.rmse);
            }
        }
        rrows.push_back(
            {sc.id, sc.volume, std::to_string(sc.referenceSpp), f(sc.referenceRmsNoise),
             f(sc.referenceMeanNoise), f(sc.referenceHalvesRmse), f(sc.referenceHalvesSsim, 4),
             f(minRmse / sc.referenceRmsNoise),
             f(sc.referenceMs / 1000.0, 3) + " s" + (sc.referenceFromCache ? " (cached)" : "")});
    }
    s << ReportWriter::markdownTable(
             {"scene", "volume", "spp", "noise (RMS se)", "mean se", "halves RMSE", "halves SSIM",
              "min RMSE / noise", "traced in"},
             rrows)
      << "\n";

    const std::vector<std::string> mainHeader = {
        "method",           "settings",        "ms",   "x unlit", "RMSE",
        "RMSE - noise",     "RMSE fit",        "SSIM", "PSNR",    "lighting data",
        "x vtk-cpu-shaded", "x vtk-gpu-shaded"};
    for (const SceneSummary& sc : r.scenes) {
        s << "## " << sc.id << "\n\n"
          << sc.description << ". Reference and methods: `" << sc.sheetImage
          << "`; CPU ray caster setup (templates included) " << ms(sc.casterSetupMs) << " ms.\n\n";
        std::vector<std::vector<std::string>> rows;
        for (const ResultRow& row : r.table.rows()) {
            if (row.scene != sc.id) continue;
            if (row.group == "main" || row.group == "equal-time" || row.group == "gpu" ||
                row.group == "peer") {
                rows.push_back(mainCells(row));
            }
        }
        s << ReportWriter::markdownTable(mainHeader, rows) << "\n";
        std::vector<std::vector<std::string>> sweep;
        for (const ResultRow& row : r.table.rows()) {
            if (row.scene != sc.id) continue;
            if (row.group == "templates-sweep" ||
                (row.group == "main" && row.method == "templates")) {
                sweep.push_back({row.settings, ms(row.msMedian), f(row.ratioToUnlit), f(row.rmse),
                                 f(row.ssim), f(row.photonsPerSample),
                                 ReportWriter::bytesText(row.lightingBytes), ms(row.msBuild)});
            }
        }
        if (sweep.size() > 1) {
            s << "Templates, one factor at a time (default: 8 templates per material, 4 initial "
                 "lights, threshold 0.01, early photon termination at 0.02, float photons, "
                 "multiple-scattering gain on):\n\n"
              << ReportWriter::markdownTable(
                     {"settings", "ms", "x unlit", "RMSE", "SSIM", "photons / sample",
                      "template bytes", "generation ms"},
                     sweep)
              << "\n";
        }
        std::vector<std::vector<std::string>> cached;
        for (const ResultRow& row : r.table.rows()) {
            if (row.scene != sc.id || row.group != "templates-cached") continue;
            const ResultRow* unlitRow = find(r, sc.id, "unlit", "default", "main");
            const double lookupOnly =
                unlitRow ? (row.msMedian - row.msCheck) / unlitRow->msMedian : kNotApplicable;
            cached.push_back({row.settings, ms(row.msBuild), ms(row.msEdit),
                              f(100.0 * row.editCellsFraction) + "%", ms(row.msMedian),
                              f(row.ratioToUnlit), ms(row.msCheck), f(lookupOnly), f(row.rmse),
                              f(row.ssim), f(row.rmseVsTemplates), f(row.ssimVsTemplates),
                              ReportWriter::bytesText(row.lightingBytes),
                              f(row.ratioToVtkCpuShaded)});
        }
        if (!cached.empty()) {
            s << "templates-cached (build: light volume from scratch; edit: "
                 "the `"
              << "skin"
              << "` opacity x0.8, classification + templates + the cells it "
                 "reaches; `cells` relative to a full build; frame times during a camera orbit, "
                 "which recomputed "
              << sc.cellsRecomputedByCameraMoves << " cells):\n\n"
              << ReportWriter::markdownTable(
                     {"settings", "build ms", "edit ms", "cells", "frame ms", "x unlit",
                      "of which check ms", "x unlit without check", "RMSE", "SSIM",
                      "RMSE vs templates", "SSIM vs templates", "light volume", "x vtk-cpu-shaded"},
                     cached)
              << "\n";
        }
    }

    s << "## Template regeneration and the paper's figures\n\n";
    std::vector<std::vector<std::string>> reg;
    for (const RegenerationSummary& g : r.regeneration) {
        reg.push_back(
            {g.scene, std::to_string(g.materials) + " x " + std::to_string(g.templatesPerMaterial),
             f(g.msMedian), f(g.msMin), f(g.msMax), std::to_string(g.runs), f(g.editMsMedian),
             std::to_string(g.photonsMin) + " / " + f(g.photonsMean, 3) + " / " +
                 std::to_string(g.photonsMax),
             std::to_string(g.packedBytes), std::to_string(g.floatBytes)});
    }
    s << ReportWriter::markdownTable(
             {"scene", "materials x templates", "regenerate ms (median)", "min", "max", "runs",
              "setClassification ms", "photons min / mean / max", "bytes packed", "bytes float"},
             reg)
      << "\n";
    const PaperComparison& p = r.paper;
    s << ReportWriter::markdownTable(
             {"opacity 0.5, threshold 0.01", "Diaphane", "paper"},
             {{"photons per template (4 initial lights)", std::to_string(p.photonsFourLights),
               "56 to 63"},
              {"photons per template (1 initial light)", std::to_string(p.photonsOneLight), ""},
              {"largest photon's share, 1 vs 4 lights",
               f(p.shareOneLight) + " vs " + f(p.shareFourLights), "0.728 vs 0.181"},
              {"bytes per template (32-bit photons)", std::to_string(p.bytesPerTemplate), "~240"},
              {"4 materials x 8 templates", std::to_string(p.bytesFourByEight), "7680"}})
      << "\n";

    s << "## Scaling\n\nHead phantom, unlit vs per-sample templates vs templates-cached ("
      << (r.plan.scalingCachedDownsample == 1   ? "full"
          : r.plan.scalingCachedDownsample == 2 ? "half"
                                                : "quarter")
      << " resolution, global shadowing off; its build time is paid once per light or material "
         "edit).\n\n";
    for (const char* group : {"scaling-volume", "scaling-image"}) {
        std::vector<std::vector<std::string>> rows;
        for (const ResultRow& row : r.table.rows()) {
            if (row.group != group) continue;
            rows.push_back({row.volume,
                            std::to_string(row.width) + "x" + std::to_string(row.height),
                            row.method, ms(row.msMedian), f(row.ratioToUnlit), ms(row.msBuild),
                            ReportWriter::bytesText(row.lightingBytes)});
        }
        if (rows.empty()) continue;
        s << (std::string(group) == "scaling-volume" ? "Against volume size:\n\n"
                                                     : "Against image size:\n\n")
          << ReportWriter::markdownTable(
                 {"volume", "image", "method", "ms", "x unlit", "build ms", "lighting data"}, rows)
          << "\n";
    }

    if (!r.notes.empty()) {
        s << "## Notes\n\n";
        for (const std::string& n : r.notes) s << "- " << n << "\n";
        s << "\n";
    }
    s << "Files: `results.csv` (every row, every column), `pareto.png`, `images/<scene>/*.png` "
         "(tone mapping: exposure 1, the clip curve, sRGB, black background, the same for every "
         "method).\n";

    std::ofstream out(path);
    if (!out) throw Error(path, "cannot write the report");
    out << s.str();
    if (!out) throw Error(path, "writing the report failed");
}

}  // namespace diaphane::bench
