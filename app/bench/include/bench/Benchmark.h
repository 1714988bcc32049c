#pragma once
// `diaphane-cli bench`: every method on every scene, timed and compared with a converged
// path-traced reference in one run, with GPU and VTK rows beside them (METHOD.md §8).
// Writes results.csv, results.md, pareto.png and per-scene PNGs to the output folder.

#include <functional>
#include <string>

#include "bench/BenchOptions.h"
#include "bench/BenchReport.h"
#include "bench/BenchScenes.h"

namespace diaphane::bench {

struct BenchContext;

class Benchmark {
public:
    /// log receives one line per step (the CLI prints them to stderr).
    Benchmark(BenchOptions options, std::function<void(const std::string&)> log);

    /// Runs everything and writes the files; returns what was measured. Throws diaphane::Error
    /// when the output folder cannot be written.
    BenchReport run();

private:
    void runRegeneration(BenchContext& c, const BenchScene& scene);
    void runScaling(BenchContext& c);
    /// The real plan (--real): RealScenes loaded, timed against DCMTK, each run by RealRun.
    void runReal(BenchContext& c);
    void writePareto(BenchContext& c) const;
    void log(const std::string& line) const;

    BenchOptions options_;
    std::function<void(const std::string&)> log_;
};

}  // namespace diaphane::bench
