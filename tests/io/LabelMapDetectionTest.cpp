// A label map opened as the main volume (issue 17): a file of a few non-negative integers that
// is piecewise constant, or whose header names a label map, becomes a label scene, one
// material per label; images, also integer ones with few values, stay scalar.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "IoTestUtil.h"
#include "core/Material.h"
#include "io/LabelMapDetection.h"
#include "io/SceneBuilder.h"

namespace diaphane {
namespace {

using test::load;

class LabelMapDetection : public test::TempDirTest {
protected:
    LabelMapDetection() : TempDirTest("label-detect") {}

    // A 24^3 uint8 NRRD; value(i, j, k) gives each voxel.
    template <typename F>
    std::string nrrd(const std::string& name, F value, const std::string& extra = "") {
        std::vector<std::uint8_t> bytes;
        for (int k = 0; k < kN; ++k)
            for (int j = 0; j < kN; ++j)
                for (int i = 0; i < kN; ++i) bytes.push_back(std::uint8_t(value(i, j, k)));
        const std::string file = path(name);
        std::string header =
            "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 24 24 24\n"
            "spacings: 1 1 1\nencoding: raw\n" +
            extra + "\n";
        std::vector<std::uint8_t> all(header.begin(), header.end());
        all.insert(all.end(), bytes.begin(), bytes.end());
        test::writeBytes(file, all);
        return file;
    }

