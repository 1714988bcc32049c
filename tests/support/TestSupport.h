#pragma once
// Helpers shared by the test executables.

#include <optional>
#include <string>

#include "core/Image.h"

namespace diaphane::test {

/// Root of the real data corpora: $DIAPHANE_TEST_DATA, else ../shared/data next to the checkout;
/// nullopt when absent (tests then GTEST_SKIP with a message naming the path).
std::optional<std::string> testDataRoot();
/// A fresh empty directory under the system temp dir, unique per call.
std::string makeTempDir(const std::string& prefix);
/// Root-mean-square difference of the RGBA channels.
double rmse(const Image& a, const Image& b);
/// Largest absolute difference over all channels.
double maxDifference(const Image& a, const Image& b);
/// Writes actual and expected tone-mapped PNGs (and a diff) next to the test, for failures.
void writeFailureImages(const std::string& name, const Image& actual, const Image& expected);

}  // namespace diaphane::test
