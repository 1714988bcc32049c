// NRRD, MetaImage, NIfTI and raw: the corpora and synthetic files for every layout option.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "IoTestUtil.h"
#include "core/Error.h"
#include "io/LabelVolume.h"
#include "io/VolumeLoader.h"
#include "support/TestSupport.h"

namespace diaphane::test {
namespace {

// The same GE EPI volume as a DICOM series, MetaImage and NRRD (the latter two have their rows
// flipped): identical voxels at identical world positions.
TEST(ResearchFormats, I2niiDicomMhaAndNrrdAgreeInWorldSpace) {
    REQUIRE_DATA(dir, "i2nii_format_zoo");
    const io::LoadedVolume dicom = load(dir + "/DICOM");
    const io::LoadedVolume mha = load(dir + "/mha.mha");
    const io::LoadedVolume nrrd = load(dir + "/nrrd.nhdr");
    for (const io::LoadedVolume* v : {&dicom, &mha, &nrrd}) {
        EXPECT_EQ(v->volume->dims(), glm::ivec3(64, 64, 37));
        EXPECT_NEAR(v->volume->spacing().x, 3.4375, 1e-6);
        EXPECT_NEAR(v->volume->spacing().z, 3.8, 1e-6);
        EXPECT_EQ(v->volume->type(), ScalarType::Int16);
    }
    EXPECT_TRUE(sameVoxels(*mha.volume, *nrrd.volume));
    for (const io::LoadedVolume* v : {&mha, &nrrd}) {
        std::size_t compared = 0;
        EXPECT_EQ(worldMismatches(*dicom.volume, *v->volume, 0.0, &compared, 1e-3), 0u);
        EXPECT_EQ(compared, dicom.volume->voxelCount());
        // The same world box.
        glm::dvec3 a = dicom.volume->worldFromVoxel(glm::dvec3(0, 63, 36));
        glm::dvec3 b = v->volume->worldFromVoxel(glm::dvec3(0, 0, 36));
        EXPECT_LT(glm::length(a - b), 1e-3);
    }
    EXPECT_EQ(dicom.volume->valueRange(), glm::dvec2(0.0, 6690.0));
}

// FreeSurfer's MGZ of the same EPI volume (written by 3D Slicer): the same voxels at the same
// world positions as the MetaImage, read through the RAS of its centre voxel.
TEST(ResearchFormats, I2niiMgzAgreesWithTheMetaImageInWorldSpace) {
    REQUIRE_DATA(dir, "i2nii_format_zoo");
    const io::LoadedVolume mha = load(dir + "/mha.mha");
    const io::LoadedVolume mgz = load(dir + "/mgh.mgz");
    EXPECT_EQ(mgz.metadata.format, io::VolumeFormat::Mgh);
    EXPECT_FALSE(mgz.metadata.orientationAssumed);
    ASSERT_EQ(mgz.volume->dims(), glm::ivec3(64, 64, 37));
    EXPECT_EQ(mgz.volume->type(), ScalarType::Int16);
    EXPECT_NEAR(mgz.volume->spacing().x, 3.4375, 1e-5);
    EXPECT_NEAR(mgz.volume->spacing().z, 3.8, 1e-5);
    std::size_t compared = 0;
    EXPECT_EQ(worldMismatches(*mha.volume, *mgz.volume, 0.0, &compared, 1e-2), 0u);
    EXPECT_EQ(compared, mha.volume->voxelCount());
    EXPECT_EQ(mgz.volume->valueRange(), mha.volume->valueRange());
}

// A hand-written .mgh: big-endian floats, no RAS (FreeSurfer's coronal default, with a warning),
// two frames (the first is loaded, with a warning); a short file names the missing bytes.
TEST(ResearchFormats, MghWithoutRasAndFramesAndAShortFile) {
    const std::string dir = makeTempDir("mgh");
    const glm::ivec3 dims(3, 4, 5);
    std::vector<std::uint8_t> bytes(284, 0);
    const auto put32 = [&](std::size_t at, std::uint32_t v) {
        for (int b = 0; b < 4; ++b) bytes[at + std::size_t(b)] = std::uint8_t(v >> (24 - 8 * b));
    };
    put32(0, 1);
    put32(4, 3), put32(8, 4), put32(12, 5), put32(16, 2);
    put32(20, 3);  // float
    for (int f = 0; f < 2; ++f) {
        for (int i = 0; i < dims.x * dims.y * dims.z; ++i) {
            const float v = float(i) * 0.5f + float(f) * 1000.0f;
            std::uint32_t u;
            std::memcpy(&u, &v, 4);
            bytes.resize(bytes.size() + 4);
            put32(bytes.size() - 4, u);
        }
    }
    writeBytes(dir + "/a.mgh", bytes);
    const io::LoadedVolume v = load(dir + "/a.mgh");
    ASSERT_EQ(v.volume->dims(), dims);
    EXPECT_FLOAT_EQ(v.volume->scalar(2, 3, 4), float(2 + 3 * 3 + 4 * 12) * 0.5f) << "frame 1";
    EXPECT_TRUE(v.metadata.orientationAssumed);
    ASSERT_EQ(v.metadata.warnings.size(), 2u);
    EXPECT_TRUE(contains(v.metadata.warnings[0], "2 frames; the first was loaded"));
    EXPECT_TRUE(contains(v.metadata.warnings[1], "coronal default"));
    // Coronal: the voxel's j axis runs toward inferior (-S), k toward anterior (-P in LPS).
    const glm::dvec3 dj = v.volume->worldFromVoxel(glm::dvec3(0, 1, 0)) -
                          v.volume->worldFromVoxel(glm::dvec3(0, 0, 0));
    EXPECT_NEAR(dj.z, -1.0, 1e-9);
    bytes.resize(284 + 100);
    writeBytes(dir + "/short.mgh", bytes);
    try {
        load(dir + "/short.mgh");
        ADD_FAILURE() << "a short file must be refused";
    } catch (const Error& e) {
        EXPECT_TRUE(contains(e.what(), "short.mgh")) << e.what();
        EXPECT_TRUE(contains(e.what(), "missing")) << e.what();
    }
}

TEST(ResearchFormats, StanfordHeadNrrdAndMhdReadTheSameBigEndianSlices) {
    REQUIRE_DATA(dir, "stanford_cthead");
    const io::LoadedVolume nrrd = load(dir + "/CThead.nhdr");
    const io::LoadedVolume mhd = load(dir + "/CThead.mhd");
    ASSERT_EQ(nrrd.volume->dims(), glm::ivec3(256, 256, 113));
    EXPECT_EQ(nrrd.volume->spacing(), glm::dvec3(1, 1, 2));
    EXPECT_TRUE(sameVoxels(*nrrd.volume, *mhd.volume));
    EXPECT_EQ(nrrd.metadata.fileCount, 114u);
    // Neither header says how the head lies: both say so, for the GUI's data panel too.
    for (const io::LoadedVolume* v : {&nrrd, &mhd}) {
        EXPECT_TRUE(v->metadata.orientationAssumed);
        ASSERT_FALSE(v->metadata.warnings.empty());
        EXPECT_TRUE(contains(v->metadata.warnings.back(), "the anatomy may be shown flipped"))
            << v->metadata.warnings.back();
    }
    // Slice 57 of the volume is the file CThead.57, read here by hand as big-endian int16.
    const std::vector<std::uint8_t> raw = readBytes(dir + "/CThead.57");
    ASSERT_EQ(raw.size(), 256u * 256u * 2u);
    for (int p : {0, 1000, 32896, 40000, 65535}) {
        const int i = p % 256, j = p / 256;
        const std::int16_t v =
            std::int16_t(raw[2 * std::size_t(p)] << 8 | raw[2 * std::size_t(p) + 1]);
        EXPECT_FLOAT_EQ(nrrd.volume->scalar(i, j, 56), float(v)) << p;
    }
}

TEST(ResearchFormats, DetachedAndGzipNrrds) {
    REQUIRE_DATA(dir, "seg3d_tooth_and_masks");
    const io::LoadedVolume tooth = load(dir + "/tooth.nhdr");
    ASSERT_EQ(tooth.volume->dims(), glm::ivec3(103, 94, 161));
    EXPECT_EQ(tooth.volume->type(), ScalarType::UInt16);
    const std::vector<std::uint8_t> raw = readBytes(dir + "/tooth.raw");
    ASSERT_EQ(raw.size(), 103u * 94u * 161u * 2u);
    const std::size_t idx = tooth.volume->index(50, 40, 80);
    EXPECT_FLOAT_EQ(tooth.volume->scalar(50, 40, 80), float(raw[2 * idx] << 8 | raw[2 * idx + 1]));
    for (const char* f : {"Brain.nrrd", "Skull.nrrd", "BrainSkull.nrrd"}) {
        const io::LoadedVolume m = load(dir + "/" + f);
        EXPECT_EQ(m.volume->dims(), glm::ivec3(160, 232, 160)) << f;
        EXPECT_EQ(m.volume->type(), ScalarType::UInt8) << f;
        EXPECT_NEAR(m.volume->spacing().y, 0.898437, 1e-6) << f;
    }
    // Brain and Skull share a grid, so Skull is a valid label map for Brain; BrainSkull sits
    // 1.8 mm lower and is not.
    const io::LoadedVolume brain = load(dir + "/Brain.nrrd");
    io::LoadRequest labels;
    labels.path = dir + "/Skull.nrrd";
    EXPECT_EQ(io::loadLabelVolume(labels, brain)->dims(), brain.volume->dims());
    labels.path = dir + "/BrainSkull.nrrd";
    EXPECT_THROW(io::loadLabelVolume(labels, brain), Error);
}

TEST(ResearchFormats, PyradiomicsOrientationAndLabels) {
    REQUIRE_DATA(dir, "pyradiomics_nrrd");
    const io::LoadedVolume brain = load(dir + "/brain1_image.nrrd");
    EXPECT_EQ(brain.volume->dims(), glm::ivec3(256, 256, 25));
    EXPECT_NEAR(brain.volume->direction()[1].y, -1.0, 1e-12);  // negative y axis kept
    EXPECT_NEAR(brain.volume->origin().y, 99.609375, 1e-6);
    EXPECT_FALSE(brain.metadata.orientationAssumed);  // it has space directions
    io::LoadRequest labels;
    labels.path = dir + "/brain1_label.nrrd";
    const auto map = io::loadLabelVolume(labels, brain);
    EXPECT_EQ(map->type(), ScalarType::UInt8);  // stored as int32, values 0 and 1
    EXPECT_EQ(io::presentLabels(*map), (std::vector<int>{0, 1}));
    labels.path = dir + "/brain2_label.nrrd";
    EXPECT_THROW(io::loadLabelVolume(labels, brain), Error);

    const io::LoadedVolume prostate = load(dir + "/prostate_phantom_subvolume.nrrd");
    EXPECT_EQ(prostate.volume->direction()[0].x, -1.0);  // flipped axes
    labels.path = dir + "/prostate_phantom_subvolume-label.nrrd";
    EXPECT_EQ(io::presentLabels(*io::loadLabelVolume(labels, prostate)),
              (std::vector<int>{0, 1, 7, 8, 9}));
    const io::LoadedVolume breast = load(dir + "/breast1_image.nrrd");
    labels.path = dir + "/breast1_label.nrrd";
    EXPECT_EQ(io::loadLabelVolume(labels, breast)->dims(), glm::ivec3(45, 120, 21));
}

TEST(ResearchFormats, NiftiFromTotalSegmentator) {
    REQUIRE_DATA(dir, "totalseg_example");
    const io::LoadedVolume ct = load(dir + "/example_ct.nii.gz");
    EXPECT_EQ(ct.volume->dims(), glm::ivec3(122, 101, 112));
    EXPECT_EQ(ct.volume->spacing(), glm::dvec3(3.0));
    // sform x = 3 i - 177.956 (RAS) is LPS x = -3 i + 177.956.
    EXPECT_NEAR(ct.volume->origin().x, 177.956, 1e-3);
    EXPECT_NEAR(ct.volume->direction()[0].x, -1.0, 1e-9);
    const io::LoadedVolume small = load(dir + "/example_ct_sm.nii.gz");
    io::LoadRequest labels;
    labels.path = dir + "/example_seg.nii.gz";
    const auto map = io::loadLabelVolume(labels, small);
    EXPECT_GT(io::presentLabels(*map).size(), 3u);
    labels.path = dir + "/example_seg_mr.nii.gz";
    EXPECT_THROW(io::loadLabelVolume(labels, small), Error);
    const io::LoadedVolume mr = load(dir + "/example_mr_sm.nii.gz");
    EXPECT_EQ(io::loadLabelVolume(labels, mr)->dims(), glm::ivec3(117, 91, 20));
}

// ---- synthetic files ---------------------------------------------------------------------

class Synthetic : public TempDirTest {
protected:
    Synthetic() : TempDirTest("diaphane-io") {}

