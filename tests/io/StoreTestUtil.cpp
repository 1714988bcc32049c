#include "StoreTestUtil.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include <hdf5.h>

#include <fstream>

#include "Hdf5.h"
#include "IoTestUtil.h"

namespace diaphane::test {
namespace {

// xorshift32 of a scrambled index: deterministic noise.
std::uint32_t hash(std::uint32_t x) {
    x = x * 2654435761u + 0x9e3779b9u;
    x ^= x << 13;
    x ^= x >> 17;
    return x ^ (x << 5);
}

}  // namespace

std::vector<std::uint8_t> generatedVoxels(glm::ivec3 d, ScalarType type, unsigned seed) {
    const std::size_t n = std::size_t(d.x) * std::size_t(d.y) * std::size_t(d.z);
    std::vector<std::uint8_t> out(n * bytesPerVoxel(type));
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const std::size_t idx = (std::size_t(k) * d.y + j) * d.x + i;
                const std::uint32_t h = hash(std::uint32_t(idx) + seed * 0x85ebca6bu);
                // A ball of higher values, a gradient and noise; zero in one corner region so
                // that some bricks are empty.
                const double r = glm::length(glm::dvec3(i, j, k) - glm::dvec3(d) * 0.5) /
                                 (0.4 * double(std::max({d.x, d.y, d.z})));
                const bool empty = i < d.x / 2 && j < d.y / 2 && k < d.z / 2;
                const double base = empty ? 0.0 : (r < 1.0 ? 0.7 : 0.2) + 0.1 * double(i) / d.x;
                const double noise = empty ? 0.0 : double(h % 1000) / 1000.0 * 0.1;
                const double v = base + noise;  // 0 .. ~1
                std::uint8_t* p = out.data() + idx * bytesPerVoxel(type);
                switch (type) {
                    case ScalarType::UInt8:
                        *p = std::uint8_t(std::lround(v * 250));
                        break;
                    case ScalarType::Int16: {
                        const auto s = std::int16_t(empty ? 0 : std::lround(v * 3000 - 1024));
                        std::memcpy(p, &s, 2);
                        break;
                    }
                    case ScalarType::UInt16: {
                        const auto s = std::uint16_t(std::lround(v * 60000));
                        std::memcpy(p, &s, 2);
                        break;
                    }
                    case ScalarType::RGB8:
                        p[0] = std::uint8_t(std::lround(v * 250));
                        p[1] = std::uint8_t(empty ? 0 : (h >> 8) % 200);
                        p[2] = std::uint8_t(empty ? 0 : std::lround(255 * double(k) / d.z));
                        break;
                    default:
                        break;
                }
            }
    return out;
}

void writeNrrd(const std::string& path, glm::ivec3 d, ScalarType type,
               const std::vector<std::uint8_t>& voxels, const glm::dmat3& axes, glm::dvec3 origin) {
    std::ostringstream h;
    h.precision(17);
    const bool rgb = type == ScalarType::RGB8;
    const char* t = type == ScalarType::Int16    ? "short"
                    : type == ScalarType::UInt16 ? "ushort"
                                                 : "uchar";
    h << "NRRD0004\ntype: " << t << "\ndimension: " << (rgb ? 4 : 3)
      << "\nsizes: " << (rgb ? "3 " : "") << d.x << " " << d.y << " " << d.z << "\n";
    if (rgb) h << "kinds: RGB-Color domain domain domain\n";
    h << "endian: little\nencoding: raw\nspace: left-posterior-superior\nspace directions: "
      << (rgb ? "none " : "");
    for (int a = 0; a < 3; ++a) {
        h << "(" << axes[a].x << "," << axes[a].y << "," << axes[a].z << ")"
          << (a < 2 ? " " : "\n");
    }
    h << "space origin: (" << origin.x << "," << origin.y << "," << origin.z << ")\n\n";
    const std::string head = h.str();
    std::vector<std::uint8_t> f(head.begin(), head.end());
    f.insert(f.end(), voxels.begin(), voxels.end());
    writeBytes(path, f);
}

