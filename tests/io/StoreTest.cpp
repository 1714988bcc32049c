// The bricked multi-resolution store: conversion from generated volumes of every type, brick
// reads against the source voxels, the pyramid against an independent 2x reference, the
// memory budget, cancellation and failure leaving no files, damaged stores, files in BDV's own
// conventions, and concurrent reads.

#include <gtest/gtest.h>
#include <hdf5.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "Hdf5.h"
#include "IoTestUtil.h"
#include "Progress.h"
#include "PyramidBuilder.h"
#include "StoreSidecars.h"
#include "StoreTestUtil.h"
#include "StoreWriter.h"
#include "core/Error.h"
#include "io/BrickStore.h"
#include "io/LoadCancelled.h"
#include "io/StoreConversion.h"
#include "io/VolumeLoader.h"

namespace diaphane::test {
namespace {

namespace fs = std::filesystem;

std::string textOf(const std::string& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class Store : public TempDirTest {
protected:
    Store() : TempDirTest("diaphane-store") {}

    // Oblique, anisotropic voxel axes (a rotation about S with spacings 0.7, 0.9, 1.6 mm).
    static glm::dmat3 axes() {
        const double c = std::cos(0.3), s = std::sin(0.3);
        return glm::dmat3(glm::dvec3(c, s, 0) * 0.7, glm::dvec3(-s, c, 0) * 0.9,
                          glm::dvec3(0, 0, 1.6));
    }
    static constexpr glm::dvec3 kOrigin{-12.5, 40.25, -300.0};

    io::ConvertResult convert(const std::string& src, const std::string& out, int brick = 8,
                              std::size_t budget = std::size_t(2) << 20) {
        io::ConvertRequest r;
        r.source.path = src;
        r.source.memoryBudgetBytes = budget;
        r.output = out;
        r.brick = brick;
        return io::convertToStore(r);
    }

    // Files in the test folder whose names start with prefix (temporary files included).
    std::vector<std::string> filesStartingWith(const std::string& prefix) const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(dir_)) {
            const std::string n = e.path().filename().string();
            if (n.rfind(prefix, 0) == 0 || n.rfind("." + prefix, 0) == 0 ||
                n.rfind(".diaphane-spill", 0) == 0)
                out.push_back(n);
        }
        return out;
    }
};

struct TypeCase {
    ScalarType type;
    int channels;
    int esize;
    bool isSigned;
};

const TypeCase kTypes[] = {{ScalarType::UInt8, 1, 1, false},
                           {ScalarType::Int16, 1, 2, true},
                           {ScalarType::UInt16, 1, 2, false},
                           {ScalarType::RGB8, 3, 1, false}};

TEST_F(Store, EveryTypeRoundTripsWithItsGeometryAndPyramid) {
    // Odd sizes that no brick divides; 37 -> 19 -> 10 -> 5 voxels: four levels of 8-bricks.
    const glm::ivec3 dims(37, 29, 23);
    for (const TypeCase& t : kTypes) {
        SCOPED_TRACE(std::string(scalarTypeName(t.type)));
        const std::string name = std::string(scalarTypeName(t.type));
        const std::vector<std::uint8_t> voxels = generatedVoxels(dims, t.type);
        writeNrrd(path(name + ".nrrd"), dims, t.type, voxels, axes(), kOrigin);
        const io::ConvertResult r = convert(path(name + ".nrrd"), path(name + ".h5"));
        EXPECT_EQ(r.dims, dims);
        EXPECT_EQ(r.type, t.type);
        EXPECT_EQ(r.levels, 4);
        EXPECT_EQ(r.voxelBytes, voxels.size());
        EXPECT_GT(r.fileBytes, 0u);
        for (const char* f : {".h5", ".xml", ".xdmf"}) EXPECT_TRUE(fs::exists(path(name + f)));
        EXPECT_EQ(fs::exists(path(name + ".settings.xml")), t.type == ScalarType::RGB8);

        const auto store = io::BrickStore::open(path(name + ".h5"));
        ASSERT_EQ(store->type(), t.type);
        ASSERT_EQ(store->levelCount(), 4);
        EXPECT_TRUE(store->isDiaphaneStore());
        const glm::dmat3 a = axes();
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(store->spacing()[i], glm::length(a[i]), 1e-12);
            for (int r2 = 0; r2 < 3; ++r2)
                EXPECT_NEAR(store->direction()[i][r2], a[i][r2] / glm::length(a[i]), 1e-12);
            EXPECT_NEAR(store->origin()[i], kOrigin[i], 1e-12);
        }
        // Level 0 is the source; each level is the reference 2x of the one before.
        std::vector<std::uint8_t> expected = voxels;
        glm::ivec3 d = dims;
        for (int l = 0; l < store->levelCount(); ++l) {
            SCOPED_TRACE("level " + std::to_string(l));
            const io::BrickStoreLevel& lv = store->level(l);
            ASSERT_EQ(lv.dims, d);
            EXPECT_EQ(lv.brickSize, glm::min(glm::ivec3(8), d));
            EXPECT_EQ(lv.factor, glm::ivec3(1 << l));
            // BDV's mipmap convention: level voxel 0 is the centre of its first box.
            const glm::dvec3 c0 = glm::dvec3(lv.worldFromVoxel[3]);
            const glm::dvec3 expect0 = kOrigin + a * glm::dvec3(0.5 * ((1 << l) - 1));
            for (int i = 0; i < 3; ++i) EXPECT_NEAR(c0[i], expect0[i], 1e-9);
            EXPECT_EQ(readLevel(*store, l), expected);
            glm::ivec3 next;
            expected = referenceHalf(expected, d, t.channels, t.esize, t.isSigned, false, next);
            d = next;
        }
        // And through io::loadVolume, the finest level is the source volume.
        const io::LoadedVolume loaded = load(path(name + ".h5"));
        const io::LoadedVolume source = load(path(name + ".nrrd"));
        EXPECT_TRUE(sameVoxels(*loaded.volume, *source.volume));
        EXPECT_EQ(worldMismatches(*source.volume, *loaded.volume, 0.0, nullptr, 1e-6), 0u);
        EXPECT_EQ(loaded.metadata.format, io::VolumeFormat::BrickStore);
    }
}

