// diaphane-cli bench: a tiny run writes every file with the promised columns and sane values,
// and the benchmark's own pieces (Pareto front, paired timing, CSV, reference keys) behave.
// No timing is asserted: speed is measured by the benchmark, never by tests.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "bench/BenchScenes.h"
#include "bench/FrameTiming.h"
#include "bench/ParetoPlot.h"
#include "bench/ReferenceCache.h"
#include "bench/ReportWriter.h"
#include "bench/ResultTable.h"
#include "core/Image.h"
#include "support/TestSupport.h"

namespace {

namespace fs = std::filesystem;
using namespace diaphane;

using Result = diaphane::test::CommandResult;  // output: stdout and stderr

Result run(const std::string& args) {
    return diaphane::test::runCommand(std::string(DIAPHANE_CLI) + " " + args + " 2>&1");
}

// Splits one CSV line (fields may be quoted, with "" for a quote).
std::vector<std::string> csvFields(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                out.back() += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                out.back() += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out.emplace_back();
        } else {
            out.back() += c;
        }
    }
    return out;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// One bench run into a fresh folder, removed afterwards; ctest runs each test in its own
// process, so the checks of one run share one test instead of running it several times.
class BenchRunInTempDir {
public:
    /// args: the command line without --out (added, naming the folder).
    explicit BenchRunInTempDir(const std::string& args)
        : dir_(test::makeTempDir("diaphane-bench")) {
        result_ = run(args + " --out " + dir_);
    }
    ~BenchRunInTempDir() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    const std::string& dir() const { return dir_; }
    const Result& result() const { return result_; }

private:
    std::string dir_;
    Result result_;
};

// The tiny run: seconds, not minutes.
using TinyRun = BenchRunInTempDir;

void expectEveryFile(const TinyRun& t) {
    const fs::path d(t.dir());
    for (const char* f : {"results.csv", "results.md", "pareto.png", "images/head/reference.png",
                          "images/head/templates.png", "images/head/sheet.png"}) {
        EXPECT_TRUE(fs::is_regular_file(d / f)) << f;
        if (fs::is_regular_file(d / f)) {
            EXPECT_GT(fs::file_size(d / f), 0u) << f;
        }
    }
    const Rgba8Image plot = readPng((d / "pareto.png").string());
    EXPECT_GT(plot.width, 100);
    EXPECT_GT(plot.height, 100);
}

void expectColumnsAndSaneValues(const TinyRun& t) {
    std::ifstream in(fs::path(t.dir()) / "results.csv");
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    const std::vector<std::string> header = csvFields(line);
    std::map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
    for (const char* c : {"scene", "method", "settings", "width", "height", "ms_median", "rmse",
                          "rmse_fit", "psnr", "ssim", "lighting_bytes", "device", "ms_build",
                          "relmse", "ssim_fit", "ratio_to_unlit", "ratio_to_vtk_cpu_shaded"}) {
        ASSERT_TRUE(col.count(c)) << "missing column " << c;
    }
    std::set<std::string> methods;
    int rows = 0;
    while (std::getline(in, line)) {
        const std::vector<std::string> f = csvFields(line);
        ASSERT_EQ(f.size(), header.size()) << line;
        ++rows;
        methods.insert(f[col["method"]]);
        EXPECT_GT(std::stoi(f[col["width"]]), 0) << line;
        EXPECT_GT(std::stoi(f[col["height"]]), 0) << line;
        const double ms = std::stod(f[col["ms_median"]]);
        EXPECT_TRUE(std::isfinite(ms) && ms > 0.0) << line;
        // Error columns are empty where there is no reference (scaling rows); else finite.
        for (const char* c : {"rmse", "rmse_fit", "relmse"}) {
            const std::string& v = f[col[c]];
            if (v.empty()) continue;
            const double x = std::stod(v);
            EXPECT_TRUE(std::isfinite(x) && x >= 0.0) << c << " in " << line;
        }
        if (!f[col["ssim"]].empty()) {
            const double s = std::stod(f[col["ssim"]]);
            EXPECT_TRUE(s >= -1.0 && s <= 1.0) << line;
        }
        if (!f[col["lighting_bytes"]].empty()) {
            EXPECT_GE(std::stod(f[col["lighting_bytes"]]), 0.0) << line;
        }
        if (!f[col["ratio_to_unlit"]].empty()) {
            const double r = std::stod(f[col["ratio_to_unlit"]]);
            EXPECT_TRUE(std::isfinite(r) && r > 0.0) << line;
        }
    }
    EXPECT_GT(rows, 10);
    for (const char* m :
         {"unlit", "phong", "shadow", "templates", "templates-cached", "pathtrace"}) {
        EXPECT_TRUE(methods.count(m)) << "no row for " << m;
    }
}

