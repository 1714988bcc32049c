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
/// What a command printed on standard output and how it ended.
struct CommandResult {
    int exitCode = -1;  ///< -1 when it could not run or did not exit normally
    std::string output;
};
/// Runs a shell command line (append " 2>&1" to capture standard error too).
CommandResult runCommand(const std::string& command);
/// Writes actual and expected tone-mapped PNGs (and a diff) next to the test, for failures.
void writeFailureImages(const std::string& name, const Image& actual, const Image& expected);

}  // namespace diaphane::test
