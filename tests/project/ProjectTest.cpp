// The project file: every setting round-trips exactly, damaged and newer files are refused with
// the file and the reason, missing data is its own error, and saves are atomic even when the
// writing process is killed.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <regex>
#include <thread>

#include "ProjectTestSupport.h"
#include "core/AtomicFile.h"
#include "core/CpuRayCaster.h"
#include "core/Error.h"
#include "core/ProjectDataMissing.h"
#include "core/ProjectScene.h"
#include "support/Preparing.h"
#include "support/TestSupport.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;
using test::readFile;
using test::writeFile;

// --- round trips ------------------------------------------------------------------------------

TEST(ProjectRoundTrip, EverySettingSurvivesSaveAndLoad) {
    const std::string dir = test::makeTempDir("project-roundtrip");
    const Project original = test::everySettingProject(dir);
    const std::string file = dir + "/every.diaphane";
    writeProject(original, file);
    const Project loaded = readProject(file);
    test::expectSameProject(original, loaded);
    // And the JSON: what the loaded project writes is what was written, byte for byte.
    EXPECT_EQ(projectToJson(loaded, file), readFile(file));
}

// Issue 18: a volume without orientation, its axes turned by the user, reopens turned; files
// of format 1 (no "axes") read as the volume was loaded.
TEST(ProjectRoundTrip, TurnedAxesSurviveAndTurnTheVolume) {
    const std::string file = "/nonexistent/axes.diaphane";
    Project p = test::smallPhantomProject(Method::Unlit);
    EXPECT_EQ(projectToJson(p, file).find("\"axes\""), std::string::npos)
        << "untouched axes are not written";
    p.data.axes = VolumeAxes{}.flipped(2);  // superior <-> inferior
    // A fixed exposure with the clip curve, so that the axes alone decide the version.
    p.toneMapping.autoExposure = false;
    p.toneMapping.curve = ToneCurve::Clip;
    const std::string json = projectToJson(p, file);
    EXPECT_NE(json.find("\"axes\": \"LPI\""), std::string::npos) << json;
    const Project q = projectFromJson(json, file);
    EXPECT_EQ(q.data.axes, p.data.axes);

    // The scene's volume lies turned: voxel (0, 0, 0) is mirrored about the centre in z, and
    // the voxels are the loaded volume's own memory.
    const std::shared_ptr<const Volume> loaded = phantomVolume(q.data);
    const Scene scene = sceneFromProject(q, loaded);
    const glm::dvec3 centre = loaded->worldFromVoxel(0.5 * (glm::dvec3(loaded->dims()) - 1.0));
    const glm::dvec3 a = loaded->worldFromVoxel(glm::dvec3(0.0));
    const glm::dvec3 b = scene.volume->worldFromVoxel(glm::dvec3(0.0));
    EXPECT_NEAR(b.x, a.x, 1e-9);
    EXPECT_NEAR(b.y, a.y, 1e-9);
    EXPECT_NEAR(b.z, 2.0 * centre.z - a.z, 1e-9);
    EXPECT_TRUE(scene.volume->sharesVoxelsWith(*loaded));

    // Format 1 had no axes: such a file (the example project is one) reads as loaded, and a
    // project with turned axes is written as version 2.
    const std::string v1 = readFile(test::exampleProjectPath());
    ASSERT_NE(v1.find("\"version\": 1"), std::string::npos);
    EXPECT_TRUE(projectFromJson(v1, file).data.axes.isIdentity());
    EXPECT_NE(json.find("\"version\": 2"), std::string::npos);
    // A bad code names the key.
    std::string bad = json;
    bad.replace(bad.find("\"LPI\""), 5, "\"LPL\"");
    try {
        (void)projectFromJson(bad, file);
        FAIL() << "accepted axes LPL";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("data.axes: expected three letters"),
                  std::string::npos)
            << e.what();
    }
}