    // 4x3x2 int16 ramp: value = i + 10 j + 100 k - 50.
    static std::vector<std::int16_t> ramp() {
        std::vector<std::int16_t> v;
        for (int k = 0; k < 2; ++k)
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < 4; ++i) v.push_back(std::int16_t(i + 10 * j + 100 * k - 50));
        return v;
    }
    static std::vector<std::uint8_t> bytesOf(const std::vector<std::int16_t>& v, bool bigEndian) {
        std::vector<std::uint8_t> b;
        for (std::int16_t x : v) {
            const auto u = std::uint16_t(x);
            if (bigEndian)
                b.insert(b.end(), {std::uint8_t(u >> 8), std::uint8_t(u)});
            else
                b.insert(b.end(), {std::uint8_t(u), std::uint8_t(u >> 8)});
        }
        return b;
    }
    static void expectRamp(const Volume& v) {
        ASSERT_EQ(v.dims(), glm::ivec3(4, 3, 2));
        for (int k = 0; k < 2; ++k)
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < 4; ++i)
                    EXPECT_FLOAT_EQ(v.scalar(i, j, k), float(i + 10 * j + 100 * k - 50));
    }
};

TEST_F(Synthetic, NrrdLayouts) {
    const std::string head = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\n";
    // Attached raw, big endian, RAS space.
    {
        std::string h = head +
                        "endian: big\nencoding: raw\nspace: right-anterior-superior\n"
                        "space directions: (2,0,0) (0,3,0) (0,0,4)\nspace origin: (10,20,30)\n\n";
        std::vector<std::uint8_t> f(h.begin(), h.end());
        const auto data = bytesOf(ramp(), true);
        f.insert(f.end(), data.begin(), data.end());
        writeBytes(path("a.nrrd"), f);
        const io::LoadedVolume v = load(path("a.nrrd"));
        expectRamp(*v.volume);
        EXPECT_EQ(v.volume->origin(), glm::dvec3(-10, -20, 30));  // RAS -> LPS
        EXPECT_EQ(v.volume->spacing(), glm::dvec3(2, 3, 4));
        EXPECT_EQ(v.volume->direction()[0], glm::dvec3(-1, 0, 0));
    }
    // Detached gzip with line skip and byte skip in the decompressed stream.
    {
        writeText(path("b.nhdr"), head +
                                      "endian: little\nencoding: gzip\nspacings: 1 1 2.5\n"
                                      "line skip: 1\nbyte skip: 3\ndata file: b.raw.gz\n");
        auto data = bytesOf(ramp(), false);
        data.insert(data.begin(), {9, 9, 9});
        auto gz = gzipBytes(data);
        const std::string line = "a line to skip\n";
        gz.insert(gz.begin(), line.begin(), line.end());
        writeBytes(path("b.raw.gz"), gz);
        const io::LoadedVolume v = load(path("b.nhdr"));
        expectRamp(*v.volume);
        EXPECT_EQ(v.volume->spacing(), glm::dvec3(1, 1, 2.5));
    }
    // Multi-file LIST, one slice per file, and byte skip -1 (data at the end of each file).
    {
        writeText(path("c.nhdr"), head +
                                      "endian: little\nencoding: raw\nbyte skip: -1\n"
                                      "data file: LIST\nc0.raw\nc1.raw\n");
        const auto all = bytesOf(ramp(), false);
        for (int k = 0; k < 2; ++k) {
            // Five junk bytes, then the slice.
            std::vector<std::uint8_t> f(all.begin() + 24 * k, all.begin() + 24 * (k + 1));
            f.insert(f.begin(), 5, std::uint8_t(7));
            writeBytes(path("c" + std::to_string(k) + ".raw"), f);
        }
        expectRamp(*load(path("c.nhdr")).volume);
    }
    // A %d pattern, and ASCII encoding.
    {
        writeText(path("d.nhdr"),
                  head + "endian: little\nencoding: raw\ndata file: d%02d.raw 1 2 1\n");
        const auto all = bytesOf(ramp(), false);
        writeBytes(path("d01.raw"), {all.begin(), all.begin() + 24});
        writeBytes(path("d02.raw"), {all.begin() + 24, all.end()});
        expectRamp(*load(path("d.nhdr")).volume);
        std::string ascii = head + "encoding: ascii\n\n";
        for (std::int16_t x : ramp()) ascii += std::to_string(x) + " ";
        writeText(path("e.nrrd"), ascii);
        expectRamp(*load(path("e.nrrd")).volume);
    }
    // RGB colour as a first axis of size 3.
    {
        std::string h =
            "NRRD0005\ntype: uchar\ndimension: 4\nsizes: 3 2 2 1\nkinds: RGB-Color domain domain "
            "domain\n"
            "encoding: raw\n\n";
        std::vector<std::uint8_t> f(h.begin(), h.end());
        for (int p = 0; p < 4; ++p) f.insert(f.end(), {std::uint8_t(10 * p), 100, 200});
        writeBytes(path("rgb.nrrd"), f);
        const io::LoadedVolume v = load(path("rgb.nrrd"));
        ASSERT_EQ(v.volume->type(), ScalarType::RGB8);
        EXPECT_EQ(v.volume->color(1, 1, 0), glm::u8vec3(30, 100, 200));
    }
}

