#pragma once
// The rows of one benchmark run and results.csv.

#include <string>
#include <vector>

#include "bench/ResultRow.h"

namespace diaphane::bench {

class ResultTable {
public:
    /// The CSV header, in column order.
    static const std::vector<std::string>& columns();

    void add(ResultRow row) { rows_.push_back(std::move(row)); }
    const std::vector<ResultRow>& rows() const { return rows_; }
    std::vector<ResultRow>& rows() { return rows_; }

    /// The first row of this scene, method and settings (null when none).
    const ResultRow* find(const std::string& scene, const std::string& method,
                          const std::string& settings = "default") const;

    /// Writes results.csv; throws diaphane::Error naming the file on failure.
    void writeCsv(const std::string& path) const;

private:
    std::vector<ResultRow> rows_;
};

/// A number for CSV and Markdown: empty for NaN, up to `digits` significant digits.
std::string formatNumber(double v, int digits = 4);

}  // namespace diaphane::bench
