// The modality of files that do not carry one (NIfTI, NRRD, MetaImage), inferred from header
// hints and values, and the preset chosen from it: on generated CT-, MR- and PET-like volumes,
// and on the real files of ../shared/data.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "IoTestUtil.h"
#include "core/ModalityInference.h"
#include "core/Presets.h"
#include "io/SceneBuilder.h"

namespace diaphane::test {
namespace {

// A 40 mm ball of `inside` in `outside`, with a core of `core`, 1 mm voxels.
Volume ball(ScalarType type, float outside, float inside, float core, int n = 40) {
    Volume v(glm::ivec3(n), type);
    const glm::vec3 c(0.5f * float(n));
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const float r = glm::length(glm::vec3(i, j, k) + 0.5f - c) / (0.5f * float(n));
                v.setScalar(i, j, k, r > 0.9f ? outside : r < 0.3f ? core : inside);
            }
    return v;
}

// Adds a deterministic ripple (fractions for float data, whole steps for integer data).
void ripple(Volume& v, float amplitude) {
    const glm::ivec3 d = v.dims();
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const float s = amplitude * std::sin(0.7f * float(i) + 1.3f * float(j) + 0.9f * k);
                v.setScalar(i, j, k, std::max(0.0f, v.scalar(i, j, k) + s));
            }
}

InferredModality infer(const Volume& v, std::string units = {}, std::string text = {}) {
    ModalityHints h;
    h.units = std::move(units);
    if (!text.empty()) h.text.push_back(std::move(text));
    return inferModality(v, h);
}

TEST(ModalityInference, GeneratedCtMrPetAndColour) {
    // CT: air around soft tissue with a bone core, in HU.
    const Volume ct = ball(ScalarType::Int16, -1000.0f, 40.0f, 900.0f);
    EXPECT_TRUE(looksLikeHounsfield(ct));
    EXPECT_EQ(infer(ct).modality, "CT");
    EXPECT_EQ(infer(ct).reason, "the value range (Hounsfield units)");
    EXPECT_EQ(choosePreset(ct, infer(ct).modality), "ct-bone");

    // MR: unsigned, a dark background and brighter tissue, no units.
    Volume mr = ball(ScalarType::UInt16, 5.0f, 400.0f, 800.0f);
    ripple(mr, 4.0f);
    EXPECT_FALSE(looksLikeHounsfield(mr));
    EXPECT_EQ(infer(mr).modality, "MR");
    EXPECT_EQ(infer(mr).reason, "the value range");

    // PET in SUV: float fractions, background near 0, body about 1, a hot core of 12.
    Volume pet = ball(ScalarType::Float32, 0.02f, 0.9f, 12.0f);
    ripple(pet, 0.13f);
    EXPECT_EQ(infer(pet).modality, "PT");
    EXPECT_EQ(infer(pet).reason, "the value range (SUV-like)");
    EXPECT_EQ(choosePreset(pet, "PT"), "pet");
    // The same values as whole numbers in float (an MR saved as float) are not SUV.
    Volume mrFloat = ball(ScalarType::Float32, 3.0f, 400.0f, 800.0f);
    EXPECT_EQ(infer(mrFloat).modality, "MR");

    Volume rgb(glm::ivec3(4), ScalarType::RGB8);
    EXPECT_EQ(infer(rgb).modality, "XC");
    EXPECT_EQ(modalityTitle("XC"), "colour (RGB)");
    EXPECT_EQ(modalityTitle("PT"), "PET");

    // Values that are neither: a symmetric spread around zero.
    Volume other(glm::ivec3(16), ScalarType::Float32);
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i) other.setScalar(i, j, k, float(i - 8) * 0.3f);
    EXPECT_EQ(infer(other).modality, "OT");
    EXPECT_EQ(choosePreset(other, "OT"), "scalar");
}