// Issue 19: slice views, measurements or a cut make a version-3 file; a project without them
// keeps its lower version, and an older file reads with the slice views' defaults.
TEST(ProjectRoundTrip, SliceViewsMeasurementsAndCutAreVersion3) {
    const std::string file = "/nonexistent/slices.diaphane";
    Project p = test::smallPhantomProject(Method::Unlit);
    // A fixed exposure with the clip curve (automatic exposure alone makes version 3 too).
    p.toneMapping.autoExposure = false;
    p.toneMapping.curve = ToneCurve::Clip;
    std::string json = projectToJson(p, file);
    EXPECT_NE(json.find("\"version\": 1"), std::string::npos) << json;
    EXPECT_EQ(json.find("\"slices\""), std::string::npos);
    for (int change = 0; change < 3; ++change) {
        Project q = p;
        if (change == 0) q.slices.layout = ViewLayout::FourUp;
        if (change == 1) q.measurements.rulers.push_back({});
        if (change == 2) {
            auto cut = std::make_shared<CutMask>(glm::ivec3(3, 2, 2));
            cut->set(2, 1, 1, true);
            q.cut = cut;
        }
        json = projectToJson(q, file);
        EXPECT_NE(json.find("\"version\": 3"), std::string::npos) << change;
        const Project r = projectFromJson(json, file);
        EXPECT_EQ(r.slices, q.slices) << change;
        EXPECT_EQ(r.measurements, q.measurements) << change;
        ASSERT_EQ(bool(r.cut), bool(q.cut)) << change;
        if (q.cut) EXPECT_EQ(*r.cut, *q.cut);
    }
    Project old = p;
    old.data.axes = VolumeAxes{}.flipped(2);
    json = projectToJson(old, file);
    EXPECT_NE(json.find("\"version\": 2"), std::string::npos);
    const Project r = projectFromJson(json, file);
    EXPECT_EQ(r.slices, SliceViewSettings{});
    EXPECT_TRUE(r.measurements.empty());
    EXPECT_FALSE(r.cut);
}

TEST(ProjectRoundTrip, DoublesAndFloatsKeepEveryBit) {
    std::mt19937_64 rng(7);
    const std::string file = "/nonexistent/bits.diaphane";
    for (int i = 0; i < 500; ++i) {
        Project p;
        // Random finite bit patterns (any exponent) where the format allows any number...
        auto anyDouble = [&] {
            for (;;) {
                const std::uint64_t bits = rng();
                double d;
                std::memcpy(&d, &bits, sizeof d);
                if (std::isfinite(d)) return d;
            }
        };
        p.camera.target = {anyDouble(), anyDouble(), anyDouble()};
        p.camera.azimuthDeg = anyDouble();
        // ...and random values in range where it does not.
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        p.camera.distance = std::ldexp(unit(rng), int(rng() % 200) - 100) + 1e-300;
        p.camera.elevationDeg = 180.0 * unit(rng) - 90.0;
        Material m;
        m.lower = anyDouble();
        m.upper = m.lower + std::ldexp(unit(rng), 10);
        if (!std::isfinite(m.upper)) m.upper = m.lower;
        m.opacity = float(unit(rng));
        m.albedo = std::nextafter(float(unit(rng)), 1.0f);
        m.color = {float(unit(rng)), float(unit(rng)), float(unit(rng))};
        p.materials = {m};
        p.toneMapping.exposure = float(std::ldexp(unit(rng), int(rng() % 60) - 30));
        const Project q = projectFromJson(projectToJson(p, file), file);
        ASSERT_EQ(q.camera, p.camera) << projectToJson(p, file);
        ASSERT_EQ(q.materials, p.materials) << projectToJson(p, file);
        ASSERT_EQ(q.toneMapping.exposure, p.toneMapping.exposure);
    }
}

