#include "IoTestUtil.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/Error.h"
#include "core/Image.h"
#include "io/VolumeLoader.h"
#include "support/TestSupport.h"

namespace diaphane::test {

std::optional<std::string> dataPath(const std::string& sub) {
    const auto root = testDataRoot();
    if (!root) return std::nullopt;
    const std::string p = *root + "/" + sub;
    std::error_code ec;
    if (!std::filesystem::exists(p, ec)) return std::nullopt;
    return p;
}

std::optional<std::string> pydicomDir() {
    const std::string p = "/usr/lib/python3/dist-packages/pydicom/data/test_files";
    std::error_code ec;
    if (!std::filesystem::is_directory(p, ec)) return std::nullopt;
    return p;
}

io::LoadedVolume load(const std::string& path) {
    io::LoadRequest r;
    r.path = path;
    return io::loadVolume(r);
}

io::LoadedVolume load(const io::LoadRequest& request) { return io::loadVolume(request); }

std::string errorOf(const io::LoadRequest& request) {
    try {
        io::loadVolume(request);
    } catch (const Error& e) {
        return e.what();
    }
    return "(loaded)";
}

std::string errorOf(const std::string& path) {
    io::LoadRequest r;
    r.path = path;
    return errorOf(r);
}

void TempDirTest::SetUp() { dir_ = makeTempDir(prefix_); }

void TempDirTest::TearDown() { std::filesystem::remove_all(dir_); }

std::size_t worldMismatches(const Volume& a, const Volume& b, double maxDiff, std::size_t* compared,
                            double tol) {
    const glm::ivec3 d = a.dims();
    std::size_t bad = 0, n = 0;
    const glm::dmat4 map = b.voxelFromWorld() * a.worldFromVoxel();
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const glm::dvec3 v = glm::dvec3(map * glm::dvec4(i, j, k, 1.0));
                const glm::ivec3 r(std::lround(v.x), std::lround(v.y), std::lround(v.z));
                ++n;
                if (glm::any(glm::greaterThan(glm::abs(v - glm::dvec3(r)), glm::dvec3(tol))) ||
                    !b.contains(r.x, r.y, r.z)) {
                    ++bad;
                    continue;
                }
                if (a.isColor() && b.isColor()) {
                    const glm::ivec3 ca(a.color(i, j, k)), cb(b.color(r.x, r.y, r.z));
                    if (glm::any(glm::greaterThan(glm::abs(ca - cb), glm::ivec3(int(maxDiff)))))
                        ++bad;
                } else if (std::abs(double(a.scalar(i, j, k)) - b.scalar(r.x, r.y, r.z)) >
                           maxDiff) {
                    ++bad;
                }
            }
    if (compared) *compared = n;
    return bad;
}

bool sameVoxels(const Volume& a, const Volume& b) {
    return a.dims() == b.dims() && a.type() == b.type() && a.byteCount() == b.byteCount() &&
           std::equal(a.bytes(), a.bytes() + a.byteCount(), b.bytes());
}

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
}

std::vector<std::uint8_t> readBytes(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::vector<std::uint8_t> gzipBytes(const std::vector<std::uint8_t>& raw) {
    z_stream z{};
    deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
    std::vector<std::uint8_t> out(deflateBound(&z, uLong(raw.size())) + 64);
    z.next_in = const_cast<Bytef*>(raw.data());
    z.avail_in = uInt(raw.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

std::vector<std::uint8_t> bmpBytes(int w, int h, const std::vector<std::uint8_t>& rgb,
                                   bool palette8) {
    const int bpp = palette8 ? 8 : 24;
    const int stride = ((w * bpp + 31) / 32) * 4;
    const int paletteBytes = palette8 ? 256 * 4 : 0;
    const std::uint32_t offset = 14 + 40 + std::uint32_t(paletteBytes);
    std::vector<std::uint8_t> b(offset + std::size_t(stride) * std::size_t(h), 0);
    auto put32 = [&](std::size_t at, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = std::uint8_t(v >> (8 * i));
    };
    b[0] = 'B';
    b[1] = 'M';
    put32(2, std::uint32_t(b.size()));
    put32(10, offset);
    put32(14, 40);
    put32(18, std::uint32_t(w));
    put32(22, std::uint32_t(h));
    b[26] = 1;
    b[28] = std::uint8_t(bpp);
    if (palette8) {
        for (int i = 0; i < 256; ++i) {
            b[54 + 4 * std::size_t(i)] = b[55 + 4 * std::size_t(i)] = b[56 + 4 * std::size_t(i)] =
                std::uint8_t(i);
        }
    }
    for (int y = 0; y < h; ++y) {
        std::uint8_t* row = b.data() + offset + std::size_t(h - 1 - y) * std::size_t(stride);
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = &rgb[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3];
            if (palette8) {
                row[x] = p[0];
            } else {
                row[3 * x] = p[2];
                row[3 * x + 1] = p[1];
                row[3 * x + 2] = p[0];
            }
        }
    }
    return b;
}

void writeRgbPng(const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgb) {
    Rgba8Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(std::size_t(w) * std::size_t(h) * 4);
    for (std::size_t i = 0; i < std::size_t(w) * std::size_t(h); ++i) {
        for (int c = 0; c < 3; ++c) img.rgba[4 * i + std::size_t(c)] = rgb[3 * i + std::size_t(c)];
        img.rgba[4 * i + 3] = 255;
    }
    writePng(path, img);
}

}  // namespace diaphane::test