void expectReport(const TinyRun& t) {
    const std::string md = readFile(fs::path(t.dir()) / "results.md");
    EXPECT_NE(md.find("## Goals"), std::string::npos);
    EXPECT_NE(md.find("## References"), std::string::npos);
    EXPECT_NE(md.find("Machine:"), std::string::npos);
    EXPECT_NE(md.find("Command: `diaphane-cli bench --tiny"), std::string::npos);
    // VTK rows either ran or say why not; they are never made up.
    const bool vtkRan =
        readFile(fs::path(t.dir()) / "results.csv").find(",vtk-cpu,") != std::string::npos;
    if (!vtkRan) {
        EXPECT_NE(md.find("VTK rows: skipped ("), std::string::npos) << md;
    }
}

TEST(BenchRun, TinyRunWritesEveryFileWithThePromisedColumnsAndAReport) {
    const TinyRun t("bench --tiny --no-data");
    ASSERT_EQ(t.result().exitCode, 0) << t.result().output;
    {
        SCOPED_TRACE("files");
        expectEveryFile(t);
    }
    {
        SCOPED_TRACE("results.csv");
        expectColumnsAndSaneValues(t);
    }
    {
        SCOPED_TRACE("results.md");
        expectReport(t);
    }
}

// The real plan on the LIDC chest as loaded and resampled down to 32^3, two methods at 64x64:
// every column, sane values, ratio columns that follow from the times, the report and plots.
std::string realPlanArgs(const std::string& data) {
    return "bench --real --data " + data +
           " --scenes lidc-chest,lidc-chest@32 --resample 32 --sizes 64 --methods unlit,phong "
           "--reference-size 32 --max-spp 16 --frames 5 --threads 2";
}

using CsvRow = std::map<std::string, std::string>;

std::vector<CsvRow> readCsv(const fs::path& path, std::vector<std::string>& header) {
    std::ifstream in(path);
    std::string line;
    std::vector<CsvRow> rows;
    if (!std::getline(in, line)) return rows;
    header = csvFields(line);
    while (std::getline(in, line)) {
        const std::vector<std::string> f = csvFields(line);
        EXPECT_EQ(f.size(), header.size()) << line;
        CsvRow row;
        for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
        rows.push_back(row);
    }
    return rows;
}

double number(const CsvRow& row, const std::string& column) {
    const auto it = row.find(column);
    return it == row.end() || it->second.empty() ? std::nan("") : std::stod(it->second);
}