// A modality the user chose for data without one is saved (version 4) and checked on reading;
// data with the inferred modality writes no key.
TEST(ProjectRoundTrip, ChosenModality) {
    const std::string file = "/tmp/modality.diaphane";
    Project p;
    p.data.kind = ProjectDataSource::Kind::Path;
    p.data.path = "/tmp/brain.nii.gz";
    p.toneMapping.autoExposure = false;
    p.toneMapping.curve = ToneCurve::Clip;
    EXPECT_EQ(projectToJson(p, file).find("modality"), std::string::npos);
    p.data.modality = "MR";
    const std::string text = projectToJson(p, file);
    EXPECT_NE(text.find("\"version\": 4"), std::string::npos) << text;
    EXPECT_EQ(projectFromJson(text, file).data.modality, "MR");
    std::string bad = text;
    bad.replace(bad.find("\"MR\""), 4, "\"XR\"");
    try {
        projectFromJson(bad, file);
        ADD_FAILURE() << "an unknown modality was read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("data.modality: unknown modality 'XR'"),
                  std::string::npos)
            << e.what();
    }
}

// The automatic exposure and the tone curve are saved (version 3); a project without them (an
// older one) keeps the fixed exposure and the clip curve it was seen with.
TEST(ProjectRoundTrip, ToneMappingCurveAndAutoExposure) {
    const std::string file = "/tmp/tone.diaphane";
    Project p;
    p.toneMapping.exposure = 0.375f;
    p.toneMapping.autoExposure = true;
    p.toneMapping.curve = ToneCurve::Reinhard;
    const std::string text = projectToJson(p, file);
    EXPECT_NE(text.find("\"version\": 3"), std::string::npos) << text;
    const Project q = projectFromJson(text, file);
    EXPECT_EQ(q.toneMapping, p.toneMapping);

    p.toneMapping.autoExposure = false;
    p.toneMapping.curve = ToneCurve::Clip;
    const std::string legacy = projectToJson(p, file);
    EXPECT_NE(legacy.find("\"version\": 1"), std::string::npos) << legacy;
    EXPECT_EQ(legacy.find("curve"), std::string::npos) << legacy;
    const Project old = projectFromJson(legacy, file);
    EXPECT_FALSE(old.toneMapping.autoExposure);
    EXPECT_EQ(old.toneMapping.curve, ToneCurve::Clip);
    EXPECT_EQ(old.toneMapping.exposure, 0.375f);

    std::string bad = text;
    bad.replace(bad.find("\"reinhard\""), 10, "\"filmic\"");
    try {
        projectFromJson(bad, file);
        ADD_FAILURE() << "an unknown curve was read";
    } catch (const Error& e) {
        EXPECT_NE(
            std::string(e.what()).find(
                "toneMapping.curve: unknown curve 'filmic' (expected clip, aces or reinhard)"),
            std::string::npos)
            << e.what();
    }
}

TEST(ProjectRoundTrip, FloatsAreWrittenWithTheirShortDigits) {
    // 0.1f is written "0.1", not 0.10000000149011612: the file stays readable by hand.
    Project p;
    p.toneMapping.exposure = 0.1f;
    const std::string text = projectToJson(p, "/tmp/x.diaphane");
    EXPECT_NE(text.find("\"exposure\": 0.1,"), std::string::npos) << text;
}

TEST(ProjectRoundTrip, RenderedImagesAreIdentical) {
    const std::string dir = test::makeTempDir("project-render");
    for (Method method : {Method::Phong, Method::Shadow, Method::Templates}) {
        Project p = test::smallPhantomProject(method);
        p.settings.clipping.planeEnabled = true;
        p.settings.clipping.planeNormal = {0.3, -1.0, 0.2};
        p.settings.stepFactor = 0.7;
        p.lighting.ambient = glm::vec3(0.2f, 0.15f, 0.1f);
        const std::string file = dir + "/render.diaphane";
        writeProject(p, file);
        const Project q = readProject(file);
        const Scene a = sceneFromProject(p, ProjectVolumeLoader{});
        const Scene b = sceneFromProject(q, ProjectVolumeLoader{});
        const Image ia = test::PreparingCaster(a).render(a.camera, 40, 32, p.settings);
        const Image ib = test::PreparingCaster(b).render(b.camera, 40, 32, q.settings);
        EXPECT_EQ(test::maxDifference(ia, ib), 0.0) << methodName(method);
        // Not a blank image: the comparison shows something.
        double sum = 0.0;
        for (const glm::vec4& px : ia.pixels()) sum += px.a;
        EXPECT_GT(sum, 40.0) << methodName(method);
    }
}