TEST(ModalityInference, HeaderHintsWinButCtNeedsHounsfieldUnits) {
    Volume mr = ball(ScalarType::UInt16, 5.0f, 400.0f, 800.0f);
    const Volume ct = ball(ScalarType::Int16, -1000.0f, 40.0f, 900.0f);
    EXPECT_EQ(infer(mr, "SUV").modality, "PT");
    EXPECT_EQ(infer(mr, "SUV").reason, "the units (SUV)");
    EXPECT_EQ(infer(mr, "", "patient7_FDG_PET.nii.gz").modality, "PT");
    EXPECT_EQ(infer(ct, "HU").reason, "the units (HU)");
    EXPECT_EQ(infer(mr, "", "sub-01_T1w.nii.gz").modality, "MR");
    EXPECT_EQ(infer(mr, "", "sub-01_T1w.nii.gz").reason, "the file name and header");
    EXPECT_EQ(infer(ct, "", "example_ct.nii.gz").reason,
              "the file name and the value range (Hounsfield units)");
    // Named CT but not in HU (a rescaled or micro CT): not CT, so the HU presets stay off.
    const InferredModality named = infer(mr, "", "CThead.nhdr");
    EXPECT_EQ(named.modality, "OT");
    EXPECT_EQ(named.reason, "the file name (CT, but the values are not in HU)");
    // An MR name does not beat values in HU (a CT from an MR-guided study).
    EXPECT_EQ(infer(ct, "", "mr_planning_ct.nii").modality, "CT");

    ModalityHints head;
    head.text = {"brain1_image.nrrd"};
    EXPECT_TRUE(isHeadScan(mr, head));
    head.text = {"knee_t1.nii"};
    EXPECT_FALSE(isHeadScan(mr, head));
    // No hint: the size decides (40 mm is no head; 200 mm on every side is).
    EXPECT_FALSE(isHeadScan(mr, {}));
    Volume big = mr;
    big.setSpacing(glm::dvec3(5.0));
    EXPECT_TRUE(isHeadScan(big, {}));
}

TEST(ModalityInference, LoaderSaysWhatWasInferred) {
    REQUIRE_DATA(zoo, "i2nii_format_zoo");
    // The same GE EPI as DICOM (modality in the file) and as NRRD (inferred).
    const io::LoadedVolume nrrd = load(zoo + "/nrrd.nhdr");
    EXPECT_EQ(nrrd.metadata.modality, "MR");
    EXPECT_FALSE(nrrd.metadata.modalityInferredFrom.empty());
    const io::LoadedVolume dicom = load(zoo + "/DICOM");
    EXPECT_EQ(dicom.metadata.modality, "MR");
    EXPECT_TRUE(dicom.metadata.modalityInferredFrom.empty()) << "DICOM says MR itself";
    EXPECT_EQ(io::suitedPreset(nrrd), io::suitedPreset(dicom));
}

struct RealCase {
    const char* path;
    const char* modality;
    const char* preset;
};

TEST(ModalityInference, RealFilesWithoutModality) {
    const RealCase cases[] = {
        {"totalseg_example/example_ct_sm.nii.gz", "CT", "ct-bone"},
        {"totalseg_example/example_mr_sm.nii.gz", "MR", "mr-body"},
        {"i2nii_format_zoo/mha.mha", "MR", "mr-brain"},
        {"pyradiomics_nrrd/brain1_image.nrrd", "MR", "mr-brain"},
        {"pyradiomics_nrrd/breast1_image.nrrd", "MR", "mr-body"},
        {"stanford_cthead/CThead.nhdr", "OT", "scalar"},
    };
    int found = 0;
    for (const RealCase& c : cases) {
        const auto path = dataPath(c.path);
        if (!path) continue;
        ++found;
        const io::LoadedVolume v = load(*path);
        EXPECT_EQ(v.metadata.modality, c.modality) << c.path;
        EXPECT_FALSE(v.metadata.modalityInferredFrom.empty()) << c.path;
        EXPECT_EQ(io::suitedPreset(v), c.preset)
            << c.path << ": " << v.metadata.modality << " from " << v.metadata.modalityInferredFrom;
    }
    if (found == 0)
        GTEST_SKIP() << "test data not found (set DIAPHANE_TEST_DATA or provide "
                        "../shared/data)";
}

}  // namespace
}  // namespace diaphane::test