TEST(BenchReal, RealPlanWritesEveryCostWithConsistentRatios) {
    const auto data = test::testDataRoot();
    if (!data || !fs::exists(fs::path(*data) / "lidc_idri_0314_ct_subset")) {
        GTEST_SKIP() << "no LIDC series under " << (data ? *data : "../shared/data");
    }
    const BenchRunInTempDir t(realPlanArgs(*data));
    ASSERT_EQ(t.result().exitCode, 0) << t.result().output;
    std::vector<std::string> header;
    const std::vector<CsvRow> rows = readCsv(fs::path(t.dir()) / "results.csv", header);
    for (const char* c : {"scene",
                          "group",
                          "method",
                          "width",
                          "height",
                          "volume",
                          "voxels",
                          "reference_size",
                          "ms_load",
                          "ms_dcmtk_decode",
                          "ms_first_frame",
                          "ms_build",
                          "ms_median",
                          "ms_min",
                          "ms_max",
                          "ms_light_frame",
                          "ms_edit_frame",
                          "peak_rss_bytes",
                          "rss_delta_bytes",
                          "derived_bytes",
                          "lighting_bytes",
                          "rmse",
                          "ssim",
                          "ratio_to_unlit",
                          "unlit_ms_median",
                          "unlit_ms_min",
                          "unlit_ms_max",
                          "ratio_to_vtk_cpu",
                          "ratio_to_vtk_cpu_shaded",
                          "ratio_to_vtk_gpu",
                          "ratio_to_vtk_gpu_shaded"}) {
        EXPECT_NE(std::find(header.begin(), header.end(), c), header.end()) << "missing " << c;
    }
    std::set<std::string> seen;
    std::map<std::string, double> peerRatio;  // "scene/method" -> ratio_to_unlit
    for (const CsvRow& r : rows) {
        const std::string scene = r.at("scene"), method = r.at("method");
        SCOPED_TRACE(scene + " " + method);
        seen.insert(scene + "/" + method);
        EXPECT_EQ(r.at("width"), "64");
        EXPECT_EQ(r.at("reference_size"), "32");
        EXPECT_EQ(number(r, "voxels"), scene == "lidc-chest" ? 512.0 * 512 * 48 : 32.0 * 32 * 32);
        for (const char* c : {"ms_first_frame", "ms_median", "ms_min", "ms_max", "ms_light_frame",
                              "ms_edit_frame", "peak_rss_bytes", "derived_bytes", "unlit_ms_median",
                              "unlit_ms_min", "unlit_ms_max"}) {
            const double v = number(r, c);
            EXPECT_TRUE(std::isfinite(v) && v > 0.0) << c << " = " << v;
        }
        EXPECT_GE(number(r, "rss_delta_bytes"), 0.0);
        EXPECT_LE(number(r, "ms_min"), number(r, "ms_median"));
        EXPECT_LE(number(r, "ms_median"), number(r, "ms_max"));
        const double rmse = number(r, "rmse"), ssim = number(r, "ssim");
        EXPECT_TRUE(std::isfinite(rmse) && rmse >= 0.0) << rmse;
        EXPECT_TRUE(ssim >= -1.0 && ssim <= 1.0) << ssim;
        // The median of per-frame ratios lies between the extreme pairs.
        const double ratio = number(r, "ratio_to_unlit");
        const double lo = number(r, "ms_min") / number(r, "unlit_ms_max");
        const double hi = number(r, "ms_max") / number(r, "unlit_ms_min");
        EXPECT_GE(ratio, lo * 0.999);
        EXPECT_LE(ratio, hi * 1.001);
        if (r.at("group") == "real") {
            EXPECT_GT(number(r, "ms_build"), 0.0);
            EXPECT_LE(number(r, "ms_build"), number(r, "ms_first_frame"));
            if (method == "unlit") {
                EXPECT_DOUBLE_EQ(ratio, 1.0);
            }
        } else {
            EXPECT_EQ(r.at("group"), "peer");
            peerRatio[scene + "/" + method] = ratio;
        }
        if (scene == "lidc-chest") {
            EXPECT_GT(number(r, "ms_load"), 0.0);
            EXPECT_GT(number(r, "ms_dcmtk_decode"), 0.0);  // the series is uncompressed DICOM
        } else {
            EXPECT_TRUE(std::isnan(number(r, "ms_load")));
        }
    }
    for (const char* s : {"lidc-chest", "lidc-chest@32"}) {
        for (const char* m : {"unlit", "phong"}) {
            EXPECT_TRUE(seen.count(std::string(s) + "/" + m)) << s << " " << m;
        }
    }
    // Ratios to VTK are ours/unlit over theirs/unlit, both from the same run.
    for (const CsvRow& r : rows) {
        for (const auto& [column, peer] :
             {std::pair<std::string, std::string>{"ratio_to_vtk_cpu", "vtk-cpu"},
              {"ratio_to_vtk_cpu_shaded", "vtk-cpu-shaded"}}) {
            const auto it = peerRatio.find(r.at("scene") + "/" + peer);
            if (it == peerRatio.end()) continue;
            EXPECT_NEAR(number(r, column) * it->second, number(r, "ratio_to_unlit"),
                        2e-3 * number(r, "ratio_to_unlit"))
                << r.at("scene") << " " << r.at("method") << " " << column;
        }
    }
    const std::string md = readFile(fs::path(t.dir()) / "results.md");
    for (const char* section : {"## Load", "## How it was measured", "## Goals",
                                "### lidc-chest at 64x64", "### lidc-chest@32 at 64x64"}) {
        EXPECT_NE(md.find(section), std::string::npos) << section;
    }
    for (const char* png : {"growth-64.png", "error-vs-time-64.png"}) {
        const Rgba8Image plot = readPng((fs::path(t.dir()) / png).string());
        EXPECT_GT(plot.width, 100) << png;
    }
}