TEST(ProjectRoundTrip, TheExampleProjectReadsAndRewritesUnchanged) {
    const std::string file = test::exampleProjectPath();
    const Project p = readProject(file);
    EXPECT_EQ(p.data.kind, ProjectDataSource::Kind::Phantom);
    EXPECT_EQ(p.data.phantom, "head");
    EXPECT_EQ(p.settings.method, Method::Templates);
    EXPECT_EQ(projectToJson(p, file), readFile(file));
}

TEST(ProjectRoundTrip, SceneFromProjectIsTheInverseOfProjectFromScene) {
    const Project p = test::smallPhantomProject(Method::Templates);
    const Scene s = sceneFromProject(p, ProjectVolumeLoader{});
    ASSERT_TRUE(s.volume);
    EXPECT_EQ(s.volume->dims().x > 0, true);
    const Project q = projectFromScene(s, p.settings, p.toneMapping, p.data, p.pathTrace);
    test::expectSameProject(p, q);
}

// --- paths ---------------------------------------------------------------------------------

TEST(ProjectPaths, AreRelativeToTheProjectWithAnAbsoluteFallback) {
    const std::string root = test::makeTempDir("project-paths");
    const Project p = test::everySettingProject(root + "/study");
    fs::create_directories(root + "/study/projects");
    const std::string file = root + "/study/projects/a.diaphane";
    writeProject(p, file);
    const std::string text = readFile(file);
    EXPECT_NE(text.find("\"path\": \"../ct\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"absolutePath\": \"" + root + "/study/ct\""), std::string::npos);

    // Moved with its data: the relative path wins.
    fs::rename(root + "/study", root + "/moved");
    const Project moved = readProject(root + "/moved/projects/a.diaphane");
    EXPECT_EQ(moved.data.path, root + "/moved/ct");
    EXPECT_EQ(moved.data.labelsPath, root + "/moved/labels.nrrd");

    // Copied alone, with the data back where it was: the absolute path is the fallback.
    fs::rename(root + "/moved", root + "/study");
    fs::create_directories(root + "/elsewhere");
    fs::copy_file(root + "/study/projects/a.diaphane", root + "/elsewhere/a.diaphane");
    const Project alone = readProject(root + "/elsewhere/a.diaphane");
    EXPECT_EQ(alone.data.path, root + "/study/ct");
}

TEST(ProjectPaths, MissingDataIsItsOwnErrorAndCarriesTheProject) {
    const std::string root = test::makeTempDir("project-missing");
    const Project p = test::everySettingProject(root + "/data");
    const std::string file = root + "/a.diaphane";
    writeProject(p, file);
    fs::remove_all(root + "/data/ct");
    try {
        (void)readProject(file);
        FAIL() << "no error for missing data";
    } catch (const ProjectDataMissing& e) {
        EXPECT_EQ(e.subject(), file);
        EXPECT_EQ(e.role(), ProjectDataMissing::Role::Data);
        EXPECT_EQ(e.missingPath(), root + "/data/ct");
        EXPECT_NE(std::string(e.what()).find("was not found"), std::string::npos);
        // Everything else is there, so the application can locate the data and go on.
        Project found = e.project();
        found.data.path = p.data.path;
        test::expectSameProject(p, found);
        // The scene cannot be built either: the same error, before any loader runs.
        bool loaderRan = false;
        EXPECT_THROW(sceneFromProject(e.project(),
                                      [&](const ProjectDataSource&) {
                                          loaderRan = true;
                                          return std::shared_ptr<const Volume>();
                                      }),
                     ProjectDataMissing);
        EXPECT_FALSE(loaderRan);
    }
    fs::create_directories(root + "/data/ct");
    fs::remove(root + "/data/labels.nrrd");
    try {
        (void)readProject(file);
        FAIL() << "no error for a missing label map";
    } catch (const ProjectDataMissing& e) {
        EXPECT_EQ(e.role(), ProjectDataMissing::Role::Labels);
    }
}