// A detached NRRD whose sizes ask for more than its data holds: the header is named (it is what
// is wrong or the data that is short), with the bytes declared, held and missing, whether the
// data is raw (checked before reading) or gzip (found short while inflating).
TEST_F(Synthetic, NrrdSizesThatDisagreeWithThePayloadNameTheHeader) {
    std::vector<std::uint8_t> voxels(64 * 64 * 37 * 2);
    std::uint32_t x = 12345;  // noise, so that gzip cannot squeeze it below what it claims
    for (auto& v : voxels) v = std::uint8_t((x = x * 1664525u + 1013904223u) >> 24);
    writeBytes(path("v.raw"), voxels);
    writeBytes(path("v.raw.gz"), gzipBytes(voxels));
    const std::string head =
        "NRRD0004\ntype: int16\ndimension: 3\nsizes: 64 64 100\nendian: little\n";
    writeText(path("raw.nhdr"), head + "encoding: raw\ndata file: v.raw\n");
    writeText(path("gz.nhdr"), head + "encoding: gzip\ndata file: v.raw.gz\n");
    const std::string need = "its sizes (64x64x100 int16) need 819200 bytes (0.8 MiB) of voxels";
    const std::string raw = errorOf(path("raw.nhdr"));
    EXPECT_TRUE(contains(raw, path("raw.nhdr") + ": " + need +
                                  ", but v.raw holds 303104 bytes "
                                  "(0.3 MiB): 516096 bytes (0.5 MiB) missing"))
        << raw;
    const std::string gz = errorOf(path("gz.nhdr"));
    EXPECT_TRUE(contains(gz, path("gz.nhdr") + ": " + need +
                                 ", but the data in v.raw.gz ends "
                                 "after 303104 bytes (0.3 MiB): 516096 "
                                 "bytes (0.5 MiB) missing, 63 of 100 slices"))
        << gz;
}

