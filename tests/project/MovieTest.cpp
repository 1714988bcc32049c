// Movies and screenshots: camera paths that pass through their keys smoothly, MP4s whose frame
// count, size, rate and first frame are checked by decoding them with FFmpeg, PNG sequences,
// and exports that leave nothing behind when cancelled or failed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "Mp4Probe.h"
#include "ProjectTestSupport.h"
#include "core/CpuRayCaster.h"
#include "core/Error.h"
#include "core/ProjectScene.h"
#include "export/CameraPath.h"
#include "export/MovieExporter.h"
#include "export/PngSequenceWriter.h"
#include "export/Screenshot.h"
#include "support/TestSupport.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;
using exporting::CameraKey;
using exporting::CameraPath;

// --- camera paths ---------------------------------------------------------------------------

Camera cam(double az, double el, double distance, glm::dvec3 target = glm::dvec3(0.0)) {
    Camera c;
    c.azimuthDeg = az;
    c.elevationDeg = el;
    c.distance = distance;
    c.target = target;
    return c;
}

TEST(CameraPath, KeyframesPassThroughEveryKey) {
    const std::vector<CameraKey> keys = {{0.0, cam(10, 0, 400)},
                                         {1.0, cam(80, 20, 300, {5, 0, 0})},
                                         {2.5, cam(150, -30, 500, {0, 5, 0})},
                                         {4.0, cam(200, 10, 350)}};
    const CameraPath path = CameraPath::keyframes(keys);
    EXPECT_EQ(path.durationSec(), 4.0);
    EXPECT_FALSE(path.loops());
    for (const CameraKey& k : keys) {
        const Camera c = path.at(k.timeSec);
        EXPECT_NEAR(c.azimuthDeg, k.camera.azimuthDeg, 1e-9);
        EXPECT_NEAR(c.elevationDeg, k.camera.elevationDeg, 1e-9);
        EXPECT_NEAR(c.distance, k.camera.distance, 1e-9);
        EXPECT_NEAR(glm::length(c.target - k.camera.target), 0.0, 1e-9);
    }
}

TEST(CameraPath, AzimuthTakesTheShortWay) {
    const CameraPath path =
        CameraPath::keyframes({{0.0, cam(350, 0, 400)}, {1.0, cam(10, 0, 400)}});
    // Halfway from 350 to 10 is 0 (through north), not 180.
    const double mid = std::fmod(path.at(0.5).azimuthDeg + 360.0, 360.0);
    EXPECT_TRUE(mid < 1e-9 || mid > 360.0 - 1e-9) << mid;
    for (double t = 0.0; t <= 1.0; t += 0.05) {
        const double a = std::fmod(path.at(t).azimuthDeg + 360.0, 360.0);
        EXPECT_TRUE(a >= 350.0 - 1e-9 || a <= 10.0 + 1e-9) << "t " << t << " azimuth " << a;
    }
}

TEST(CameraPath, VelocityIsContinuousThroughKeys) {
    const CameraPath path = CameraPath::keyframes({{0.0, cam(0, 0, 400)},
                                                   {1.0, cam(90, 30, 300)},
                                                   {3.0, cam(120, -20, 600)},
                                                   {3.5, cam(300, 0, 400)}});
    const double h = 1e-5;
    for (double key : {1.0, 3.0}) {
        const Camera before = path.at(key - h), at = path.at(key), after = path.at(key + h);
        const double vIn = (at.elevationDeg - before.elevationDeg) / h;
        const double vOut = (after.elevationDeg - at.elevationDeg) / h;
        EXPECT_NEAR(vIn, vOut, 1e-2 * std::max(1.0, std::abs(vIn))) << "key " << key;
        const double aIn = (at.azimuthDeg - before.azimuthDeg) / h;
        const double aOut = (after.azimuthDeg - at.azimuthDeg) / h;
        EXPECT_NEAR(aIn, aOut, 1e-2 * std::max(1.0, std::abs(aIn))) << "key " << key;
    }
    // Distance stays positive even for a wild key spacing.
    for (double t = 0.0; t <= 3.5; t += 0.01) EXPECT_GT(path.at(t).distance, 0.0);
}

