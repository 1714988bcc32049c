#include "bench/RealScenes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bench/FrameTiming.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/Parallel.h"

#if defined(DIAPHANE_BENCH_HAVE_IO) && __has_include("io/VolumeLoader.h")
#include "io/SceneBuilder.h"
#include "io/VolumeLoader.h"
#define DIAPHANE_BENCH_REAL 1
#endif

namespace diaphane::bench {
namespace {

namespace fs = std::filesystem;

bool wanted(const RealSceneOptions& o, const std::string& id) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), id) != o.only.end();
}

double bytesOf(const std::vector<std::string>& files) {
    double n = 0.0;
    for (const std::string& f : files) {
        std::error_code ec;
        const auto s = fs::file_size(f, ec);
        if (!ec) n += double(s);
    }
    return n;
}

// The regular files of folder whose names start with prefix and end with suffix, sorted.
std::vector<std::string> filesIn(const fs::path& folder, const std::string& prefix,
                                 const std::string& suffix = {}) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && name.rfind(prefix, 0) == 0 && name.size() >= suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            out.push_back(e.path().string());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The colour stack's geometry: the cryosection box-filtered by kColourReduce, kColourSlices
// slices of the same pixel size.
constexpr int kColourReduce = 4;
constexpr int kColourSlices = 192;
constexpr double kColourPixelMm = 0.33 * kColourReduce;
const char* const kColourSection = "visible_human_png/vhf_fullcolor_slice_kohnech/avf1432a.png";

// Writes the assembled colour stack (PNG slices) into folder unless it is there already.
void assembleColourStack(const fs::path& section, const fs::path& folder, int threads) {
    if (fs::exists(folder / "done")) return;
    fs::create_directories(folder);
    // The section with its background (gel, film border, scale) masked, as a user loads it.
    io::LoadRequest request;
    request.path = section.string();
    request.spacing = glm::dvec3(kColourPixelMm / kColourReduce);  // 0.33 mm cryosection pixels
    request.stack.maskBackground = true;
    const io::LoadedVolume loaded = io::loadVolume(request);
    const Volume& v = *loaded.volume;
    const glm::ivec3 d = v.dims();
    const int w = d.x / kColourReduce, h = d.y / kColourReduce;
    std::vector<glm::vec3> small(std::size_t(w) * h, glm::vec3(0.0f));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec3 sum(0.0f);
            for (int b = 0; b < kColourReduce; ++b)
                for (int a = 0; a < kColourReduce; ++a) {
                    sum += glm::vec3(v.color(x * kColourReduce + a, y * kColourReduce + b, 0));
                }
            small[std::size_t(y) * w + x] = sum / float(kColourReduce * kColourReduce);
        }
    parallelFor(kColourSlices, threads, [&](int k) {
        // Ellipsoidal profile: full size in the middle, 45% at the ends.
        const double z = (k + 0.5) / kColourSlices * 2.0 - 1.0;
        const double scale = std::sqrt(1.0 - 0.8 * z * z);
        Rgba8Image img;
        img.width = w;
        img.height = h;
        img.rgba.assign(std::size_t(w) * h * 4, 0);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double sx = (x + 0.5 - 0.5 * w) / scale + 0.5 * w - 0.5;
                const double sy = (y + 0.5 - 0.5 * h) / scale + 0.5 * h - 0.5;
                std::uint8_t* p = &img.rgba[4 * (std::size_t(y) * w + x)];
                p[3] = 255;
                if (sx < 0 || sy < 0 || sx > w - 1 || sy > h - 1) continue;
                const int x0 = std::min(int(sx), w - 2), y0 = std::min(int(sy), h - 2);
                const float fx = float(sx - x0), fy = float(sy - y0);
                auto at = [&](int xx, int yy) { return small[std::size_t(yy) * w + xx]; };
                const glm::vec3 c = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                                    fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
                for (int ch = 0; ch < 3; ++ch) {
                    p[ch] = std::uint8_t(std::clamp(std::lround(c[ch]), 0L, 255L));
                }
            }
        char name[64];
        std::snprintf(name, sizeof name, "slice-%03d.png", k);
        writePng((folder / name).string(), img);
    });
    std::FILE* f = std::fopen((folder / "done").c_str(), "w");
    if (f) {
        std::fputs("assembled by diaphane-cli bench (app/bench/src/RealScenes.cpp)\n", f);
        std::fclose(f);
    }
}

#ifdef DIAPHANE_BENCH_REAL
RealScene loadReal(const std::string& id, const std::string& what, const io::LoadRequest& request,
                   const std::string& format, std::vector<std::string> files) {
    RealScene r;
    r.source = request.path;
    r.format = format;
    const auto start = std::chrono::steady_clock::now();
    const io::LoadedVolume loaded = io::loadVolume(request);
    r.loadMs = msSince(start);
    r.reload = [request] {
        const auto again = std::chrono::steady_clock::now();
        io::loadVolume(request);
        return msSince(again);
    };
    io::BuiltScene built = io::buildScene(loaded);
    r.bench.id = id;
    r.bench.scene = std::move(built.scene);
    // Ambient 0, as every bench scene: the path tracer's ambient is a shadowed environment.
    r.bench.scene.lighting.ambient = glm::vec3(0.0f);
    r.sourceBytes = bytesOf(files);
    if (format.rfind("DICOM", 0) == 0) r.dicomFiles = files;
    const glm::ivec3 d = loaded.volume->dims();
    const glm::dvec3 sp = loaded.volume->spacing();
    char text[320];
    std::snprintf(text, sizeof text, "%s, %dx%dx%d %s, %.3gx%.3gx%.3g mm, preset '%s'",
                  what.c_str(), d.x, d.y, d.z,
                  std::string(scalarTypeName(loaded.volume->type())).c_str(), sp.x, sp.y, sp.z,
                  built.preset.c_str());
    r.bench.description = text;
    r.bench.editMaterial = 0;
    for (std::size_t i = 0; i < r.bench.scene.materials.size(); ++i) {
        if (r.bench.scene.materials[i].name == "skin") r.bench.editMaterial = int(i);
    }
    return r;
}
#endif

}  // namespace

