#include <gtest/gtest.h>

#include "IoTestUtil.h"
#include "core/Error.h"
#include "core/Presets.h"
#include "io/LabelTable.h"

namespace diaphane::test {
namespace {

TEST(LabelTable, ReadsTsvSlicerAndItkSnapTables) {
    const io::LabelTable tsv = io::LabelTable::parse(
        "key\tname\tr\tg\tb\n1\tspleen\t0.0\t1.0\t0.0\n2\tkidney_right\t0.0\t0.0\t1.0\n", "t.tsv");
    ASSERT_EQ(tsv.entries().size(), 2u);
    EXPECT_EQ(tsv.find(1)->name, "spleen");
    EXPECT_EQ(tsv.find(1)->color, glm::u8vec3(0, 255, 0));
    EXPECT_EQ(tsv.labelOfColor({0, 0, 255}), 2);
    const io::LabelTable slicer = io::LabelTable::parse(
        "# Slicer\n0 background 0 0 0 0\n7 prostate 128 174 128 255\n", "s.txt");
    EXPECT_EQ(slicer.find(7)->color, glm::u8vec3(128, 174, 128));
    const io::LabelTable snap = io::LabelTable::parse(
        "################################################\n"
        "    0     0    0    0        0  0  0    \"Clear Label\"\n"
        "    3   255  255    0        1  1  1    \"Label 3 with spaces\"\n",
        "snap.txt");
    EXPECT_EQ(snap.find(3)->name, "Label 3 with spaces");
    EXPECT_EQ(snap.find(3)->color, glm::u8vec3(255, 255, 0));
    EXPECT_THROW(io::LabelTable::parse("1 a\n1 b\n", "dup.txt"), Error);
    EXPECT_THROW(io::LabelTable::parse("1 a\nx b\n", "bad.txt"), Error);
    EXPECT_THROW(io::LabelTable::parse("1 a 300 0 0\n", "range.txt"), Error);
}

// Names become material names that projects save as JSON: a Latin-1 table reads as UTF-8.
TEST(LabelTable, NamesAreUtf8) {
    const io::LabelTable t = io::LabelTable::parse("1 Gef\xe4\xdf 255 0 0\n2 Herz\n", "t.txt");
    EXPECT_EQ(t.find(1)->name, "Gefäß");
    EXPECT_EQ(t.find(2)->name, "Herz");
    EXPECT_EQ(io::LabelTable::parse("1 Gef\xc3\xa4\xc3\x9f\n", "u.txt").find(1)->name, "Gefäß");
}

TEST(LabelTable, MaterialsCoverOneLabelEach) {
    const io::LabelTable t = io::LabelTable::parse("1 liver 255 0 0\n5 bone 255 255 255\n", "t");
    const auto m = t.materials({0, 1, 5, 9});
    ASSERT_EQ(m.size(), 3u);  // background 0 gets none
    EXPECT_EQ(m[0].name, "liver");
    EXPECT_FLOAT_EQ(m[0].membership(1.0), 1.0f);
    EXPECT_FLOAT_EQ(m[0].membership(2.0), 0.0f);
    EXPECT_FLOAT_EQ(m[1].membership(5.0), 1.0f);
    EXPECT_FLOAT_EQ(m[1].membership(4.0), 0.0f);
    EXPECT_EQ(m[2].name, "label 9");  // not in the table: numbered
    EXPECT_NEAR(m[0].color.r, 1.0f, 1e-6);
    EXPECT_NEAR(m[0].color.g, 0.0f, 1e-6);
    EXPECT_NE(io::LabelTable::generatedColor(1), io::LabelTable::generatedColor(2));
}

TEST(Presets, ChooseByModalityAndData) {
    Volume ct(glm::ivec3(8), ScalarType::Int16);
    ct.setScalar(0, 0, 0, -1000.0f);
    ct.setScalar(1, 0, 0, 1200.0f);
    EXPECT_EQ(choosePreset(ct, "CT"), "ct-bone");
    EXPECT_EQ(choosePreset(ct, ""), "ct-bone");  // HU-like without a modality
    EXPECT_EQ(choosePreset(ct, "MR"), "mr-body");
    EXPECT_EQ(choosePreset(ct, "MR", true), "mr-brain");
    EXPECT_EQ(choosePreset(ct, "PT"), "pet");
    Volume rgb(glm::ivec3(8), ScalarType::RGB8);
    EXPECT_EQ(choosePreset(rgb, ""), "color");
    Volume u8(glm::ivec3(8), ScalarType::UInt8);
    EXPECT_EQ(choosePreset(u8, ""), "scalar");
    for (const std::string& name : presetNames())
        EXPECT_FALSE(presetMaterials(name, ct).empty()) << name;
    EXPECT_THROW(presetMaterials("nope", ct), Error);
    // A preset that does not fit the data says why (issue 18: --preset color on a CT was taken).
    for (const std::string& name : presetNames()) {
        EXPECT_EQ(presetMismatch(name, rgb, "").empty(), name == "color") << name;
        EXPECT_EQ(presetMismatch(name, ct, "CT").empty(), name != "color") << name;
    }
    EXPECT_NE(presetMismatch("color", ct, "CT").find("for colour (RGB) data"), std::string::npos);
    EXPECT_NE(presetMismatch("ct-bone", rgb, "").find("use color"), std::string::npos);
    EXPECT_NE(presetMismatch("ct-lung", ct, "MR").find("this series is MR"), std::string::npos);
    EXPECT_NE(presetMismatch("ct-bone", u8, "").find("never reach air"), std::string::npos);
    EXPECT_EQ(presetMismatch("ct-bone", ct, ""), "") << "HU-like values without a modality";
    EXPECT_EQ(presetMismatch("mr-brain", ct, "CT"), "") << "histogram presets fit any scalar data";
    EXPECT_NE(presetMismatch("ct-skin", ct, "PT").find("this series is PET"), std::string::npos);
    EXPECT_EQ(presetMismatch("scalar", u8, ""), "");
    // CT bone is opaque, soft tissue faint.
    const auto bone = presetMaterials("ct-bone", ct);
    float boneOpacity = 0, softOpacity = 1;
    for (const Material& m : bone) {
        if (m.membership(1000.0) > 0.9f) boneOpacity = m.opacity;
        if (m.membership(40.0) > 0.9f) softOpacity = m.opacity;
    }
    EXPECT_GT(boneOpacity, 0.5f);
    EXPECT_LT(softOpacity, 0.05f);
}

TEST(Presets, HistogramPresetsSeparateForegroundFromBackground) {
    // Half background at 10, half foreground at 200: Otsu splits between them.
    Volume v(glm::ivec3(16, 16, 16), ScalarType::UInt16);
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i) v.setScalar(i, j, k, i < 8 ? 10.0f : 200.0f);
    const double t = otsuThreshold(v);
    EXPECT_GT(t, 10.0);
    EXPECT_LE(t, 200.0);
    for (const char* preset : {"mr-brain", "mr-body", "pet", "scalar"}) {
        float background = 0, foreground = 0;
        for (const Material& m : presetMaterials(preset, v)) {
            background = std::max(background, m.membership(10.0));
            foreground = std::max(foreground, m.membership(200.0));
        }
        EXPECT_LT(background, 0.01f) << preset;
        EXPECT_GT(foreground, 0.5f) << preset;
    }
}

}  // namespace
}  // namespace diaphane::test