TEST_F(Synthetic, NrrdErrorsNameTheFileAndTheReason) {
    const std::string head = "NRRD0004\ntype: short\ndimension: 3\n";
    struct Case {
        std::string header;
        std::string message;
    } cases[] = {
        {head + "sizes: 4 3 2\nendian: little\nencoding: raw\n\n",
         "it holds 0 bytes of voxel data after its header"},
        {head + "sizes: 4 3\nencoding: raw\n\n", "'sizes' has 2 values for dimension 3"},
        {"NRRD0004\ntype: quaternion\ndimension: 1\nsizes: 1\nencoding: raw\n\n",
         "unsupported NRRD type"},
        {head + "sizes: 4 3 2\nendian: little\nencoding: bzip2\n\n",
         "unsupported NRRD encoding 'bzip2'"},
        {head + "sizes: 4 3 2\nendian: little\nencoding: gzip\n\nnot gzip at all",
         "compressed data"},
        {head + "sizes: 4 3 2\nencoding: raw\n\n", "no 'endian'"},
        {head + "sizes: 4 3 2\nendian: little\nencoding: raw\ndata file: missing.raw\n",
         "missing.raw"},
        {head + "sizes: 65535 65535 65535\nendian: little\nencoding: raw\n\n", "holds 0 bytes"},
        {head + "sizes: 65535 65535 65535\nendian: little\nencoding: gzip\n\n1234", "cannot hold"},
        {"not a header", "not a NRRD file"},
    };
    int n = 0;
    for (const Case& c : cases) {
        const std::string p = path("bad" + std::to_string(n++) + ".nrrd");
        writeText(p, c.header);
        const std::string e = errorOf(p);
        EXPECT_TRUE(contains(e, c.message)) << c.header << "\n-> " << e;
        // The file that is wrong: the header, or the data file it names.
        EXPECT_TRUE(contains(e, dir_ + "/bad") || contains(e, dir_ + "/missing.raw")) << e;
    }
}