std::vector<std::uint8_t> readLevel(const io::BrickStore& store, int level, bool labels) {
    const io::BrickStoreLevel& l = store.level(level);
    const std::size_t bpv = bytesPerVoxel(labels ? store.labelType() : store.type());
    std::vector<std::uint8_t> out(std::size_t(l.dims.x) * l.dims.y * l.dims.z * bpv);
    for (int bz = 0; bz < l.brickCount.z; ++bz)
        for (int by = 0; by < l.brickCount.y; ++by)
            for (int bx = 0; bx < l.brickCount.x; ++bx) {
                const glm::ivec3 b(bx, by, bz);
                const io::VoxelBox box = store.brickBox(level, b);
                const glm::ivec3 e = box.size();
                std::vector<std::uint8_t> brick(std::size_t(e.x) * e.y * e.z * bpv);
                if (labels) {
                    store.readLabelBrick(level, b, brick.data());
                } else {
                    store.readBrick(level, b, brick.data());
                }
                for (int z = 0; z < e.z; ++z)
                    for (int y = 0; y < e.y; ++y)
                        std::memcpy(out.data() + ((std::size_t(box.begin.z + z) * l.dims.y +
                                                   std::size_t(box.begin.y + y)) *
                                                      l.dims.x +
                                                  std::size_t(box.begin.x)) *
                                                     bpv,
                                    brick.data() + ((std::size_t(z) * e.y + y) * e.x) * bpv,
                                    std::size_t(e.x) * bpv);
            }
    return out;
}

std::vector<std::uint8_t> referenceHalf(const std::vector<std::uint8_t>& in, glm::ivec3 d,
                                        int channels, int esize, bool isSigned, bool labels,
                                        glm::ivec3& od) {
    glm::ivec3 step;
    for (int a = 0; a < 3; ++a) {
        step[a] = d[a] > 1 ? 2 : 1;
        od[a] = (d[a] + step[a] - 1) / step[a];
    }
    auto get = [&](int i, int j, int k, int c) -> long long {
        const std::uint8_t* p =
            in.data() + (((std::size_t(k) * d.y + j) * d.x + i) * channels + c) * esize;
        if (esize == 1) return *p;
        if (isSigned) {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    };
    std::vector<std::uint8_t> out(std::size_t(od.x) * od.y * od.z * channels * esize);
    for (int k = 0; k < od.z; ++k)
        for (int j = 0; j < od.y; ++j)
            for (int i = 0; i < od.x; ++i)
                for (int c = 0; c < channels; ++c) {
                    std::map<long long, int> counts;
                    long long sum = 0;
                    int n = 0;
                    for (int z = k * step.z; z < std::min(d.z, k * step.z + step.z); ++z)
                        for (int y = j * step.y; y < std::min(d.y, j * step.y + step.y); ++y)
                            for (int x = i * step.x; x < std::min(d.x, i * step.x + step.x); ++x) {
                                const long long v = get(x, y, z, c);
                                sum += v;
                                ++n;
                                ++counts[v];
                            }
                    long long r;
                    if (labels) {
                        r = counts.begin()->first;
                        int best = 0;
                        for (const auto& [v, cnt] : counts) {
                            if (cnt > best) {
                                best = cnt;
                                r = v;
                            }
                        }
                    } else {
                        r = std::llround(double(sum) / double(n));  // half away from zero
                    }
                    std::uint8_t* p =
                        out.data() +
                        (((std::size_t(k) * od.y + j) * od.x + i) * channels + c) * esize;
                    if (esize == 1) {
                        *p = std::uint8_t(r);
                    } else if (isSigned) {
                        const auto v = std::int16_t(r);
                        std::memcpy(p, &v, 2);
                    } else {
                        const auto v = std::uint16_t(r);
                        std::memcpy(p, &v, 2);
                    }
                }
    return out;
}

bool corruptChunk(const std::string& h5Path, int level, glm::ivec3 at) {
    haddr_t addr = HADDR_UNDEF;
    {
        io::hdf5::Lock lock;
        io::hdf5::Handle f = io::hdf5::file(H5Fopen(h5Path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
        const std::string dataset = "t00000/s00/" + std::to_string(level) + "/cells";
        io::hdf5::Handle d = io::hdf5::dataset(H5Dopen2(f.get(), dataset.c_str(), H5P_DEFAULT));
        const hsize_t offset[3] = {hsize_t(at.z), hsize_t(at.y), hsize_t(at.x)};
        unsigned mask;
        hsize_t size = 0;
        H5Dget_chunk_info_by_coord(d.get(), offset, &mask, &addr, &size);
    }
    if (addr == HADDR_UNDEF) return false;
    std::fstream f(h5Path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(addr + 20));
    const char junk[40] = "garbage garbage garbage garbage garbage";
    f.write(junk, sizeof junk);
    return bool(f);
}

}  // namespace diaphane::test