std::vector<RealScene> makeRealScenes(const RealSceneOptions& o, std::vector<std::string>& notes) {
    std::vector<RealScene> out;
#ifdef DIAPHANE_BENCH_REAL
    const fs::path root = o.dataRoot;
    auto attempt = [&](const std::string& id, const fs::path& path, auto&& make) {
        if (!wanted(o, id)) return;
        if (o.dataRoot.empty() || !fs::exists(path)) {
            notes.push_back(id + " skipped: " +
                            (o.dataRoot.empty() ? std::string("no data folder")
                                                : path.string() + " does not exist"));
            return;
        }
        try {
            out.push_back(make());
        } catch (const std::exception& e) {
            notes.push_back(id + " skipped: " + e.what());
        }
    };
    attempt("lidc-chest", root / "lidc_idri_0314_ct_subset", [&] {
        io::LoadRequest r;
        r.path = (root / "lidc_idri_0314_ct_subset").string();
        r.threads = o.threads;
        // The series' .dcm files: the folder also holds a licence and a read-me.
        return loadReal("lidc-chest", "LIDC-IDRI-0314 chest CT", r,
                        "DICOM, implicit VR little endian", filesIn(r.path, "", ".dcm"));
    });
    attempt("totalseg-ct", root / "totalseg_example/example_ct_dicom", [&] {
        io::LoadRequest r;
        r.path = (root / "totalseg_example/example_ct_dicom").string();
        r.threads = o.threads;
        RealScene s = loadReal("totalseg-ct", "TotalSegmentator example CT", r,
                               "DICOM, JPEG 2000 lossless", filesIn(r.path, "CT."));
        // DCMTK 3.6.7 has no JPEG 2000 decoder: its throughput is measured on the decompressed
        // copy of the same slices.
        s.dicomFiles = filesIn(root / "totalseg_example/example_ct_dicom_uncompressed_gdcm", "CT.");
        s.dicomNote =
            "DCMTK 3.6.7 has no JPEG 2000 decoder: its decode of the same slices, "
            "decompressed by GDCM";
        return s;
    });
    attempt("cthead", root / "stanford_cthead/CThead.nhdr", [&] {
        io::LoadRequest r;
        r.path = (root / "stanford_cthead/CThead.nhdr").string();
        r.threads = o.threads;
        return loadReal("cthead", "Stanford CT head", r, "NRRD header + 113 raw big-endian files",
                        filesIn(root / "stanford_cthead", "CThead."));
    });
    attempt("vh-colour", root / kColourSection, [&] {
        const fs::path folder = fs::path(o.workDir) / "vh-colour-stack";
        assembleColourStack(root / kColourSection, folder, o.threads);
        io::LoadRequest r;
        r.path = folder.string();
        r.threads = o.threads;
        r.spacing = glm::dvec3(kColourPixelMm);
        r.stack.maskBackground = true;
        std::vector<std::string> files = filesIn(folder, "slice-");
        return loadReal("vh-colour",
                        "colour stack assembled from one Visible Human Female cryosection "
                        "(synthetic along z)",
                        r, "PNG slice stack (assembled)", std::move(files));
    });
#else
    (void)o;
    notes.push_back("real scenes skipped: this build has no file readers (core/io)");
#endif
    return out;
}

BenchScene resampledTo(const BenchScene& in, int n) {
    const Volume& v = *in.scene.volume;
    const glm::ivec3 d = v.dims();
    auto out = std::make_shared<Volume>(glm::ivec3(n), v.type());
    const glm::dvec3 f = glm::dvec3(d) / double(n);
    out->setSpacing(v.spacing() * f);
    out->setDirection(v.direction());
    out->setOrigin(v.worldFromVoxel(0.5 * f - 0.5));
    out->description = v.description;
    std::uint8_t* bytes = out->bytes();
    (void)bytes;  // one writer per slice below; the copy-on-write happened here
    parallelFor(n, 0, [&](int k) {
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const glm::vec3 p = glm::vec3((glm::dvec3(i, j, k) + 0.5) * f - 0.5);
                if (v.isColor()) {
                    const glm::vec3 c = v.sampleColorLinear(p);
                    out->setColor(i, j, k, glm::u8vec3(glm::clamp(glm::round(c), 0.0f, 255.0f)));
                } else {
                    const float s = v.sampleLinear(p);
                    out->setScalar(i, j, k, v.type() == ScalarType::Float32 ? s : std::round(s));
                }
            }
    });
    BenchScene r = in;
    r.id = in.id + "@" + std::to_string(n);
    r.scene.volume = out;
    r.description = in.description + "; resampled to " + std::to_string(n) + "^3 (trilinear)";
    return r;
}

}  // namespace diaphane::bench