// --- rejected files --------------------------------------------------------------------------

// Reading file must throw a plain Error (not missing data) naming the file, whose reason holds
// `reason`; the file must be unchanged and `current` untouched.
void expectRejected(const std::string& file, const std::string& reason) {
    const std::string before = readFile(file);
    Project current = test::smallPhantomProject(Method::Shadow);
    const Project copy = current;
    try {
        current = readProject(file);
        ADD_FAILURE() << "accepted: " << before.substr(0, 200);
    } catch (const ProjectDataMissing& e) {
        ADD_FAILURE() << "missing data instead of a rejection: " << e.what();
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), file);
        EXPECT_NE(e.reason().find(reason), std::string::npos)
            << "reason: " << e.reason() << "\nexpected: " << reason;
        EXPECT_EQ(std::string(e.what()).rfind(file + ": ", 0), 0u);
    }
    test::expectSameProject(current, copy);
    EXPECT_EQ(readFile(file), before);
}

TEST(ProjectRejects, TruncatedFilesAtEveryLength) {
    const std::string dir = test::makeTempDir("project-truncated");
    const std::string text = readFile(test::exampleProjectPath());
    ASSERT_GT(text.size(), 1000u);
    const std::string file = dir + "/t.diaphane";
    // Every cut short of the final "}\n" leaves JSON that does not parse.
    for (std::size_t n = 0; n + 2 < text.size(); n += 13) {
        writeFile(file, text.substr(0, n));
        expectRejected(file, n == 0 ? "empty" : "not valid JSON");
    }
}

TEST(ProjectRejects, CorruptFiles) {
    const std::string dir = test::makeTempDir("project-corrupt");
    const std::string file = dir + "/c.diaphane";
    const std::string text = readFile(test::exampleProjectPath());
    std::string flipped = text;
    flipped[flipped.find("\"materials\"") + 3] = '\x01';
    const struct {
        std::string bytes;
        const char* reason;
    } cases[] = {
        {std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "not valid JSON"},
        {"garbage", "not valid JSON"},
        {flipped, "not valid JSON"},
        {text + "}", "not valid JSON"},
        {"[1, 2, 3]", "expected an object"},
        {"{\"format\": \"something-else\", \"version\": 1}", "not a Diaphane project"},
        {"{\"version\": 1}", "not a Diaphane project"},
    };
    for (const auto& c : cases) {
        writeFile(file, c.bytes);
        expectRejected(file, c.reason);
    }
}

TEST(ProjectRejects, NewerVersions) {
    const std::string dir = test::makeTempDir("project-newer");
    const std::string file = dir + "/n.diaphane";
    std::string text = readFile(test::exampleProjectPath());
    const std::string v1 = "\"version\": 1,";
    ASSERT_NE(text.find(v1), std::string::npos);
    // A newer file may hold keys this version does not know: the version is what is reported.
    const int newer = Project::kFormatVersion + 1;
    text.replace(text.find(v1), v1.size(),
                 "\"version\": " + std::to_string(newer) + ", \"hologram\": {\"depth\": 3},");
    writeFile(file, text);
    expectRejected(file, "written by a newer Diaphane (project format version " +
                             std::to_string(newer) + "; this version reads up to " +
                             std::to_string(Project::kFormatVersion) + ")");
}