TEST_F(Store, BrickRangesAreTheBricksExtremes) {
    const glm::ivec3 dims(40, 24, 20);
    for (const TypeCase& t : kTypes) {
        SCOPED_TRACE(std::string(scalarTypeName(t.type)));
        const std::string name = std::string(scalarTypeName(t.type));
        writeNrrd(path(name + ".nrrd"), dims, t.type, generatedVoxels(dims, t.type, 7), axes(),
                  kOrigin);
        convert(path(name + ".nrrd"), path(name + ".h5"));
        const auto store = io::BrickStore::open(path(name + ".h5"));
        int empty = 0;
        for (int l = 0; l < store->levelCount(); ++l) {
            const io::BrickStoreLevel& lv = store->level(l);
            for (int bz = 0; bz < lv.brickCount.z; ++bz)
                for (int by = 0; by < lv.brickCount.y; ++by)
                    for (int bx = 0; bx < lv.brickCount.x; ++bx) {
                        const glm::ivec3 b(bx, by, bz);
                        std::vector<std::uint8_t> brick(store->brickBytes(l, b));
                        store->readBrick(l, b, brick.data());
                        // The scalar a renderer classifies: the value, or the luma.
                        float lo = 1e30f, hi = -1e30f;
                        const std::size_t n = brick.size() / bytesPerVoxel(t.type);
                        for (std::size_t i = 0; i < n; ++i) {
                            const std::uint8_t* p = brick.data() + i * bytesPerVoxel(t.type);
                            float v;
                            if (t.type == ScalarType::RGB8) {
                                v = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
                            } else if (t.type == ScalarType::Int16) {
                                std::int16_t s;
                                std::memcpy(&s, p, 2);
                                v = s;
                            } else if (t.type == ScalarType::UInt16) {
                                std::uint16_t s;
                                std::memcpy(&s, p, 2);
                                v = s;
                            } else {
                                v = *p;
                            }
                            lo = std::min(lo, v);
                            hi = std::max(hi, v);
                        }
                        const auto r = store->brickRange(l, b);
                        ASSERT_TRUE(r);
                        EXPECT_EQ(r->x, lo) << "level " << l << " brick " << bx << by << bz;
                        EXPECT_EQ(r->y, hi);
                        empty += hi == 0.0f;
                    }
        }
        // The generated volume's empty corner gives all-zero bricks (never written).
        EXPECT_GT(empty, 0);
    }
}