TEST(CameraPath, TurntableLoopsAndSwings) {
    const Camera start = cam(20, 10, 400);
    const CameraPath path = CameraPath::turntable(start, 4.0, 360.0, 15.0);
    EXPECT_TRUE(path.loops());
    EXPECT_EQ(path.at(0.0), start);
    EXPECT_NEAR(path.at(1.0).azimuthDeg, 110.0, 1e-9);
    EXPECT_NEAR(path.at(1.0).elevationDeg, 25.0, 1e-9);  // a quarter loop: the swing's top
    EXPECT_NEAR(path.at(3.0).elevationDeg, -5.0, 1e-9);
    // Frame i of n is at i/n of the loop, so the last frame is one step short of the first.
    exporting::MovieSettings m;
    m.fps = 10.0;
    EXPECT_EQ(exporting::frameCount(path, m), 40);
    EXPECT_NEAR(exporting::frameTime(path, 39, 40), 3.9, 1e-12);
    const CameraPath keys = CameraPath::keyframes({{0.0, start}, {2.0, cam(90, 0, 400)}});
    EXPECT_EQ(exporting::frameCount(keys, m), 21);  // ends on the last key
    EXPECT_EQ(exporting::frameTime(keys, 20, 21), 2.0);
}

TEST(CameraPath, RejectsBadKeys) {
    EXPECT_THROW(CameraPath::keyframes({}), Error);
    EXPECT_THROW(CameraPath::keyframes({{1.0, cam(0, 0, 400)}, {1.0, cam(5, 0, 400)}}), Error);
    EXPECT_THROW(CameraPath::turntable(cam(0, 0, 400), 0.0), Error);
}

// --- movies -----------------------------------------------------------------------------------

struct SmallScene {
    Project project = test::smallPhantomProject(Method::Shadow, 32);
    Scene scene = sceneFromProject(project, ProjectVolumeLoader{});
    exporting::FrameRenderer render = exporting::cpuFrameRenderer(scene, project.settings);
};

exporting::MovieSettings mp4Settings(const std::string& out, int w, int h, int frames, double fps) {
    exporting::MovieSettings m;
    m.format = exporting::MovieFormat::Mp4;
    m.out = out;
    m.width = w;
    m.height = h;
    m.frames = frames;
    m.fps = fps;
    return m;
}

// Mean and largest absolute difference of the RGB channels of two 8-bit images.
struct Difference {
    double mean = 0.0;
    int max = 0;
    double fractionAbove16 = 0.0;
};
Difference rgbDifference(const Rgba8Image& a, const Rgba8Image& b) {
    Difference d;
    std::size_t n = 0, above = 0;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
            d.mean += diff;
            d.max = std::max(d.max, diff);
            above += diff > 16;
            ++n;
        }
    }
    d.mean /= double(n);
    d.fractionAbove16 = double(above) / double(n);
    return d;
}

TEST(Mp4Export, FrameCountSizeAndRateAsDecoded) {
    SmallScene s;
    const std::string dir = test::makeTempDir("movie-mp4");
    const std::string out = dir + "/turn.mp4";
    const CameraPath path = CameraPath::turntable(s.scene.camera, 0.5);
    int calls = 0;
    ASSERT_EQ(exporting::exportMovie(path, mp4Settings(out, 64, 64, 6, 12.0), s.render,
                                     s.project.toneMapping,
                                     [&](int done, int total) {
                                         EXPECT_EQ(done, calls++);
                                         EXPECT_EQ(total, 6);
                                         return true;
                                     }),
              exporting::MovieResult::Written);
    EXPECT_EQ(calls, 7);
    const test::DecodedMovie m = test::decodeMovie(out);
    EXPECT_EQ(m.codec, "h264");
    EXPECT_EQ(m.pixelFormat, "yuv420p");
    EXPECT_EQ(m.width, 64);
    EXPECT_EQ(m.height, 64);
    EXPECT_EQ(m.frames, 6);
    EXPECT_EQ(m.rateNum, 12);
    EXPECT_EQ(m.rateDen, 1);
    EXPECT_EQ(test::folderEntriesCount(dir), 1);
}