TEST_F(Synthetic, MetaImageLayouts) {
    const auto data = bytesOf(ramp(), true);
    writeText(path("a.mhd"),
              "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n"
              "ElementSpacing = 0.5 0.5 2\nOffset = 1 2 3\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
              "BinaryDataByteOrderMSB = True\nElementDataFile = a.raw\n");
    writeBytes(path("a.raw"), data);
    const io::LoadedVolume v = load(path("a.mhd"));
    expectRamp(*v.volume);
    EXPECT_EQ(v.volume->direction()[0], glm::dvec3(0, 1, 0));
    EXPECT_EQ(v.volume->direction()[1], glm::dvec3(-1, 0, 0));
    EXPECT_EQ(v.volume->origin(), glm::dvec3(1, 2, 3));
    // Attached, zlib-compressed.
    const std::string h =
        "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n"
        "CompressedData = True\nElementDataFile = LOCAL\n";
    std::vector<std::uint8_t> f(h.begin(), h.end());
    const auto gz = gzipBytes(bytesOf(ramp(), false));
    f.insert(f.end(), gz.begin(), gz.end());
    writeBytes(path("b.mha"), f);
    expectRamp(*load(path("b.mha")).volume);
    writeText(path("c.mhd"),
              "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = "
              "MET_WEIRD\nElementDataFile = a.raw\n");
    EXPECT_TRUE(contains(errorOf(path("c.mhd")), "unsupported MetaImage ElementType 'MET_WEIRD'"));
}

