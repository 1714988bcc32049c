// diaphane-cli convert: the store and its descriptions, progress on stderr, info and render
// of the store, the memory budget in resident memory, bad arguments, and Ctrl-C leaving no
// file under the final name.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "IoTestUtil.h"
#include "StoreTestUtil.h"
#include "core/Image.h"
#include "support/TestSupport.h"

namespace diaphane::test {
namespace {

namespace fs = std::filesystem;

CommandResult run(const std::string& args, bool stdoutOnly = false) {
    return runCommand(std::string(DIAPHANE_CLI) + " " + args +
                      (stdoutOnly ? " 2>/dev/null" : " 2>&1"));
}

class StoreCli : public TempDirTest {
protected:
    StoreCli() : TempDirTest("diaphane-store-cli") {}
    std::string q(const std::string& name) const {
        std::string s(1, '\'');  // built by appending: GCC 12 warns falsely on "'" + string
        s += path(name);
        s += '\'';
        return s;
    }
    std::vector<std::string> storeFiles(const std::string& stem) const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(dir_)) {
            const std::string n = e.path().filename().string();
            if (n.rfind(stem, 0) == 0 || n.rfind("." + stem, 0) == 0) out.push_back(n);
        }
        return out;
    }
};

TEST_F(StoreCli, ConvertWritesTheStoreAndInfoAndRenderOpenIt) {
    const glm::ivec3 dims(40, 36, 30);
    writeNrrd(path("v.nrrd"), dims, ScalarType::Int16, generatedVoxels(dims, ScalarType::Int16),
              glm::dmat3(0.8), glm::dvec3(5, 6, 7));
    const CommandResult progress = run("convert " + q("v.nrrd") + " --out " + q("v.h5") +
                                       " --brick 16 --levels 2 --memory-budget 16");
    ASSERT_EQ(progress.exitCode, 0) << progress.output;
    EXPECT_TRUE(contains(progress.output, "converting: 100% done")) << progress.output;
    EXPECT_TRUE(contains(progress.output, "into 2 levels")) << progress.output;
    const CommandResult json =
        run("convert " + q("v.nrrd") + " --out " + q("w.h5") + " --brick 16 --json --quiet", true);
    ASSERT_EQ(json.exitCode, 0) << json.output;
    const nlohmann::json j = nlohmann::json::parse(json.output);
    EXPECT_EQ(j["dims"], nlohmann::json({40, 36, 30}));
    EXPECT_EQ(j["type"], "int16");
    EXPECT_EQ(j["levels"], 3);  // 40 -> 20 -> 10 voxels: the third fits one 16-brick
    EXPECT_EQ(j["voxelBytes"], 40 * 36 * 30 * 2);
    for (const char* f : {"w.h5", "w.xml", "w.xdmf"}) EXPECT_TRUE(fs::exists(path(f))) << f;

    const CommandResult info = run("info " + q("v.h5") + " --json", true);
    ASSERT_EQ(info.exitCode, 0) << info.output;
    const nlohmann::json i = nlohmann::json::parse(info.output);
    EXPECT_EQ(i["format"], "store");
    EXPECT_EQ(i["dims"], nlohmann::json({40, 36, 30}));
    EXPECT_EQ(i["origin"], nlohmann::json({5.0, 6.0, 7.0}));
    EXPECT_NEAR(i["spacing"][2].get<double>(), 0.8, 1e-12);

    // The same picture from the store as from its source.
    const CommandResult a =
        run("render " + q("v.h5") + " --method phong --size 48x48 --out " + q("a.png"));
    const CommandResult b =
        run("render " + q("v.nrrd") + " --method phong --size 48x48 --out " + q("b.png"));
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    EXPECT_EQ(readBytes(path("a.png")), readBytes(path("b.png")));
}