TEST_F(Store, LabelsAreTheirOwnSetupWithTheTableAndModePyramid) {
    // A colour slice stack with a segmentation stack and its label table.
    const glm::ivec3 dims(20, 18, 12);
    fs::create_directories(path("rgb"));
    fs::create_directories(path("seg"));
    const std::vector<std::uint8_t> rgb = generatedVoxels(dims, ScalarType::RGB8, 3);
    std::vector<std::uint8_t> labels(std::size_t(dims.x) * dims.y * dims.z);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                std::uint8_t l = 0;
                if (i > 4 && i < 15 && j > 3 && j < 12) l = 1;
                if (k > 6 && i > 8) l = 3;
                if ((i + j + k) % 11 == 0) l = 2;
                labels[(std::size_t(k) * dims.y + j) * dims.x + i] = l;
            }
    const std::size_t plane = std::size_t(dims.x) * dims.y;
    for (int k = 0; k < dims.z; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "s%03d.png", k);
        writeRgbPng(path("rgb/") + name, dims.x, dims.y,
                    std::vector<std::uint8_t>(rgb.begin() + std::ptrdiff_t(k * plane * 3),
                                              rgb.begin() + std::ptrdiff_t((k + 1) * plane * 3)));
        // A colour-coded segmentation, in the table's colours (black: unlabelled).
        std::vector<std::uint8_t> coded;
        for (std::size_t i = 0; i < plane; ++i) {
            static const std::uint8_t colours[4][3] = {
                {0, 0, 0}, {255, 200, 180}, {250, 250, 240}, {200, 40, 40}};
            const std::uint8_t* c = colours[labels[k * plane + i]];
            coded.insert(coded.end(), {c[0], c[1], c[2]});
        }
        writeRgbPng(path("seg/") + name, dims.x, dims.y, coded);
    }
    writeText(path("seg/labels.tsv"),
              "1\tskin\t255\t200\t180\n2\tbone name\t250\t250\t240\n"
              "3\tmuscle\t200\t40\t40\n");
    io::ConvertRequest r;
    r.source.path = path("rgb");
    r.source.spacing = glm::dvec3(0.5, 0.5, 2.0);
    r.source.stack.orientation = "LAI";
    r.source.stack.segmentationPath = path("seg");
    r.source.memoryBudgetBytes = std::size_t(2) << 20;
    r.output = path("cryo.h5");
    r.brick = 8;
    const io::ConvertResult result = io::convertToStore(r);
    EXPECT_TRUE(result.labels);
    const auto store = io::BrickStore::open(path("cryo.h5"));
    ASSERT_TRUE(store->hasLabels());
    EXPECT_EQ(store->type(), ScalarType::RGB8);
    EXPECT_EQ(store->labelType(), ScalarType::UInt8);
    ASSERT_EQ(store->labelTable().entries().size(), 3u);
    EXPECT_EQ(store->labelTable().find(2)->name, "bone name");
    EXPECT_EQ(store->labelTable().find(3)->color, glm::u8vec3(200, 40, 40));
    EXPECT_EQ(store->direction(), io::directionFromAxisCodes("LAI"));
    EXPECT_EQ(store->spacing(), glm::dvec3(0.5, 0.5, 2.0));
    std::vector<std::uint8_t> expected = labels, colour = rgb;
    glm::ivec3 d = dims;
    for (int l = 0; l < store->levelCount(); ++l) {
        SCOPED_TRACE("level " + std::to_string(l));
        EXPECT_EQ(readLevel(*store, l, true), expected);
        EXPECT_EQ(readLevel(*store, l), colour);
        glm::ivec3 next;
        colour = referenceHalf(colour, d, 3, 1, false, false, next);
        expected = referenceHalf(expected, d, 1, 1, false, true, next);
        d = next;
    }
    const auto range = store->labelBrickRange(0, glm::ivec3(0));
    ASSERT_TRUE(range);
    EXPECT_EQ(range->x, 0.0f);
    // loadVolume gives the labels with their table, as the slice stack does.
    const io::LoadedVolume loaded = load(path("cryo.h5"));
    ASSERT_TRUE(loaded.labels);
    EXPECT_EQ(loaded.labelTable.find(1)->name, "skin");
    EXPECT_EQ(loaded.labels->dims(), dims);
    EXPECT_EQ(loaded.labels->scalar(10, 5, 0), 1.0f);
}

