#pragma once
// Helpers for the io tests: where the corpora are, loading shortcuts, world-space comparison
// and small file writers for synthetic inputs.

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/Volume.h"
#include "io/LoadRequest.h"
#include "io/LoadedVolume.h"

namespace diaphane::test {

/// ../shared/data/<sub> (or $DIAPHANE_TEST_DATA/<sub>) when present.
std::optional<std::string> dataPath(const std::string& sub);
/// Debian's python3-pydicom test files, when installed.
std::optional<std::string> pydicomDir();

/// Skips the test (with the path it looked for) when the corpus is absent.
#define REQUIRE_DATA(var, sub)                                                 \
    const auto var##Opt = ::diaphane::test::dataPath(sub);                     \
    if (!var##Opt)                                                             \
        GTEST_SKIP() << "test data not found: " << (sub)                       \
                     << " (set DIAPHANE_TEST_DATA or provide ../shared/data)"; \
    const std::string var = *var##Opt

#define REQUIRE_PYDICOM(var)                                                                 \
    const auto var##Opt = ::diaphane::test::pydicomDir();                                    \
    if (!var##Opt) GTEST_SKIP() << "pydicom test files not found (install python3-pydicom)"; \
    const std::string var = *var##Opt

io::LoadedVolume load(const std::string& path);
io::LoadedVolume load(const io::LoadRequest& request);

/// The message of the diaphane::Error that loading throws, or "(loaded)" when it loads.
std::string errorOf(const io::LoadRequest& request);
std::string errorOf(const std::string& path);
inline bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

/// A fixture with a fresh temporary folder per test, removed afterwards.
class TempDirTest : public ::testing::Test {
protected:
    explicit TempDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
    void SetUp() override;
    void TearDown() override;
    std::string path(const std::string& name) const { return dir_ + "/" + name; }
    std::string dir_;

private:
    std::string prefix_;
};

/// Whether two volumes hold the same values at the same world positions: every voxel centre of
/// a must be a voxel centre of b (within tol voxels) and the values equal (within maxDiff).
/// Returns the number of voxels that differ (or are missing in b); sets *compared.
std::size_t worldMismatches(const Volume& a, const Volume& b, double maxDiff = 0.0,
                            std::size_t* compared = nullptr, double tol = 0.05);
/// Same dims, type and bytes.
bool sameVoxels(const Volume& a, const Volume& b);

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes);
void writeText(const std::string& path, const std::string& text);
std::vector<std::uint8_t> readBytes(const std::string& path);
std::vector<std::uint8_t> gzipBytes(const std::vector<std::uint8_t>& raw);
/// A 24-bit (or 8-bit palette when grey) BMP of rgb pixels, bottom-up.
std::vector<std::uint8_t> bmpBytes(int width, int height, const std::vector<std::uint8_t>& rgb,
                                   bool palette8 = false);
/// An 8-bit RGB or grey PNG through core::writePng (RGBA; grey written as R=G=B).
void writeRgbPng(const std::string& path, int width, int height,
                 const std::vector<std::uint8_t>& rgb);

}  // namespace diaphane::test
