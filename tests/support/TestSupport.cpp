#include "support/TestSupport.h"

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace diaphane::test {

std::optional<std::string> testDataRoot() {
    if (const char* env = std::getenv("DIAPHANE_TEST_DATA"); env && *env) {
        if (std::filesystem::is_directory(env)) return std::string(env);
        return std::nullopt;
    }
    if (std::filesystem::is_directory(DIAPHANE_TEST_DATA_DEFAULT)) {
        return std::string(DIAPHANE_TEST_DATA_DEFAULT);
    }
    return std::nullopt;
}

std::string makeTempDir(const std::string& prefix) {
    static std::atomic<int> counter{0};
    const auto base = std::filesystem::temp_directory_path();
    for (;;) {
        const auto dir = base / (prefix + "-" + std::to_string(::getpid()) + "-" +
                                 std::to_string(counter.fetch_add(1)));
        if (std::filesystem::create_directories(dir)) return dir.string();
    }
}

double rmse(const Image& a, const Image& b) {
    double sum = 0.0;
    const auto& pa = a.pixels();
    const auto& pb = b.pixels();
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const glm::dvec4 d = glm::dvec4(pa[i]) - glm::dvec4(pb[i]);
        sum += glm::dot(d, d);
    }
    return std::sqrt(sum / (4.0 * std::max<std::size_t>(pa.size(), 1)));
}

double maxDifference(const Image& a, const Image& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            m = std::max(m, double(std::abs(a.pixels()[i][c] - b.pixels()[i][c])));
        }
    }
    return m;
}

void writeFailureImages(const std::string& name, const Image& actual, const Image& expected) {
    const std::string dir = std::filesystem::current_path().string();
    writePng(dir + "/" + name + "-actual.png", actual);
    writePng(dir + "/" + name + "-expected.png", expected);
    Image diff(actual.width(), actual.height());
    for (std::size_t i = 0; i < diff.pixels().size(); ++i) {
        const glm::vec4 d = glm::abs(actual.pixels()[i] - expected.pixels()[i]) * 10.0f;
        diff.pixels()[i] = glm::vec4(glm::vec3(d), 1.0f);
    }
    writePng(dir + "/" + name + "-diff.png", diff);
}

CommandResult runCommand(const std::string& command) {
    CommandResult r;
    FILE* p = popen(command.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    while (std::fgets(buf.data(), int(buf.size()), p)) r.output += buf.data();
    const int status = pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace diaphane::test