TEST_F(Store, ConversionKeepsItsBuffersWithinASmallBudget) {
    // 8 MiB of voxels through a 2 MiB budget.
    const glm::ivec3 dims(128, 128, 256);
    writeNrrd(path("big.nrrd"), dims, ScalarType::UInt16,
              generatedVoxels(dims, ScalarType::UInt16, 5), glm::dmat3(1.0), glm::dvec3(0.0));
    const std::size_t budget = std::size_t(2) << 20;
    const io::ConvertResult r = convert(path("big.nrrd"), path("big.h5"), 16, budget);
    EXPECT_GE(r.voxelBytes, 4 * budget);
    EXPECT_LE(r.peakBufferBytes, budget);
    EXPECT_GT(r.peakBufferBytes, 0u);
    // A budget too small for one slab of bricks is refused before anything is read.
    const std::string e = [&] {
        try {
            convert(path("big.nrrd"), path("small.h5"), 64, std::size_t(1) << 20);
        } catch (const Error& err) {
            return std::string(err.what());
        }
        return std::string("(converted)");
    }();
    EXPECT_TRUE(contains(e, "memory budget")) << e;
    EXPECT_TRUE(filesStartingWith("small").empty());
}

TEST_F(Store, SlicesArrivingOutOfOrderAreParkedWithinTheBudget) {
    // White box: slices in reverse order (a multi-frame DICOM can deliver them so), with no
    // room to keep them in memory: they go to the spill file, and the store is the same.
    const glm::ivec3 dims(64, 48, 40);
    const std::vector<std::uint8_t> voxels = generatedVoxels(dims, ScalarType::Int16, 9);
    for (const bool reverse : {false, true}) {
        SCOPED_TRACE(reverse ? "reverse" : "in order");
        const std::string out = path(reverse ? "rev.h5" : "fwd.h5");
        io::MemoryMeter meter;
        io::Progress progress(nullptr, "test");
        std::size_t spilled = 0;
        {
            io::StoreWriter writer(out, out, 3);
            io::PyramidBuilder::Options o;
            o.brick = 8;
            o.threads = 2;
            o.budgetBytes = io::PyramidBuilder::requiredBytes(dims, 2, 8, 0, 2) +
                            std::size_t(2 * 64 * 48 * 8) + 1000;
            o.spillFolder = dir_;
            io::PyramidBuilder b(writer, o, meter, progress, "test");
            io::SourceGrid g;
            g.dims = dims;
            b.begin(g, {glm::ivec3(0), dims}, ScalarType::Int16);
            std::vector<float> slice(std::size_t(dims.x) * dims.y);
            for (int n = 0; n < dims.z; ++n) {
                const int k = reverse ? dims.z - 1 - n : n;
                for (std::size_t i = 0; i < slice.size(); ++i) {
                    std::int16_t v;
                    std::memcpy(&v, voxels.data() + (k * slice.size() + i) * 2, 2);
                    slice[i] = v;
                }
                b.addSlice(k, slice.data());
            }
            b.finish();
            spilled = b.spilledSlices();
            EXPECT_LE(meter.peak(), o.budgetBytes);
            writer.close();
        }
        if (reverse) {
            EXPECT_GT(spilled, 20u);
        } else {
            EXPECT_EQ(spilled, 0u);
        }
        const auto store = io::BrickStore::open(out);
        EXPECT_EQ(readLevel(*store, 0), voxels);
        glm::ivec3 next;
        EXPECT_EQ(readLevel(*store, 1), referenceHalf(voxels, dims, 1, 2, true, false, next));
    }
    EXPECT_TRUE(filesStartingWith(".diaphane-spill").empty());
}