    static constexpr int kN = 24;
};

// Three nested shells labelled 0 (outside), 1, 2 and 5.
int shells(int i, int j, int k) {
    const double r =
        std::sqrt(double((i - 12) * (i - 12) + (j - 12) * (j - 12) + (k - 12) * (k - 12)));
    return r < 4 ? 5 : r < 7 ? 2 : r < 10 ? 1 : 0;
}

TEST_F(LabelMapDetection, APiecewiseConstantFileOfFewIntegersIsShownAsLabels) {
    const io::LoadedVolume loaded = load(nrrd("shells.nrrd", shells));
    const io::LabelMapEvidence e = io::detectLabelMap(loaded);
    EXPECT_TRUE(e.isLabelMap);
    EXPECT_EQ(e.labels, 4);
    EXPECT_NE(e.reason.find("4 integer values, piecewise constant"), std::string::npos) << e.reason;
    const io::BuiltScene built = io::buildScene(loaded);
    EXPECT_EQ(built.labelMapReason, e.reason);
    EXPECT_TRUE(built.scene.volume->labelMap);
    EXPECT_TRUE(built.preset.empty());
    ASSERT_EQ(built.scene.materials.size(), 3u) << "one material per label, background none";
    EXPECT_NE(built.scene.materials[0].color, built.scene.materials[1].color);
    // A preset asked for, or asScalar, shows the values.
    EXPECT_TRUE(io::buildScene(loaded, {}, true).labelMapReason.empty());
    EXPECT_FALSE(io::buildScene(loaded, {}, true).scene.volume->labelMap);
    EXPECT_FALSE(io::buildScene(loaded, "mr-body").scene.volume->labelMap);
}

TEST_F(LabelMapDetection, ImagesStayScalar) {
    // Texture: almost every neighbour differs (60 values, an 8-bit image's noise).
    auto textured = [](int i, int j, int k) {
        return shells(i, j, k) ? 120 + (i * 7 + j * 3 + k) % 60 : 3 + (i + j) % 2;
    };
    EXPECT_FALSE(io::detectLabelMap(load(nrrd("textured.nrrd", textured))).isLabelMap);
    EXPECT_FALSE(io::buildScene(load(nrrd("textured2.nrrd", textured))).scene.volume->labelMap);
    // The same over a constant background that is not 0: the background is the commonest value.
    auto onGrey = [](int i, int j, int k) { return shells(i, j, k) ? 120 + (i * 7 + j) % 60 : 3; };
    EXPECT_FALSE(io::detectLabelMap(load(nrrd("on-grey.nrrd", onGrey))).isLabelMap);
    // More than 256 values cannot be labels, however smooth (a 16-bit ramp).
    const std::string ramp = path("ramp.nrrd");
    std::string header =
        "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 24 24 24\n"
        "spacings: 1 1 1\nendian: little\nencoding: raw\n\n";
    std::vector<std::uint8_t> all(header.begin(), header.end());
    for (int v = 0; v < kN * kN * kN; ++v) {
        const int value = v / 16;  // runs of 16 equal values: piecewise constant, 864 values
        all.push_back(std::uint8_t(value & 0xff));
        all.push_back(std::uint8_t(value >> 8));
    }
    test::writeBytes(ramp, all);
    EXPECT_FALSE(io::detectLabelMap(load(ramp)).isLabelMap);
}

TEST_F(LabelMapDetection, AHeaderThatNamesALabelMapIsEnough) {
    // Textured values, but the file says it holds labels.
    auto speckled = [](int i, int j, int k) { return (i * 7 + j * 3 + k) % 9; };
    EXPECT_FALSE(io::detectLabelMap(load(nrrd("speckled.nrrd", speckled))).isLabelMap);
    const io::LabelMapEvidence named =
        io::detectLabelMap(load(nrrd("speckled_seg.nrrd", speckled)));
    EXPECT_TRUE(named.isLabelMap);
    EXPECT_NE(named.reason.find("named a label map"), std::string::npos) << named.reason;
    EXPECT_TRUE(io::detectLabelMap(load(nrrd("speckled2.nrrd", speckled, "content: label map\n")))
                    .isLabelMap);
}

// The real masks and label maps of ../shared/data, opened as the main volume.
TEST(LabelMapDetectionData, Seg3dMasksAndTotalSegmentatorMapsAreLabels) {
    REQUIRE_DATA(seg3d, "seg3d_tooth_and_masks");
    REQUIRE_DATA(totalseg, "totalseg_example");
    for (const std::string file :
         {seg3d + "/BrainSkull.nrrd", seg3d + "/Skull.nrrd", totalseg + "/example_seg.nii.gz",
          totalseg + "/example_seg_dicom.nii.gz"}) {
        const io::BuiltScene built = io::buildScene(load(file));
        EXPECT_TRUE(built.scene.volume->labelMap) << file;
        EXPECT_FALSE(built.labelMapReason.empty()) << file;
        EXPECT_FALSE(built.scene.materials.empty()) << file;
        std::printf("[ label map ] %s: %s, %zu materials\n", file.c_str(),
                    built.labelMapReason.c_str(), built.scene.materials.size());
    }
    // Their images are not.
    for (const std::string file : {seg3d + "/tooth.nhdr", totalseg + "/example_ct_sm.nii.gz",
                                   totalseg + "/example_mr_sm.nii.gz"}) {
        EXPECT_FALSE(io::detectLabelMap(load(file)).isLabelMap) << file;
    }
}

// A preset whose materials miss every value of the volume says so, instead of a black view
// without a word: the gantry-tilted dicom2nifti CT is noise from -1024 to -770 HU, no bone.
TEST(PresetShowsNothing, SaysWhyTheViewIsEmpty) {
    Volume v(glm::ivec3(4), ScalarType::Int16);
    for (int i = 0; i < 64; ++i) v.setScalar(i % 4, (i / 4) % 4, i / 16, float(-1024 + 4 * i));
    const std::vector<Material> bone = {
        makeMaterial("bone", 200, 3000, 50, 0.5f, glm::vec3(1), 0.9f, 1.4f)};
    const std::string why = io::presetShowsNothing(v, bone, "ct-bone");
    EXPECT_NE(why.find("preset ct-bone shows nothing of this volume: its values lie in -1024 .. "
                       "-772, outside every material (bone 200 .. 3000)"),
              std::string::npos)
        << why;
    const std::vector<Material> air = {
        makeMaterial("air", -1100, -900, 0, 0.5f, glm::vec3(1), 0.9f, 1.4f)};
    EXPECT_TRUE(io::presetShowsNothing(v, air, "air").empty());
}

TEST(PresetShowsNothing, TheGantryTiltedNoiseSeriesUnderCtBone) {
    REQUIRE_DATA(dir, "dicom2nifti_tests/failing/gantrytilting/001");
    const io::BuiltScene built = io::buildScene(load(dir));
    EXPECT_EQ(built.preset, "ct-bone");
    EXPECT_NE(built.emptyWarning.find("values lie in -1024 .. -770"), std::string::npos)
        << built.emptyWarning;
}

}  // namespace
}  // namespace diaphane