TEST(Mp4Export, FirstFrameMatchesAStillRenderOfTheSameCamera) {
    SmallScene s;
    const std::string dir = test::makeTempDir("movie-first");
    const std::string out = dir + "/turn.mp4";
    const CameraPath path = CameraPath::turntable(s.scene.camera, 1.0, 360.0, 10.0);
    ASSERT_EQ(exporting::exportMovie(path, mp4Settings(out, 96, 64, 3, 24.0), s.render,
                                     s.project.toneMapping),
              exporting::MovieResult::Written);
    const test::DecodedMovie m = test::decodeMovie(out, 1);
    ASSERT_EQ(m.decoded.size(), 1u);
    const std::string still = dir + "/still.png";
    exporting::writeScreenshot(s.render, path.at(0.0), 96, 64, s.project.toneMapping, still);
    const Rgba8Image expected = readPng(still);
    const Difference d = rgbDifference(m.decoded[0], expected);
    // H.264 at crf 18 with 4:2:0 chroma: a small mean error, larger only on a few edge pixels
    // where the chroma is shared by four pixels.
    EXPECT_LT(d.mean, 2.0) << "max " << d.max;
    EXPECT_LT(d.fractionAbove16, 0.01) << "max " << d.max;
    std::printf("first frame vs still: mean %.3f, max %d, above 16: %.4f\n", d.mean, d.max,
                d.fractionAbove16);
}

TEST(Mp4Export, OddSizesAreRoundedDownToEven) {
    SmallScene s;
    const std::string out = test::makeTempDir("movie-odd") + "/odd.mp4";
    ASSERT_EQ(
        exporting::exportMovie(CameraPath::turntable(s.scene.camera, 1.0),
                               mp4Settings(out, 63, 47, 2, 25.0), s.render, s.project.toneMapping),
        exporting::MovieResult::Written);
    const test::DecodedMovie m = test::decodeMovie(out);
    EXPECT_EQ(m.width, 62);
    EXPECT_EQ(m.height, 46);
    EXPECT_EQ(m.frames, 2);
    EXPECT_EQ(m.rateNum, 25);
}

TEST(Mp4Export, TheSameExportGivesTheSameBytes) {
    SmallScene s;
    const std::string dir = test::makeTempDir("movie-same");
    const CameraPath path = CameraPath::turntable(s.scene.camera, 1.0);
    for (const char* name : {"/a.mp4", "/b.mp4"}) {
        ASSERT_EQ(exporting::exportMovie(path, mp4Settings(dir + name, 64, 48, 4, 10.0), s.render,
                                         s.project.toneMapping),
                  exporting::MovieResult::Written);
    }
    EXPECT_EQ(test::readFile(dir + "/a.mp4"), test::readFile(dir + "/b.mp4"));
}

TEST(Mp4Export, CancelLeavesNoFile) {
    SmallScene s;
    const std::string dir = test::makeTempDir("movie-cancel");
    const std::string out = dir + "/cancelled.mp4";
    EXPECT_EQ(exporting::exportMovie(CameraPath::turntable(s.scene.camera, 1.0),
                                     mp4Settings(out, 64, 64, 8, 8.0), s.render,
                                     s.project.toneMapping, [](int done, int) { return done < 3; }),
              exporting::MovieResult::Cancelled);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(fs::is_empty(dir)) << "a temporary file was left behind";
}

TEST(Mp4Export, AFailedExportKeepsThePreviousFile) {
    SmallScene s;
    const std::string dir = test::makeTempDir("movie-fail");
    const std::string out = dir + "/movie.mp4";
    test::writeFile(out, "the previous movie");
    int frames = 0;
    const exporting::FrameRenderer failing = [&](const Camera& c, int w, int h) {
        if (++frames == 3) throw Error("renderer", "out of memory");
        return s.render(c, w, h);
    };
    EXPECT_THROW(
        exporting::exportMovie(CameraPath::turntable(s.scene.camera, 1.0),
                               mp4Settings(out, 64, 64, 6, 8.0), failing, s.project.toneMapping),
        Error);
    EXPECT_EQ(test::readFile(out), "the previous movie");
    EXPECT_EQ(test::folderEntriesCount(dir), 1);
}

// --- PNG sequences ----------------------------------------------------------------------------

exporting::MovieSettings pngSettings(const std::string& out, int frames) {
    exporting::MovieSettings m;
    m.format = exporting::MovieFormat::PngSequence;
    m.out = out;
    m.width = 48;
    m.height = 40;
    m.frames = frames;
    m.fps = 10.0;
    return m;
}

