// diaphane-cli render/movie --project as a user runs them, and the promise that a project
// renders the same from the CLI as from the application (both go through sceneFromProject and
// exporting::writeScreenshot with the CPU reference).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "Mp4Probe.h"
#include "ProjectTestSupport.h"
#include "core/ProjectScene.h"
#include "export/MovieExporter.h"
#include "export/PngSequenceWriter.h"
#include "export/Screenshot.h"
#include "support/TestSupport.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;

using Result = diaphane::test::CommandResult;  // output: stdout and stderr

Result run(const std::string& args) {
    return diaphane::test::runCommand(std::string(DIAPHANE_CLI) + " " + args + " 2>&1");
}

// A small, fast copy of the example project (the same settings on a coarser phantom).
std::string smallExample(const std::string& dir) {
    std::string text = test::readFile(test::exampleProjectPath());
    const std::string size = "\"size\": 96";
    text.replace(text.find(size), size.size(), "\"size\": 40");
    const std::string file = dir + "/small.diaphane";
    test::writeFile(file, text);
    return file;
}

TEST(ProjectCli, RenderWritesThePixelsTheApplicationWould) {
    const std::string dir = test::makeTempDir("cli-project-render");
    const std::string project = smallExample(dir);
    const Result r = run("render --project " + project + " --size 72x48 --out " + dir + "/cli.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Rgba8Image cli = readPng(dir + "/cli.png");
    EXPECT_EQ(cli.width, 72);
    EXPECT_EQ(cli.height, 48);

    // What the application's screenshot export does with the same project.
    const Project p = readProject(project);
    const Scene scene = sceneFromProject(p, ProjectVolumeLoader{});
    exporting::writeScreenshot(
        exporting::cpuFrameRenderer(scene, p.settings, p.pathTraceSettings()), scene.camera, 72, 48,
        p.toneMapping, dir + "/app.png");
    EXPECT_EQ(cli.rgba, readPng(dir + "/app.png").rgba);
}

TEST(ProjectCli, RendersTheShippedExample) {
    const std::string dir = test::makeTempDir("cli-example");
    const Result r = run("render --project " + test::exampleProjectPath() + " --size 64x64 --out " +
                         dir + "/example.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Rgba8Image img = readPng(dir + "/example.png");
    EXPECT_EQ(img.width, 64);
    // The head is in the middle, the background (0.02, 0.02, 0.03 linear) at the corner.
    const std::size_t centre = (std::size_t(32) * 64 + 32) * 4;
    EXPECT_GT(img.rgba[centre], 100);
    EXPECT_LT(img.rgba[0], 60);
}

TEST(ProjectCli, TurntableMovieAsMp4) {
    const std::string dir = test::makeTempDir("cli-movie");
    const std::string out = dir + "/turn.mp4";
    const Result r = run("movie --project " + smallExample(dir) +
                         " --turntable --frames 4 --size 64x64 --fps 8 --out " + out);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const test::DecodedMovie m = test::decodeMovie(out);
    EXPECT_EQ(m.frames, 4);
    EXPECT_EQ(m.width, 64);
    EXPECT_EQ(m.height, 64);
    EXPECT_EQ(m.rateNum, 8);
    EXPECT_EQ(m.rateDen, 1);
}

TEST(ProjectCli, TurntableMovieAsPngFolder) {
    const std::string dir = test::makeTempDir("cli-movie-png");
    const Result r = run("movie --project " + smallExample(dir) +
                         " --turntable --frames 3 --size 40x30 --out " + dir + "/frames");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(test::folderEntriesCount(dir + "/frames"), 3);
    EXPECT_EQ(readPng(dir + "/frames/" + exporting::PngSequenceWriter::frameName(2)).width, 40);
}

TEST(ProjectCli, ErrorsAreOneLineNamingTheFile) {
    const std::string dir = test::makeTempDir("cli-project-errors");
    test::writeFile(dir + "/broken.diaphane", "{\"format\": \"diaphane-project\", \"vers");
    std::string missing = test::readFile(test::exampleProjectPath());
    const std::string phantom = "\"phantom\": \"head\",\n    \"color\": true,\n    \"size\": 96";
    ASSERT_NE(missing.find(phantom), std::string::npos);
    missing.replace(missing.find(phantom), phantom.size(), "\"path\": \"no-such-folder\"");
    test::writeFile(dir + "/missing.diaphane", missing);
    const struct {
        std::string args;
        int exitCode;
        std::string message;
    } cases[] = {
        {"render --project " + dir + "/broken.diaphane --out x.png", 1,
         dir + "/broken.diaphane: not valid JSON"},
        {"render --project " + dir + "/missing.diaphane --out x.png", 1,
         "the data " + dir + "/no-such-folder was not found"},
        {"render --project " + dir + "/none.diaphane --out x.png", 1, "cannot be read"},
        {"render --project p.diaphane --method phong --out x.png", 2,
         "option --method does not apply with --project"},
        {"movie --project p.diaphane --out x.mp4", 2, "movie needs --turntable"},
        {"movie --project p.diaphane --turntable --out x.mov", 2, "expects FILE.mp4 or a folder"},
    };
    for (const auto& c : cases) {
        const Result r = run(c.args);
        EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    }
    EXPECT_FALSE(fs::exists("x.png"));
}

}  // namespace
}  // namespace diaphane
