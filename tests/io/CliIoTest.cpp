// diaphane-cli on data from disk: info (text and JSON) and render with PATH, --series,
// --spacing and --labels; failures give one line naming the file and the reason.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "DicomWriter.h"
#include "IoTestUtil.h"
#include "core/Image.h"
#include "support/TestSupport.h"

namespace diaphane::test {
namespace {

using Result = diaphane::test::CommandResult;

// stdout only when quiet (for JSON), else stdout and stderr.
Result run(const std::string& args, bool stdoutOnly = false) {
    return diaphane::test::runCommand(std::string(DIAPHANE_CLI) + " " + args +
                                      (stdoutOnly ? " 2>/dev/null" : " 2>&1"));
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

TEST(CliIo, InfoJsonOfOneVolumeHasGeometry) {
    REQUIRE_DATA(dir, "lidc_idri_0314_ct_subset");
    const Result r = run("info " + quote(dir) + " --json", true);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["dims"], nlohmann::json({512, 512, 48}));
    EXPECT_NEAR(j["spacing"][0].get<double>(), 0.78125, 1e-9);
    EXPECT_NEAR(j["spacing"][2].get<double>(), 1.0, 1e-4);
    EXPECT_EQ(j["type"], "int16");
    EXPECT_EQ(j["range"][0].get<double>(), -1000.0);
    EXPECT_NEAR(j["origin"][2].get<double>(), -567.800049, 1e-5);
    EXPECT_EQ(j["direction"], nlohmann::json({{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}));
    EXPECT_EQ(j["modality"], "CT");
    const Result text = run("info " + quote(dir));
    EXPECT_EQ(text.exitCode, 0);
    EXPECT_NE(text.output.find("dimensions  512 x 512 x 48"), std::string::npos) << text.output;
}

TEST(CliIo, InfoJsonOfSeveralSeriesListsThem) {
    REQUIRE_DATA(dir, "dicom2nifti_tests/failing/sliceorientation/001");
    const Result r = run("info " + quote(dir) + " --json", true);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);
    ASSERT_EQ(j["series"].size(), 2u);
    for (const auto& s : j["series"]) {
        for (const char* key :
             {"uid", "description", "dims", "spacing", "type", "range", "origin", "direction"}) {
            EXPECT_TRUE(s.contains(key)) << key << " in " << s.dump();
        }
        EXPECT_EQ(s["dims"], nlohmann::json({288, 288, 2}));
    }
    EXPECT_NE(j["series"][0]["uid"], j["series"][1]["uid"]);
    // --series picks one.
    const std::string uid = j["series"][1]["uid"];
    const Result one = run("info " + quote(dir) + " --series " + quote(uid) + " --json", true);
    ASSERT_EQ(one.exitCode, 0);
    EXPECT_EQ(nlohmann::json::parse(one.output)["dims"], nlohmann::json({288, 288, 2}));
}

TEST(CliIo, FailuresAreOneLineNamingTheFile) {
    REQUIRE_DATA(dir, "dicom2nifti_tests/failing/notavolume/001");
    struct Case {
        std::string args, path, message;
        int code;
    } cases[] = {
        {"info " + quote(dir), dir, "same position", 1},
        {"info /nonexistent/scan", "/nonexistent/scan", "does not exist", 1},
        {"render " + quote(dir) + " --out /tmp/x.png", dir, "not a volume", 1},
        {"info " + quote(dir) + " --series nope", dir, "no series nope", 1},
        {"render --out /tmp/x.png", "", "no data given", 2},
        {"info " + quote(dir) + " --spacing 1,2", "", "expects X,Y,Z", 2},
    };
    for (const Case& c : cases) {
        const Result r = run(c.args);
        EXPECT_EQ(r.exitCode, c.code) << c.args << " -> " << r.output;
        EXPECT_EQ(lines(r.output), 1) << r.output;
        EXPECT_NE(r.output.find(c.path + (c.path.empty() ? "" : ": ")), std::string::npos)
            << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << " -> " << r.output;
    }
}

TEST(CliIo, RendersADicomSeriesAndASliceStack) {
    REQUIRE_DATA(dir, "lidc_idri_0314_ct_subset");
    const std::string tmp = makeTempDir("cli-io");
    const Result r = run("render " + quote(dir) +
                         " --size 48x32 --threads 2 --elevation 30 --out " + tmp + "/ct.png");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Rgba8Image img = readPng(tmp + "/ct.png");
    EXPECT_EQ(img.width, 48);
    EXPECT_EQ(img.height, 32);
    int lit = 0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
        lit += img.rgba[i] + img.rgba[i + 1] + img.rgba[i + 2] > 60;
    EXPECT_GT(lit, 20);  // bone is visible

    // A slice stack needs its spacing.
    const std::string stack = tmp + "/stack";
    std::filesystem::create_directories(stack);
    std::vector<std::uint8_t> rgb(16 * 16 * 3, 0);
    for (std::size_t p = 0; p < 16 * 16; ++p)
        rgb[3 * p] = 200, rgb[3 * p + 1] = 150, rgb[3 * p + 2] = 100;
    for (int k = 1; k <= 4; ++k)
        writeRgbPng(stack + "/s" + std::to_string(k) + ".png", 16, 16, rgb);
    const Result noSpacing = run("render " + stack + " --size 16x16 --out " + tmp + "/s.png");
    EXPECT_EQ(noSpacing.exitCode, 1);
    EXPECT_NE(noSpacing.output.find("needs its voxel spacing"), std::string::npos)
        << noSpacing.output;
    const Result ok = run("render " + stack + " --spacing 1,1,4 --size 16x16 --threads 1 --out " +
                          tmp + "/s.png");
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    EXPECT_EQ(readPng(tmp + "/s.png").width, 16);
    std::filesystem::remove_all(tmp);
}

TEST(CliIo, RenderWithALabelMap) {
    REQUIRE_DATA(dir, "totalseg_example");
    const std::string tmp = makeTempDir("cli-labels");
    const std::string base = "render " + quote(dir + "/example_ct_dicom_uncompressed_gdcm") +
                             " --size 32x32 --threads 2";
    const Result ok =
        run(base + " --labels " + quote(dir + "/example_seg_dicom.nii.gz") + " --label-table " +
            quote(dir + "/labels_total_ct.tsv") + " --out " + tmp + "/l.png");
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    const Result info = run("info --phantom head --json", true);
    EXPECT_EQ(info.exitCode, 0);
    const Result bad =
        run(base + " --labels " + quote(dir + "/example_seg.nii.gz") + " --out " + tmp + "/l.png");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_EQ(lines(bad.output), 1) << bad.output;
    EXPECT_NE(bad.output.find("example_seg.nii.gz: label map grid"), std::string::npos)
        << bad.output;
    std::filesystem::remove_all(tmp);
}

// A mask opened as the volume is a label map: info says so (text and JSON) and render shows it
// by label, saying so on stderr; --preset renders its values instead.
TEST(CliIo, AMaskOpenedAsTheVolumeIsShownAsLabels) {
    REQUIRE_DATA(dir, "seg3d_tooth_and_masks");
    const std::string mask = quote(dir + "/BrainSkull.nrrd");
    const Result info = run("info " + mask);
    ASSERT_EQ(info.exitCode, 0) << info.output;
    EXPECT_NE(info.output.find("label map   2 integer values, piecewise constant"),
              std::string::npos)
        << info.output;
    const Result json = run("info " + mask + " --json", true);
    ASSERT_EQ(json.exitCode, 0) << json.output;
    EXPECT_EQ(nlohmann::json::parse(json.output)["labelMap"]["labels"], 2);
    const std::string tmp = makeTempDir("cli-mask");
    const Result labels = run("render " + mask + " --size 48x48 --threads 2 --method phong --out " +
                              tmp + "/labels.png");
    EXPECT_EQ(labels.exitCode, 0) << labels.output;
    EXPECT_NE(labels.output.find("shown as labels, one colour per label"), std::string::npos)
        << labels.output;
    const Result values = run("render " + mask + " --preset mr-body --size 48x48 --threads 2 " +
                              "--method phong --out " + tmp + "/values.png");
    EXPECT_EQ(values.exitCode, 0) << values.output;
    EXPECT_EQ(values.output.find("shown as labels"), std::string::npos) << values.output;
    std::filesystem::remove_all(tmp);
}

// Slice spacing that varies by a few percent loads with a warning on stderr; more needs
// --resample-spacing, which says what it did.
TEST(CliIo, UnevenSpacingWarnsOrNeedsResampling) {
    const std::string tmp = makeTempDir("cli-spacing");
    auto series = [&](const std::string& folder, const std::vector<double>& z) {
        std::filesystem::create_directories(folder);
        for (std::size_t k = 0; k < z.size(); ++k) {
            DicomSpec s;
            s.rows = s.columns = 8;
            s.position = glm::dvec3(-4, -4, z[k]);
            s.pixels.assign(64, 100);
            writeDicom(folder + "/s" + std::to_string(k) + ".dcm", s);
        }
    };
    series(tmp + "/jitter", {0.0, 5.1, 9.9, 15.05, 20.0, 24.9, 30.0});
    series(tmp + "/drift", {0.0, 4.8, 9.6, 14.4, 19.6, 24.8, 30.0});
    const std::string render = " --size 16x16 --threads 1 --out " + tmp + "/x.png";
    const Result jitter = run("render " + quote(tmp + "/jitter") + render);
    EXPECT_EQ(jitter.exitCode, 0) << jitter.output;
    EXPECT_NE(jitter.output.find("diaphane-cli: warning: slice spacing varies from 4.8 to 5.15 mm"),
              std::string::npos)
        << jitter.output;
    const Result drift = run("render " + quote(tmp + "/drift") + render);
    EXPECT_EQ(drift.exitCode, 1) << drift.output;
    EXPECT_EQ(lines(drift.output), 1) << drift.output;
    EXPECT_NE(drift.output.find("more than the 10% tolerance"), std::string::npos) << drift.output;
    const Result resampled =
        run("render " + quote(tmp + "/drift") + render + " --resample-spacing");
    EXPECT_EQ(resampled.exitCode, 0) << resampled.output;
    EXPECT_NE(resampled.output.find("diaphane-cli: warning: non-uniform slice spacing"),
              std::string::npos)
        << resampled.output;
    EXPECT_NE(resampled.output.find("resampled by linear interpolation to 7 slices"),
              std::string::npos)
        << resampled.output;
    std::filesystem::remove_all(tmp);
}

// A real series with one truncated file: the error names the file; --resample-spacing loads the
// series with a warning that names it.
TEST(CliIo, TruncatedSliceIsNamed) {
    REQUIRE_DATA(dir, "lidc_idri_0314_ct_subset");
    const std::string tmp = makeTempDir("cli-truncated");
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        std::filesystem::copy_file(entry.path(), tmp + "/" + entry.path().filename().string());
    std::filesystem::resize_file(tmp + "/000051.dcm", 100000);
    const Result refused = run("info " + quote(tmp));
    EXPECT_EQ(refused.exitCode, 1) << refused.output;
    EXPECT_EQ(lines(refused.output), 1) << refused.output;
    EXPECT_NE(refused.output.find(tmp + ": 000051.dcm is damaged: truncated"), std::string::npos)
        << refused.output;
    const Result loaded = run("info " + quote(tmp) + " --resample-spacing");
    EXPECT_EQ(loaded.exitCode, 0) << loaded.output;
    EXPECT_NE(loaded.output.find("dimensions  512 x 512 x 48"), std::string::npos) << loaded.output;
    EXPECT_NE(loaded.output.find("warning     000051.dcm is damaged (truncated"), std::string::npos)
        << loaded.output;
    std::filesystem::remove_all(tmp);
}

// Text that is not UTF-8 in the files (a Latin-1 series description, undeclared Latin-1 bytes,
// a Latin-1 NRRD content field and a Latin-1 folder name) comes out as UTF-8 JSON, never as an
// internal error (exit 3).
TEST(CliIo, InfoJsonOfTextInOtherCharacterSets) {
    const std::string tmp = makeTempDir("cli-charset");
    auto series = [&](const std::string& folder, const std::string& charset) {
        std::filesystem::create_directories(folder);
        for (int k = 0; k < 2; ++k) {
            DicomSpec s;
            s.rows = s.columns = 2;
            s.position = glm::dvec3(0, 0, k);
            s.pixels.assign(4, k);
            s.specificCharacterSet = charset;
            s.seriesDescription =
                "Sch\xe4"
                "del";
            s.patientName = "M\xfcller^J\xfcrgen";
            writeDicom(folder + "/s" + std::to_string(k) + ".dcm", s);
        }
    };
    series(tmp + "/latin1", "ISO_IR 100");
    series(tmp + "/undeclared", "");
    for (const char* folder : {"/latin1", "/undeclared"}) {
        const Result r = run("info " + quote(tmp + folder) + " --json", true);
        ASSERT_EQ(r.exitCode, 0) << folder << ": " << r.output;
        const nlohmann::json j = nlohmann::json::parse(r.output);
        EXPECT_EQ(j["seriesDescription"], "Schädel") << folder;
        EXPECT_EQ(j["description"], "Schädel") << folder;
    }
    writeBytes(tmp + "/v.raw", std::vector<std::uint8_t>(8, 7));
    writeText(tmp + "/v.nhdr",
              "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
              "content: Sch\xe4"
              "del\ndata file: v.raw\n\n");
    const Result nrrd = run("info " + quote(tmp + "/v.nhdr") + " --json", true);
    ASSERT_EQ(nrrd.exitCode, 0) << nrrd.output;
    EXPECT_EQ(nlohmann::json::parse(nrrd.output)["seriesDescription"], "Schädel");
    // A slice stack is described by its folder's name.
    const std::string stack = tmp +
                              "/sch\xe4"
                              "del";
    std::filesystem::create_directories(stack);
    for (int k = 0; k < 2; ++k)
        writeRgbPng(stack + "/" + std::to_string(k) + ".png", 2, 2,
                    std::vector<std::uint8_t>(12, 9));
    const Result png = run("info " + quote(stack) + " --spacing 1,1,1 --json", true);
    ASSERT_EQ(png.exitCode, 0) << png.output;
    EXPECT_EQ(nlohmann::json::parse(png.output)["description"], "schädel");
    std::filesystem::remove_all(tmp);
}

}  // namespace
}  // namespace diaphane::test