TEST(PngSequenceExport, WritesEveryFrameAtItsSizeWithAlpha) {
    SmallScene s;
    const std::string dir = test::makeTempDir("movie-png");
    const std::string out = dir + "/frames";
    ToneMapping tone = s.project.toneMapping;
    tone.transparentBackground = true;
    const CameraPath path =
        CameraPath::keyframes({{0.0, s.scene.camera}, {1.0, cam(90, 20, s.scene.camera.distance)}});
    ASSERT_EQ(exporting::exportMovie(path, pngSettings(out, 5), s.render, tone),
              exporting::MovieResult::Written);
    for (int i = 0; i < 5; ++i) {
        const Rgba8Image img = readPng(out + "/" + exporting::PngSequenceWriter::frameName(i));
        EXPECT_EQ(img.width, 48);
        EXPECT_EQ(img.height, 40);
        EXPECT_EQ(img.rgba[3], 0) << "the corner is background: transparent";
    }
    EXPECT_FALSE(fs::exists(out + "/" + exporting::PngSequenceWriter::frameName(5)));
    // The last frame is the last key.
    const std::string still = dir + "/still.png";
    exporting::writeScreenshot(s.render, path.at(1.0), 48, 40, tone, still);
    EXPECT_EQ(readPng(still).rgba,
              readPng(out + "/" + exporting::PngSequenceWriter::frameName(4)).rgba);
}

TEST(PngSequenceExport, CancelLeavesNoFolder) {
    SmallScene s;
    const std::string dir = test::makeTempDir("movie-png-cancel");
    EXPECT_EQ(exporting::exportMovie(CameraPath::turntable(s.scene.camera, 1.0),
                                     pngSettings(dir + "/frames", 6), s.render,
                                     s.project.toneMapping, [](int done, int) { return done < 2; }),
              exporting::MovieResult::Cancelled);
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(PngSequenceExport, ReplacesAnEarlierSequenceButNoOtherFolder) {
    SmallScene s;
    const std::string dir = test::makeTempDir("movie-png-replace");
    const CameraPath path = CameraPath::turntable(s.scene.camera, 1.0);
    ASSERT_EQ(exporting::exportMovie(path, pngSettings(dir + "/frames", 4), s.render,
                                     s.project.toneMapping),
              exporting::MovieResult::Written);
    ASSERT_EQ(exporting::exportMovie(path, pngSettings(dir + "/frames", 2), s.render,
                                     s.project.toneMapping),
              exporting::MovieResult::Written);
    EXPECT_EQ(test::folderEntriesCount(dir + "/frames"), 2);
    EXPECT_EQ(test::folderEntriesCount(dir), 1);
    fs::create_directories(dir + "/photos");
    test::writeFile(dir + "/photos/holiday.jpg", "x");
    EXPECT_THROW(exporting::exportMovie(path, pngSettings(dir + "/photos", 2), s.render,
                                        s.project.toneMapping),
                 Error);
    EXPECT_EQ(test::readFile(dir + "/photos/holiday.jpg"), "x");
}

// --- screenshots ------------------------------------------------------------------------------

TEST(ScreenshotExport, WritesAPngOfTheRequestedSize) {
    SmallScene s;
    const std::string dir = test::makeTempDir("screenshot");
    for (glm::ivec2 size : {glm::ivec2(64, 64), glm::ivec2(301, 157), glm::ivec2(640, 360)}) {
        const std::string file = dir + "/shot.png";
        exporting::writeScreenshot(s.render, s.scene.camera, size.x, size.y, s.project.toneMapping,
                                   file);
        const Rgba8Image img = readPng(file);
        EXPECT_EQ(img.width, size.x);
        EXPECT_EQ(img.height, size.y);
        EXPECT_EQ(img.rgba[3], 255);  // opaque background by default
    }
    ToneMapping clear = s.project.toneMapping;
    clear.transparentBackground = true;
    exporting::writeScreenshot(s.render, s.scene.camera, 80, 60, clear, dir + "/clear.png");
    const Rgba8Image img = readPng(dir + "/clear.png");
    EXPECT_EQ(img.rgba[3], 0);
    const std::size_t centre = (std::size_t(30) * 80 + 40) * 4;
    EXPECT_GT(img.rgba[centre + 3], 200);         // the head, opaque
    EXPECT_EQ(test::folderEntriesCount(dir), 2);  // no temporary files left
}

}  // namespace
}  // namespace diaphane