// A minimal NIfTI-1 header.
std::vector<std::uint8_t> niftiHeader(int datatype, int bitpix, glm::ivec3 dims, int qform,
                                      int sform) {
    std::vector<std::uint8_t> h(352, 0);
    auto i32 = [&](std::size_t at, std::int32_t v) { std::memcpy(&h[at], &v, 4); };
    auto i16 = [&](std::size_t at, std::int16_t v) { std::memcpy(&h[at], &v, 2); };
    auto f32 = [&](std::size_t at, float v) { std::memcpy(&h[at], &v, 4); };
    i32(0, 348);
    i16(40, 3);
    i16(42, std::int16_t(dims.x));
    i16(44, std::int16_t(dims.y));
    i16(46, std::int16_t(dims.z));
    i16(48, 1);
    i16(70, std::int16_t(datatype));
    i16(72, std::int16_t(bitpix));
    f32(76, 1.0f);  // qfac
    f32(80, 2.0f);
    f32(84, 3.0f);
    f32(88, 4.0f);
    f32(108, 352.0f);
    h[123] = 2;  // mm
    i16(252, std::int16_t(qform));
    i16(254, std::int16_t(sform));
    // qform: 180 degrees about z (b = c = 0, d = 1): i -> -x, j -> -y in RAS.
    f32(264, 1.0f);
    f32(268, 5.0f);
    f32(272, 6.0f);
    f32(276, 7.0f);
    // sform: identity RAS with spacing 2, 3, 4 and offset (5, 6, 7).
    f32(280, 2.0f);
    f32(292, 5.0f);
    f32(300, 3.0f);
    f32(308, 6.0f);
    f32(320, 4.0f);
    f32(324, 7.0f);
    std::memcpy(&h[344], "n+1\0", 4);
    return h;
}