TEST(BenchCli, HelpListsTheRealPlan) {
    const Result r = run("bench --help");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const char* option : {"--real", "--sizes", "--methods", "--reference-size", "--resample",
                               "--quick", "--full"}) {
        EXPECT_NE(r.output.find(option), std::string::npos) << option << " in " << r.output;
    }
    const Result wrong = run("bench --quick --sizes 64 --out x");
    EXPECT_EQ(wrong.exitCode, 2) << wrong.output;
}

TEST(BenchCli, BadArgumentsGiveOneLineAndExitTwo) {
    for (const char* args : {"bench", "bench --quick --full --out x", "bench --out x --bogus"}) {
        const Result r = run(args);
        EXPECT_EQ(r.exitCode, 2) << args << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    }
}

// The fluence's goals (issue 15): met only when every part holds, each part able to fail it.
TEST(BenchGoals, TheFluenceGoalsJudgeEveryPart) {
    auto row = [](const char* method, double rmse, double ssim, double fit, double rmseFit,
                  double ratio) {
        bench::ResultRow r;
        r.scene = "s";
        r.group = "main";
        r.method = method;
        r.settings = "default";
        r.rmse = rmse;
        r.ssim = ssim;
        r.exposureFit = fit;
        r.rmseFit = rmseFit;
        r.ratioToUnlit = ratio;
        return r;
    };
    auto judge = [&](double rmse, double ssim, double fit, double ratio) {
        bench::BenchReport report;
        report.scenes.push_back({});
        report.scenes.back().id = "s";
        report.table.add(row("phong", 0.2, 0.8, 1.0, 0.1, 1.2));
        report.table.add(row("shadow", 0.2, 0.8, 1.0, 0.05, 2.5));
        report.table.add(row("fluence", rmse, ssim, fit, rmse, ratio));
        std::map<std::string, bool> met;
        for (const bench::GoalResult& g : bench::ReportWriter::goals(report)) {
            if (g.goal.rfind("fluence:", 0) == 0) met["accuracy"] = g.met;
            if (g.goal.find("(fluence)") != std::string::npos) met["motion"] = g.met;
        }
        EXPECT_EQ(met.size(), 2u);
        return met;
    };
    EXPECT_TRUE(judge(0.04, 0.96, 1.05, 1.2)["accuracy"]);
    EXPECT_TRUE(judge(0.04, 0.96, 1.05, 1.2)["motion"]);
    EXPECT_FALSE(judge(0.11, 0.96, 1.05, 1.2)["accuracy"]) << "RMSE over phong / 2";
    EXPECT_FALSE(judge(0.04, 0.94, 1.05, 1.2)["accuracy"]) << "SSIM under 0.95";
    EXPECT_FALSE(judge(0.04, 0.96, 1.12, 1.2)["accuracy"]) << "too dark: a gain over 1.1";
    EXPECT_FALSE(judge(0.04, 0.96, 0.88, 1.2)["accuracy"]) << "too bright";
    EXPECT_FALSE(judge(0.06, 0.96, 1.05, 1.2)["accuracy"]) << "worse than shadow's fitted RMSE";
    EXPECT_FALSE(judge(0.04, 0.96, 1.05, 1.3)["motion"]);
}