TEST(ProjectRejects, BadValuesNamingTheKey) {
    const std::string dir = test::makeTempDir("project-bad");
    const std::string file = dir + "/b.diaphane";
    const std::string text = readFile(test::exampleProjectPath());
    const struct {
        const char* from;
        const char* to;
        const char* reason;
    } cases[] = {
        {"\"opacity\": 0.35", "\"opacity\": 1.5",
         "materials[0].opacity: expected a number in [0, 1], got 1.5"},
        {"\"opacity\": 0.35", "\"opacity\": \"high\"", "materials[0].opacity: expected"},
        {"\"distance\": 530.0", "\"distance\": -1", "camera.distance: expected a number > 0"},
        {"\"distance\": 530.0", "\"distance\": 1e999", "number overflow parsing '1e999'"},
        {"\"elevationDeg\": 12.0", "\"elevationDeg\": 95", "camera.elevationDeg"},
        {"\"method\": \"templates\"", "\"method\": \"raytrace\"", "unknown method 'raytrace'"},
        {"\"phantom\": \"head\"", "\"phantom\": \"foot\"", "unknown phantom 'foot'"},
        {"\"size\": 96", "\"size\": 2", "data.size: expected an integer in [4, 1024]"},
        {"\"count\": 8", "\"count\": 0", "materials[0].templates.count"},
        {"\"count\": 8", "\"count\": 2.5", "materials[0].templates.count"},
        {"\"type\": \"directional\"", "\"type\": \"laser\"", "unknown light type 'laser'"},
        {"\"direction\": [", "\"direction\": [0, 0, 0], \"x\": [",
         "lighting.lights[0].direction: expected a non-zero direction"},
        {"\"downsample\": 1", "\"downsample\": 3", "render.lightVolume.downsample"},
        {"\"normal\": [0.0, 0.0, 1.0]", "\"normal\": [0, 0, 0]", "clipping.plane.normal"},
        {"\"min\": [null, null, null],\n      \"max\": [null, null, null]",
         "\"min\": [10, null, null],\n      \"max\": [0, null, null]",
         "clipping.crop.max: the box's max is below its min"},
        {"\"jitter\": true", "\"jitter\": 1", "render.jitter: expected true or false"},
        {"\"jitter\": true", "\"jittr\": true", "render: unknown key 'jittr'"},
        {"\"lower\": 170.0", "\"lower\": 300.0", "materials[0].upper"},
        {"\"exposure\": 1.0", "\"exposure\": -2", "toneMapping.exposure"},
        {"\"version\": 1", "\"version\": 0", "version: expected a positive integer"},
        {"\"version\": 1", "\"version\": \"1\"", "version: expected a positive integer"},
    };
    for (const auto& c : cases) {
        std::string bad = text;
        const auto at = bad.find(c.from);
        ASSERT_NE(at, std::string::npos) << c.from;
        bad.replace(at, std::strlen(c.from), c.to);
        writeFile(file, bad);
        SCOPED_TRACE(c.to);
        expectRejected(file, c.reason);
    }
}

TEST(ProjectRejects, FoldersAndAbsentFiles) {
    const std::string dir = test::makeTempDir("project-absent");
    EXPECT_THROW(readProject(dir), Error);
    try {
        (void)readProject(dir + "/none.diaphane");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), dir + "/none.diaphane");
        EXPECT_NE(e.reason().find("cannot be read"), std::string::npos) << e.reason();
    }
}

// --- atomic save ------------------------------------------------------------------------------

// A project of about `megabytes` MB (a long opacity curve), to make writes take a while.
Project largeProject(int megabytes) {
    Project p = test::smallPhantomProject(Method::Phong);
    std::vector<OpacityPoint> points;
    const int n = megabytes * 1000000 / 60;
    for (int i = 0; i < n; ++i) points.push_back({i * 0.001 + 1.0 / 3.0, float(i % 1000) / 999});
    p.transferFunction.setOpacityPoints(std::move(points));
    return p;
}

std::vector<std::string> folderEntries(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    return names;
}

TEST(ProjectSave, FailuresKeepThePreviousFile) {
    const std::string dir = test::makeTempDir("project-fail");
    const std::string file = dir + "/p.diaphane";
    writeProject(test::smallPhantomProject(Method::Phong), file);
    const std::string before = readFile(file);

    // A value that could not be read back is refused before anything is written.
    Project nan = test::smallPhantomProject(Method::Phong);
    nan.camera.distance = std::nan("");
    try {
        writeProject(nan, file);
        FAIL() << "saved a NaN";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), file);
        EXPECT_NE(e.reason().find("cannot be saved"), std::string::npos) << e.reason();
    }
    EXPECT_EQ(readFile(file), before);

    // No folder to write into.
    EXPECT_THROW(writeProject(test::smallPhantomProject(Method::Phong), dir + "/no/p.diaphane"),
                 Error);

    // The rename fails (the target is a folder with something in it): the temporary file goes.
    fs::create_directories(dir + "/busy.diaphane/x");
    EXPECT_THROW(writeProject(test::smallPhantomProject(Method::Phong), dir + "/busy.diaphane"),
                 Error);
    std::vector<std::string> entries = folderEntries(dir);
    std::sort(entries.begin(), entries.end());
    EXPECT_EQ(entries, (std::vector<std::string>{"busy.diaphane", "p.diaphane"}));
    EXPECT_EQ(readFile(file), before);
}