TEST_F(Synthetic, NiftiQformAndSformToLps) {
    const auto data = bytesOf(ramp(), false);
    for (int which = 0; which < 2; ++which) {
        auto f = niftiHeader(4, 16, {4, 3, 2}, which == 0 ? 1 : 0, which == 1 ? 1 : 0);
        f.insert(f.end(), data.begin(), data.end());
        const std::string p = path("n" + std::to_string(which) + ".nii");
        writeBytes(p, f);
        const io::LoadedVolume v = load(p);
        expectRamp(*v.volume);
        EXPECT_EQ(v.volume->spacing(), glm::dvec3(2, 3, 4));
        if (which == 0) {
            // qform rotation by 180 degrees about z in RAS is the identity in LPS.
            EXPECT_LT(glm::length(v.volume->direction()[0] - glm::dvec3(1, 0, 0)), 1e-6);
            EXPECT_LT(glm::length(v.volume->direction()[1] - glm::dvec3(0, 1, 0)), 1e-6);
        } else {
            EXPECT_LT(glm::length(v.volume->direction()[0] - glm::dvec3(-1, 0, 0)), 1e-6);
        }
        EXPECT_LT(glm::length(v.volume->origin() - glm::dvec3(-5, -6, 7)), 1e-5);
        writeBytes(p + ".gz", gzipBytes(f));
        EXPECT_TRUE(sameVoxels(*load(p + ".gz").volume, *v.volume));
    }
    auto f = niftiHeader(32, 64, {4, 3, 2}, 0, 1);  // complex64
    writeBytes(path("complex.nii"), f);
    EXPECT_TRUE(contains(errorOf(path("complex.nii")), "unsupported NIfTI datatype 32"));
}

TEST_F(Synthetic, RawNeedsAnExactLayout) {
    writeBytes(path("v.raw"), bytesOf(ramp(), true));
    io::LoadRequest r;
    r.path = path("v.raw");
    r.format = io::VolumeFormat::Raw;
    r.raw.dims = {4, 3, 2};
    r.raw.type = "int16";
    r.raw.bigEndian = true;
    r.raw.spacing = {1, 2, 3};
    const io::LoadedVolume v = load(r);
    expectRamp(*v.volume);
    EXPECT_EQ(v.volume->spacing(), glm::dvec3(1, 2, 3));
    EXPECT_TRUE(v.metadata.orientationAssumed);
    EXPECT_TRUE(contains(v.metadata.warnings.back(), "raw data has no orientation"));
    r.raw.dims = {4, 3, 3};
    EXPECT_TRUE(contains(errorOf(r), "holds 48 bytes")) << errorOf(r);
    r.raw.dims = {0, 3, 3};
    EXPECT_TRUE(contains(errorOf(r), "needs its layout")) << errorOf(r);
    r.raw.dims = {4, 3, 2};
    r.raw.type = "int12";
    EXPECT_TRUE(contains(errorOf(r), "unknown raw element type 'int12'")) << errorOf(r);
}

// Sources are opened read-only: a file the loader cannot write loads, and is unchanged.
TEST_F(Synthetic, SourcesAreOpenedReadOnly) {
    const std::string h =
        "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: little\nencoding: raw\n\n";
    std::vector<std::uint8_t> f(h.begin(), h.end());
    const auto data = bytesOf(ramp(), false);
    f.insert(f.end(), data.begin(), data.end());
    const std::string p = path("ro.nrrd");
    writeBytes(p, f);
    std::filesystem::permissions(p, std::filesystem::perms::owner_read |
                                        std::filesystem::perms::group_read |
                                        std::filesystem::perms::others_read);
    const auto before = std::filesystem::last_write_time(p);
    expectRamp(*load(p).volume);
    EXPECT_EQ(readBytes(p), f);
    EXPECT_EQ(std::filesystem::last_write_time(p), before);
}

}  // namespace
}  // namespace diaphane::test
