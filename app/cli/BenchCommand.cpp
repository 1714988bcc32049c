// diaphane-cli bench: speed against error for every method, with GPU and VTK rows, written to
// results.csv, results.md, pareto.png and per-scene PNGs (app/bench, docs/BENCHMARKS.md).

#include <cstdio>
#include <cstdlib>
#include <string>

#include "Args.h"
#include "Commands.h"
#include "bench/BenchScenes.h"
#include "bench/Benchmark.h"
#include "bench/RealReport.h"
#include "bench/ReportWriter.h"

namespace diaphane::cli {

int runBench(const ArgList& argv) {
    // --tiny is the test's smoke run; it is not in the usage text.
    const Args args(argv,
                    {"out", "cache", "threads", "data", "size", "resolution", "max-spp", "frames",
                     "scenes", "sizes", "methods", "reference-size", "resample"},
                    {"quick", "full", "real", "tiny", "no-vtk", "no-gpu", "no-data", "no-scaling"});
    const auto out = args.get("out");
    if (!out) throw UsageError("bench needs --out DIR");
    const int modes = int(args.flag("quick")) + int(args.flag("full")) + int(args.flag("tiny")) +
                      int(args.flag("real"));
    if (modes > 1) throw UsageError("give one of --quick, --full and --real");
    bench::BenchOptions options;
    options.mode = args.flag("full")   ? bench::BenchMode::Full
                   : args.flag("tiny") ? bench::BenchMode::Tiny
                   : args.flag("real") ? bench::BenchMode::Real
                                       : bench::BenchMode::Quick;
    const bool real = options.mode == bench::BenchMode::Real;
    for (const char* only : {"sizes", "methods", "reference-size", "resample"}) {
        if (args.has(only) && !real) {
            throw UsageError(std::string("--") + only + " belongs to --real");
        }
    }
    options.outDir = *out;
    options.cacheDir = args.getOr("cache", "");
    options.threads = args.getInt("threads", 0, 0, 1024);
    options.vtk = !args.flag("no-vtk");
    options.gpu = !args.flag("no-gpu");
    options.dataRoot = args.flag("no-data") ? "" : args.getOr("data", bench::defaultDataRoot());
    // Overrides, to rerun one part of a run (e.g. the timings after a disturbed run).
    options.imageSize = args.getInt("size", 0, 16, 4096);
    options.phantomSize = args.getInt("resolution", 0, 8, 1024);
    options.referenceMaxSpp = args.getInt("max-spp", 0, 2, 1 << 20);
    options.frames = args.getInt("frames", 0, 5, 1000);
    options.scaling = !args.flag("no-scaling");
    if (const auto list = args.get("scenes")) options.scenes = bench::splitCommaList(*list);
    if (const auto list = args.get("methods")) options.methods = bench::splitCommaList(*list);
    if (const auto list = args.get("sizes")) {
        for (const std::string& n : bench::splitCommaList(*list)) {
            char* end = nullptr;
            const long v = std::strtol(n.c_str(), &end, 10);
            if (!end || *end || v < 16 || v > 4096) {
                throw UsageError("--sizes: '" + n + "' is not an image size from 16 to 4096");
            }
            options.sizes.push_back(int(v));
        }
    }
    options.referenceSize = args.getInt("reference-size", 0, 8, 4096);
    options.resample = args.getInt("resample", -1, 0, 2048);
    options.commandLine = "diaphane-cli bench";
    for (const std::string& a : argv) options.commandLine += " " + a;

    bench::Benchmark benchmark(options, [](const std::string& line) {
        std::fprintf(stderr, "%s\n", line.c_str());
        std::fflush(stderr);
    });
    const bench::BenchReport report = benchmark.run();
    for (const bench::GoalResult& g :
         real ? bench::RealReport::goals(report) : bench::ReportWriter::goals(report)) {
        std::printf("%-9s %-14s %s: %s\n",
                    !g.verdict.empty() ? "paper"
                    : !g.measurable    ? "n/a"
                    : g.met            ? "met"
                                       : "MISSED",
                    g.scene.c_str(), g.goal.c_str(), g.measured.c_str());
    }
    std::printf("%s/results.md\n", options.outDir.c_str());
    return 0;
}

}  // namespace diaphane::cli