TEST_F(StoreCli, RenderStreamsAStoreLargerThanTheBudget) {
    // 3.4 MiB of floats through a 1 MiB budget: streamed, frames refining until converged.
    const glm::ivec3 dims(96, 96, 96);
    writeNrrd(path("s.nrrd"), dims, ScalarType::Int16, generatedVoxels(dims, ScalarType::Int16),
              glm::dmat3(1.0), glm::dvec3(0.0));
    ASSERT_EQ(
        run("convert " + q("s.nrrd") + " --out " + q("s.h5") + " --brick 16 --quiet").exitCode, 0);
    const CommandResult r = run("render " + q("s.h5") +
                                " --budget-mib 1 --size 48x48 --save-frames --out " + q("s.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "streaming 96x96x96 int16")) << r.output;
    EXPECT_TRUE(contains(r.output, "converged after")) << r.output;
    EXPECT_TRUE(contains(r.output, "of the 1 MiB budget")) << r.output;
    EXPECT_TRUE(fs::exists(path("s.png")));
    EXPECT_TRUE(fs::exists(path("s-f000.png")));
    // Within a budget it fits, the usual in-memory render.
    const CommandResult m =
        run("render " + q("s.h5") + " --budget-mib 16 --size 48x48 --out " + q("m.png"));
    ASSERT_EQ(m.exitCode, 0) << m.output;
    EXPECT_TRUE(contains(m.output, "fits the 16 MiB budget: rendering in memory")) << m.output;
    ASSERT_EQ(run("render " + q("s.h5") + " --size 48x48 --out " + q("n.png")).exitCode, 0);
    EXPECT_EQ(readBytes(path("m.png")), readBytes(path("n.png")));
}

TEST_F(StoreCli, ResidentMemoryStaysNearTheBudget) {
    // 64 MiB of voxels through a 4 MiB budget, in a process of its own.
    const glm::ivec3 dims(128, 128, 2048);
    writeNrrd(path("big.nrrd"), dims, ScalarType::UInt16,
              generatedVoxels(dims, ScalarType::UInt16, 2), glm::dmat3(1.0), glm::dvec3(0.0));
    const CommandResult r = run("convert " + q("big.nrrd") + " --out " + q("big.h5") +
                                    " --brick 16 --memory-budget 4 --json --quiet",
                                true);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);
    const double budget = 4.0 * (1 << 20);
    const double voxels = j["voxelBytes"].get<double>();
    EXPECT_EQ(voxels, 64.0 * (1 << 20));
    EXPECT_LE(j["peakBufferBytes"].get<double>(), budget);
    // Resident growth: the budget plus what the libraries keep (HDF5's metadata cache, zlib
    // states, malloc arenas of the threads), far from the volume.
    const double grewBytes =
        (j["peakRssKb"].get<double>() - j["rssStartKb"].get<double>()) * 1024.0;
    EXPECT_LT(grewBytes, budget + 16.0 * (1 << 20)) << "resident memory grew by " << grewBytes;
    EXPECT_LT(grewBytes, voxels / 3);
}

TEST_F(StoreCli, BadArgumentsAndFailedConversionsWriteNothing) {
    const glm::ivec3 dims(256, 256, 16);
    writeNrrd(path("s.nrrd"), dims, ScalarType::UInt8, generatedVoxels(dims, ScalarType::UInt8),
              glm::dmat3(1.0), glm::dvec3(0.0));
    const CommandResult odd = run("convert " + q("s.nrrd") + " --out " + q("o.h5") + " --brick 7");
    EXPECT_EQ(odd.exitCode, 2) << odd.output;
    EXPECT_TRUE(contains(odd.output, "--brick")) << odd.output;
    const CommandResult noOut = run("convert " + q("s.nrrd"));
    EXPECT_EQ(noOut.exitCode, 2);
    EXPECT_TRUE(contains(noOut.output, "--out")) << noOut.output;
    const CommandResult missing = run("convert " + q("nothing.nrrd") + " --out " + q("o.h5"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(contains(missing.output, "nothing.nrrd")) << missing.output;
    const CommandResult tight =
        run("convert " + q("s.nrrd") + " --out " + q("o.h5") + " --brick 64 --memory-budget 1");
    EXPECT_EQ(tight.exitCode, 1);
    EXPECT_TRUE(contains(tight.output, "memory budget")) << tight.output;
    EXPECT_TRUE(storeFiles("o").empty());
}

TEST_F(StoreCli, CtrlCCancelsAndLeavesNoFile) {
    const glm::ivec3 dims(128, 128, 2048);
    writeNrrd(path("big.nrrd"), dims, ScalarType::UInt16,
              generatedVoxels(dims, ScalarType::UInt16, 3), glm::dmat3(1.0), glm::dvec3(0.0));
    const std::string err = path("stderr.txt");
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const std::string in = path("big.nrrd"), out = path("c.h5");
        std::FILE* f = std::freopen(err.c_str(), "w", stderr);
        (void)f;
        execl(DIAPHANE_CLI, DIAPHANE_CLI, "convert", in.c_str(), "--out", out.c_str(), "--brick",
              "16", "--memory-budget", "8", static_cast<char*>(nullptr));
        _exit(127);
    }
    // Interrupt once the voxels are being converted.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    bool started = false;
    while (!started && std::chrono::steady_clock::now() < until) {
        std::ifstream in(err);
        const std::string text((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        started = contains(text, "reading voxels");
        if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(started);
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    std::ifstream in(err);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(WEXITSTATUS(status), 130) << text;
    EXPECT_TRUE(contains(text, "cancelled")) << text;
    EXPECT_TRUE(storeFiles("c").empty());
}

}  // namespace
}  // namespace diaphane::test