TEST_F(Store, CancelledOrFailedConversionLeavesNoFileUnderTheFinalName) {
    const glm::ivec3 dims(48, 40, 64);
    writeNrrd(path("src.nrrd"), dims, ScalarType::UInt8, generatedVoxels(dims, ScalarType::UInt8),
              glm::dmat3(1.0), glm::dvec3(0.0));
    // Cancelled half way.
    io::ConvertRequest r;
    r.source.path = path("src.nrrd");
    r.source.memoryBudgetBytes = std::size_t(1) << 20;
    r.brick = 8;
    r.output = path("out.h5");
    std::atomic<int> calls{0};
    r.source.progress = [&](double f, const std::string&) { return ++calls < 5 || f < 0.5; };
    EXPECT_THROW(io::convertToStore(r), io::LoadCancelled);
    EXPECT_GT(calls.load(), 5);
    EXPECT_TRUE(filesStartingWith("out").empty());

    // A previous store under the name survives a failed conversion untouched.
    r.source.progress = nullptr;
    io::convertToStore(r);
    const auto before = readBytes(path("out.h5"));
    std::vector<std::uint8_t> f = readBytes(path("src.nrrd"));
    f.resize(f.size() - 5000);  // data ends early: the reader fails in the last slices
    writeBytes(path("cut.nrrd"), f);
    r.source.path = path("cut.nrrd");
    try {
        io::convertToStore(r);
        ADD_FAILURE() << "converted a truncated source";
    } catch (const Error& e) {
        EXPECT_TRUE(contains(e.what(), "cut.nrrd")) << e.what();
    }
    EXPECT_EQ(readBytes(path("out.h5")), before);
    EXPECT_EQ(filesStartingWith("out").size(), 3u);  // out.h5, out.xml, out.xdmf
}

TEST_F(Store, DamagedStoresGiveErrorsNamingTheFileAndTheBrick) {
    const glm::ivec3 dims(32, 32, 16);
    writeNrrd(path("src.nrrd"), dims, ScalarType::UInt16, generatedVoxels(dims, ScalarType::UInt16),
              glm::dmat3(1.0), glm::dvec3(0.0));
    convert(path("src.nrrd"), path("s.h5"));
    // Overwrite the middle of brick (2, 1, 0)'s compressed bytes.
    ASSERT_TRUE(corruptChunk(path("s.h5"), 0, {16, 8, 0}));
    const auto store = io::BrickStore::open(path("s.h5"));
    std::vector<std::uint8_t> brick(store->brickBytes(0, {2, 1, 0}));
    try {
        store->readBrick(0, {2, 1, 0}, brick.data());
        ADD_FAILURE() << "read a corrupt brick";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), path("s.h5"));
        EXPECT_TRUE(contains(e.reason(), "level 0 brick (2, 1, 0)")) << e.what();
        EXPECT_TRUE(contains(e.reason(), "corrupt")) << e.what();
    }
    // Its neighbours still read; loading the whole level names the brick too.
    store->readBrick(0, {1, 1, 0}, brick.data());
    const std::string e = errorOf(path("s.h5"));
    EXPECT_TRUE(contains(e, "s.h5") && contains(e, "level 0 brick (2, 1, 0)")) << e;

    // Truncated: HDF5 refuses the file; the error says so and names it.
    convert(path("src.nrrd"), path("t.h5"));
    fs::resize_file(path("t.h5"), fs::file_size(path("t.h5")) / 2);
    try {
        io::BrickStore::open(path("t.h5"));
        ADD_FAILURE() << "opened a truncated store";
    } catch (const Error& err) {
        EXPECT_EQ(err.subject(), path("t.h5"));
        EXPECT_TRUE(contains(err.reason(), "truncated")) << err.what();
    }
}