TEST(ParetoFront, KeepsOnlyPointsNothingBeats) {
    const std::vector<bench::PlotPoint> pts = {{10, 0.5, "a", "unlit"},
                                               {20, 0.6, "dominated", "phong"},
                                               {30, 0.2, "b", "templates"},
                                               {5, 0.9, "fast", "unlit"},
                                               {40, 0.2, "tie but slower", "shadow"}};
    const std::vector<std::size_t> f = bench::ParetoPlot::front(pts);
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(pts[f[0]].label, "fast");
    EXPECT_EQ(pts[f[1]].label, "a");
    EXPECT_EQ(pts[f[2]].label, "b");
}

TEST(FrameTiming, RatioIsTheMedianOfPairs) {
    bench::PairedTiming p;
    p.subject.ms = {2, 4, 100, 6};
    p.baseline.ms = {1, 2, 10, 3};
    EXPECT_DOUBLE_EQ(p.ratio(), 2.0);  // ratios 2, 2, 10, 2
    EXPECT_DOUBLE_EQ(p.subject.median(), 5.0);
    int calls = 0;
    const bench::PairedTiming q = bench::timeInterleaved(
        5, [&](int) { ++calls; }, [&](int) { ++calls; });
    EXPECT_EQ(calls, 10);
    EXPECT_EQ(q.subject.ms.size(), 5u);
}

TEST(ResultTable, QuotesFieldsAndLeavesMissingNumbersEmpty) {
    bench::ResultTable t;
    bench::ResultRow r;
    r.scene = "s";
    r.method = "templates";
    r.settings = "a=1,b=\"2\"";
    r.msMedian = 1.5;
    t.add(r);
    const std::string path = test::makeTempDir("diaphane-bench-csv") + "/r.csv";
    t.writeCsv(path);
    std::ifstream in(path);
    std::string header, line;
    std::getline(in, header);
    std::getline(in, line);
    const std::vector<std::string> f = csvFields(line);
    ASSERT_EQ(f.size(), bench::ResultTable::columns().size());
    EXPECT_EQ(f[3], "a=1,b=\"2\"");
    EXPECT_EQ(f[10], "1.5");
    EXPECT_EQ(f[16], "");  // rmse: not measured
    EXPECT_EQ(bench::formatNumber(std::nan("")), "");
}

TEST(ReferenceCache, KeyChangesWithWhatTheReferenceDependsOn) {
    const bench::BenchPlan plan = bench::BenchPlan::forMode(bench::BenchMode::Tiny);
    const bench::BenchScene a = bench::benchPhantom("head", false, 16);
    bench::BenchScene b = bench::benchPhantom("head", false, 16);
    EXPECT_EQ(bench::ReferenceCache::key(a, 32, 32, plan),
              bench::ReferenceCache::key(b, 32, 32, plan));
    EXPECT_NE(bench::ReferenceCache::key(a, 32, 32, plan),
              bench::ReferenceCache::key(a, 32, 24, plan));
    b.scene.materials[0].opacity *= 0.5f;
    EXPECT_NE(bench::ReferenceCache::key(a, 32, 32, plan),
              bench::ReferenceCache::key(b, 32, 32, plan));
    bench::BenchScene c = bench::benchPhantom("head", false, 16);
    c.scene.camera.orbit(1.0, 0.0);
    EXPECT_NE(bench::ReferenceCache::key(a, 32, 32, plan),
              bench::ReferenceCache::key(c, 32, 32, plan));
}

}  // namespace