TEST(ProjectSave, KeepsThePermissionsOfTheFileItReplaces) {
    const std::string dir = test::makeTempDir("project-mode");
    const std::string file = dir + "/p.diaphane";
    writeProject(test::smallPhantomProject(Method::Phong), file);
    fs::permissions(file, fs::perms(0640));
    writeProject(test::smallPhantomProject(Method::Shadow), file);
    EXPECT_EQ(fs::status(file).permissions() & fs::perms::all, fs::perms(0640));
}

// Forks a child that runs `work`; SIGKILLs it once ready() holds (polled) and returns whether
// it was killed rather than finished.
template <class Work, class Ready>
bool killChildWhen(Work work, Ready ready) {
    const pid_t pid = fork();
    if (pid == 0) {
        work();
        _exit(0);
    }
    bool killed = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
        if (ready()) {
            kill(pid, SIGKILL);
            killed = true;
            break;
        }
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) return false;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return killed && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

TEST(ProjectSave, KillingTheWriterMidWriteKeepsThePreviousFile) {
    const std::string dir = test::makeTempDir("project-kill");
    const std::string file = dir + "/p.diaphane";
    writeProject(test::smallPhantomProject(Method::Phong), file);
    const std::string before = readFile(file);
    // Built before forking: the child must not start threads (a forked child has only one).
    const Project bigProject = largeProject(1);
    const std::string big = projectToJson(bigProject, file);

    // The child writes the new project slowly, 64 KB at a time, the way writeProject does
    // (AtomicFile); it is killed when half of it is on disk.
    auto temporaryHalfWritten = [&] {
        for (const std::string& name : folderEntries(dir)) {
            if (name.rfind(".p.diaphane.", 0) == 0 &&
                fs::file_size(dir + "/" + name) > big.size() / 2) {
                return true;
            }
        }
        return false;
    };
    ASSERT_TRUE(killChildWhen(
        [&] {
            AtomicFile f(file);
            for (std::size_t at = 0; at < big.size(); at += 65536) {
                f.write(std::string_view(big).substr(at, 65536));
                usleep(2000);
            }
            f.commit();
        },
        temporaryHalfWritten));
    EXPECT_EQ(readFile(file), before);
    EXPECT_NO_THROW(readProject(file));

    // writeProject itself, killed at different moments of repeated saves: the file is always
    // either the old project or the whole new one.
    // Kill at fractions and multiples of the time one save takes here.
    const auto t0 = std::chrono::steady_clock::now();
    writeProject(bigProject, dir + "/timing.diaphane");
    const auto saveTime = std::chrono::steady_clock::now() - t0;
    int sawNew = 0;
    for (double fraction : {0.2, 0.6, 1.0, 1.6, 2.5}) {
        const auto delay =
            std::chrono::duration_cast<std::chrono::microseconds>(saveTime * fraction);
        const auto start = std::chrono::steady_clock::now();
        killChildWhen(
            [&] {
                for (;;) writeProject(bigProject, file);
            },
            [&] { return std::chrono::steady_clock::now() - start > delay; });
        const std::string now = readFile(file);
        EXPECT_TRUE(now == before || now == big)
            << "a mixed file after " << delay.count() << " us (" << now.size() << " bytes)";
        EXPECT_NO_THROW(readProject(file));
        sawNew += now == big;
    }
    // The later kills come after a save completed: the kills landed at different stages.
    EXPECT_GT(sawNew, 0);
}