TEST_F(Store, ReadsAStoreWrittenInBigDataViewersConventions) {
    // As Fiji writes it: unsigned 16-bit data in int16 datasets, no /diaphane group, the
    // geometry only in the XML (calibration, then a translation listed before it).
    const glm::ivec3 d0(20, 12, 8), d1(10, 6, 4);
    {
        io::hdf5::Lock lock;
        io::hdf5::Handle f = io::hdf5::file(
            H5Fcreate(path("bdv.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
        io::hdf5::createGroups(f.get(), "s00", "test");
        io::hdf5::writeMatrix(f.get(), "s00/resolutions", std::vector<double>{1, 1, 1, 2, 2, 2}, 2,
                              3);
        io::hdf5::writeMatrix(f.get(), "s00/subdivisions", std::vector<int>{8, 8, 4, 8, 8, 4}, 2,
                              3);
        for (int l = 0; l < 2; ++l) {
            const glm::ivec3 d = l ? d1 : d0;
            const std::string p = "t00000/s00/" + std::to_string(l);
            io::hdf5::createGroups(f.get(), p, "test");
            const hsize_t dims[3] = {hsize_t(d.z), hsize_t(d.y), hsize_t(d.x)};
            const hsize_t chunk[3] = {4, hsize_t(std::min(8, d.y)), 8};
            io::hdf5::Handle space = io::hdf5::dataspace(H5Screate_simple(3, dims, nullptr));
            io::hdf5::Handle dcpl = io::hdf5::plist(H5Pcreate(H5P_DATASET_CREATE));
            H5Pset_chunk(dcpl.get(), 3, chunk);
            H5Pset_deflate(dcpl.get(), 6);
            io::hdf5::Handle ds =
                io::hdf5::dataset(H5Dcreate2(f.get(), (p + "/cells").c_str(), H5T_STD_I16BE,
                                             space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
            std::vector<std::uint16_t> v(std::size_t(d.x) * d.y * d.z);
            for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::uint16_t(40000 + i * (l + 1));
            // Written as the Java short bits BDV holds.
            H5Dwrite(ds.get(), H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        }
    }
    writeText(path("bdv.xml"),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<SpimData version=\"0.2\">\n"
              "<BasePath type=\"relative\">.</BasePath><SequenceDescription>"
              "<ImageLoader format=\"bdv.hdf5\"><hdf5 type=\"relative\">bdv.h5</hdf5>"
              "</ImageLoader><ViewSetups><ViewSetup><id>0</id><name>channel 1</name>"
              "<size>20 12 8</size><voxelSize><unit>mm</unit><size>0.5 0.5 2</size></voxelSize>"
              "</ViewSetup></ViewSetups><Timepoints type=\"range\"><first>0</first><last>0</last>"
              "</Timepoints></SequenceDescription><ViewRegistrations>"
              "<ViewRegistration timepoint=\"0\" setup=\"0\">"
              "<ViewTransform type=\"affine\"><Name>Translation</Name>"
              "<affine>1 0 0 10 0 1 0 20 0 0 1 30</affine></ViewTransform>"
              "<ViewTransform type=\"affine\"><Name>calibration</Name>"
              "<affine>0.5 0 0 0 0 0.5 0 0 0 0 2 0</affine></ViewTransform>"
              "</ViewRegistration></ViewRegistrations></SpimData>\n");
    for (const std::string& open : {path("bdv.h5"), path("bdv.xml")}) {
        SCOPED_TRACE(open);
        const auto store = io::BrickStore::open(open);
        EXPECT_FALSE(store->isDiaphaneStore());
        EXPECT_EQ(store->type(), ScalarType::UInt16);
        EXPECT_EQ(store->levelCount(), 2);
        EXPECT_EQ(store->level(1).dims, d1);
        EXPECT_EQ(store->level(0).brickSize, glm::ivec3(8, 8, 4));
        EXPECT_EQ(store->spacing(), glm::dvec3(0.5, 0.5, 2.0));
        EXPECT_EQ(store->origin(), glm::dvec3(10, 20, 30));
        EXPECT_FALSE(store->brickRange(0, glm::ivec3(0)));
        const std::vector<std::uint8_t> l0 = readLevel(*store, 0);
        std::uint16_t v;
        std::memcpy(&v, l0.data() + 2 * 7, 2);
        EXPECT_EQ(v, 40007);  // above 32767: the int16 bits read as unsigned
        std::memcpy(&v, l0.data() + 2 * (std::size_t(d0.x) * d0.y * d0.z - 1), 2);
        EXPECT_EQ(v, std::uint16_t(40000 + d0.x * d0.y * d0.z - 1));
        ASSERT_FALSE(store->notes().empty());
        EXPECT_TRUE(contains(store->notes().front(), "unsigned")) << store->notes().front();
    }
    // io::loadVolume opens the XML as Fiji users do.
    const io::LoadedVolume v = load(path("bdv.xml"));
    EXPECT_EQ(v.volume->dims(), d0);
    EXPECT_EQ(v.volume->origin(), glm::dvec3(10, 20, 30));
}

TEST_F(Store, OurXmlDescribesTheStoreForBigDataViewer) {
    const glm::ivec3 dims(24, 20, 10);
    writeNrrd(path("x.nrrd"), dims, ScalarType::RGB8, generatedVoxels(dims, ScalarType::RGB8),
              axes(), kOrigin);
    convert(path("x.nrrd"), path("x.h5"));
    const io::BdvDataset bdv = io::readBdvXml(path("x.xml"));
    EXPECT_EQ(fs::path(bdv.h5Path), fs::path(path("x.h5")));
    ASSERT_EQ(bdv.setups.size(), 3u);
    EXPECT_EQ(bdv.setups[1].name, "green");
    EXPECT_EQ(bdv.setups[2].size, dims);
    const glm::dmat3 a = axes();
    for (const io::BdvSetup& s : bdv.setups) {
        ASSERT_TRUE(s.hasRegistration);
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) EXPECT_NEAR(s.worldFromVoxel[c][r], a[c][r], 1e-12);
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(s.worldFromVoxel[3][r], kOrigin[r], 1e-12);
        EXPECT_NEAR(s.voxelSize.z, 1.6, 1e-12);
    }
    const std::string settings = textOf(path("x.settings.xml"));
    EXPECT_TRUE(contains(settings, "<DisplayMode>fs</DisplayMode>"));
    EXPECT_TRUE(contains(settings, "<color>-65536</color>"));  // red
    const std::string xdmf = textOf(path("x.xdmf"));
    EXPECT_TRUE(contains(xdmf, "x.h5:/t00000/s02/0/cells"));
    EXPECT_TRUE(contains(xdmf, "Dimensions=\"10 20 24\""));
}

TEST_F(Store, ConcurrentBrickReadsGiveTheSameBytes) {
    const glm::ivec3 dims(64, 64, 32);
    writeNrrd(path("c.nrrd"), dims, ScalarType::RGB8, generatedVoxels(dims, ScalarType::RGB8, 4),
              glm::dmat3(1.0), glm::dvec3(0.0));
    convert(path("c.nrrd"), path("c.h5"));
    const auto store = io::BrickStore::open(path("c.h5"));
    struct Job {
        int level;
        glm::ivec3 b;
    };
    std::vector<Job> jobs;
    std::vector<std::vector<std::uint8_t>> serial;
    for (int l = 0; l < store->levelCount(); ++l) {
        const io::BrickStoreLevel& lv = store->level(l);
        for (int z = 0; z < lv.brickCount.z; ++z)
            for (int y = 0; y < lv.brickCount.y; ++y)
                for (int x = 0; x < lv.brickCount.x; ++x) {
                    jobs.push_back({l, {x, y, z}});
                    serial.emplace_back(store->brickBytes(l, {x, y, z}));
                    store->readBrick(l, {x, y, z}, serial.back().data());
                }
    }
    std::atomic<int> mismatches{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            std::mt19937 rng{static_cast<unsigned>(t)};
            for (int n = 0; n < 3 * int(jobs.size()); ++n) {
                const std::size_t i = rng() % jobs.size();
                std::vector<std::uint8_t> b(serial[i].size());
                store->readBrick(jobs[i].level, jobs[i].b, b.data());
                if (b != serial[i]) ++mismatches;
            }
        });
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(mismatches.load(), 0);
}

TEST_F(Store, LoadVolumeTakesTheFinestLevelThatFitsTheBudget) {
    const glm::ivec3 dims(64, 64, 64);  // 512 KiB of uint16 at level 0, 64 KiB at level 1
    writeNrrd(path("v.nrrd"), dims, ScalarType::UInt16, generatedVoxels(dims, ScalarType::UInt16),
              axes(), kOrigin);
    convert(path("v.nrrd"), path("v.h5"), 16);
    io::LoadRequest r;
    r.path = path("v.h5");
    r.memoryBudgetBytes = 300 << 10;
    const io::LoadedVolume v = load(r);
    EXPECT_EQ(v.volume->dims(), glm::ivec3(32));
    EXPECT_EQ(v.metadata.downsample, glm::ivec3(2));
    EXPECT_EQ(v.metadata.sourceDims, dims);
    ASSERT_FALSE(v.metadata.warnings.empty());
    EXPECT_TRUE(contains(v.metadata.warnings.front(), "read level 1 of"))
        << v.metadata.warnings.front();
    const auto store = io::BrickStore::open(path("v.h5"));
    std::vector<std::uint8_t> l1 = readLevel(*store, 1);
    EXPECT_EQ(
        std::vector<std::uint8_t>(v.volume->bytes(), v.volume->bytes() + v.volume->byteCount()),
        l1);
    // Level 1's voxel 0 sits at the centre of level 0's first 2x2x2 box.
    const glm::dvec3 expect = kOrigin + axes() * glm::dvec3(0.5);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(v.volume->origin()[i], expect[i], 1e-9);
}

}  // namespace
}  // namespace diaphane::test