// --- the model ---------------------------------------------------------------------------------

// The number of fields of an aggregate: the most initializers T{...} takes (each Any converts to
// any member type, so no brace elision happens).
struct Any {
    template <class T>
    operator T() const;
};
template <class T, class... A>
constexpr std::size_t fieldCount() {
    if constexpr (requires { T{A{}..., Any{}}; }) {
        return fieldCount<T, A..., Any>();
    } else {
        return sizeof...(A);
    }
}

// A field added to the model must be saved too: when one of these fails, write and read the
// new field in core/src/Project.cpp, document it in docs/PROJECT_FORMAT.md, set it in
// everySettingProject and compare it in expectSameProject, then update the count here.
TEST(ProjectModel, EveryFieldOfTheSavedStructsIsKnown) {
    EXPECT_EQ(fieldCount<RenderSettings>(), 16u) << "RenderSettings";
    EXPECT_EQ(fieldCount<LightVolumeOptions>(), 3u) << "LightVolumeOptions";
    EXPECT_EQ(fieldCount<FluenceSettings>(), 6u) << "FluenceSettings";
    EXPECT_EQ(fieldCount<Clipping>(), 6u) << "Clipping";
    EXPECT_EQ(fieldCount<Material>(), 10u) << "Material";
    EXPECT_EQ(fieldCount<TemplateSettings>(), 5u) << "TemplateSettings";
    EXPECT_EQ(fieldCount<Light>(), 5u) << "Light";
    EXPECT_EQ(fieldCount<Lighting>(), 2u) << "Lighting";
    EXPECT_EQ(fieldCount<Camera>(), 7u) << "Camera";
    EXPECT_EQ(fieldCount<OpacityPoint>(), 2u) << "OpacityPoint";
    EXPECT_EQ(fieldCount<ColorStop>(), 2u) << "ColorStop";
    EXPECT_EQ(fieldCount<ToneMapping>(), 5u) << "ToneMapping";
    EXPECT_EQ(fieldCount<PathTraceSettings>(), 8u) << "PathTraceSettings";
    EXPECT_EQ(fieldCount<ProjectDataSource>(), 16u)
        << "ProjectDataSource";  // + pacs, axes, modality
    EXPECT_EQ(fieldCount<ProjectDataSource::PacsOrigin>(), 3u) << "PacsOrigin";
    EXPECT_EQ(fieldCount<SliceViewSettings>(), 11u) << "SliceViewSettings";
    EXPECT_EQ(fieldCount<SliceViewState>(), 2u) << "SliceViewState";
    EXPECT_EQ(fieldCount<WindowLevel>(), 2u) << "WindowLevel";
    EXPECT_EQ(fieldCount<Ruler>(), 3u) << "Ruler";
    EXPECT_EQ(fieldCount<Roi>(), 4u) << "Roi";
}

// --- the document -----------------------------------------------------------------------------

// Every key the writer emits is documented in docs/PROJECT_FORMAT.md (as `key`).
TEST(ProjectFormatDoc, NamesEveryKey) {
    const std::string doc = readFile(std::string(DIAPHANE_SOURCE_DIR) + "/docs/PROJECT_FORMAT.md");
    ASSERT_FALSE(doc.empty());
    const std::string dir = test::makeTempDir("project-doc");
    std::string json = projectToJson(test::everySettingProject(dir), dir + "/p.diaphane") +
                       projectToJson(test::smallPhantomProject(Method::Phong), dir + "/q.diaphane");
    const std::regex key("\"([A-Za-z]+)\": ");
    std::set<std::string> keys;
    for (auto it = std::sregex_iterator(json.begin(), json.end(), key);
         it != std::sregex_iterator(); ++it) {
        keys.insert((*it)[1]);
    }
    EXPECT_GT(keys.size(), 60u);
    for (const std::string& k : keys) {
        EXPECT_NE(doc.find("`" + k + "`"), std::string::npos) << "undocumented key " << k;
    }
}

}  // namespace
}  // namespace diaphane
