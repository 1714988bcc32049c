#include "bench/BenchScenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "core/Error.h"
#include "core/Phantoms.h"

#if defined(DIAPHANE_BENCH_HAVE_IO) && __has_include("io/VolumeLoader.h")
#include "io/VolumeLoader.h"
#define DIAPHANE_BENCH_CT 1
#endif

namespace diaphane::bench {
namespace {

constexpr double kAzimuthDeg = 30.0;
constexpr double kElevationDeg = 15.0;
const char* const kCtFolder = "lidc_idri_0314_ct_subset";
constexpr double kCtAzimuthDeg = 20.0;
constexpr double kCtElevationDeg = 60.0;

void fixCameraAndLight(Scene& scene, double azimuthDeg = kAzimuthDeg,
                       double elevationDeg = kElevationDeg) {
    glm::dvec3 lo, hi;
    scene.worldBounds(lo, hi);
    scene.camera = Camera();
    scene.camera.frame(lo, hi);
    scene.camera.orbit(azimuthDeg, elevationDeg);
    scene.lighting.lights = {defaultLight()};
    scene.lighting.ambient = glm::vec3(0.0f);
}

int materialIndex(const Scene& scene, const std::string& name) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        if (scene.materials[i].name == name) return int(i);
    }
    return 0;
}

#ifdef DIAPHANE_BENCH_CT

// Box-filters a volume toward cubic voxels with about maxDim along the largest extent (a 512^2
// CT would make the reference take hours on two cores); the physical box stays the same.
std::shared_ptr<Volume> downsampled(const Volume& in, int maxDim) {
    const glm::ivec3 d = in.dims();
    const glm::dvec3 extent = glm::dvec3(d) * in.spacing();
    const double target = std::max({extent.x, extent.y, extent.z}) / maxDim;
    glm::ivec3 f;
    for (int a = 0; a < 3; ++a) {
        f[a] = std::clamp(int(std::lround(target / in.spacing()[a])), 1, std::max(1, d[a]));
    }
    const glm::ivec3 out = glm::max(d / f, glm::ivec3(1));
    auto v = std::make_shared<Volume>(
        out, in.type() == ScalarType::RGB8 ? ScalarType::Float32 : in.type());
    v->setSpacing(in.spacing() * glm::dvec3(f));
    v->setDirection(in.direction());
    // The centre of output voxel 0 is the mean of the input voxels it covers.
    const glm::dvec3 firstCentre(0.5 * (f.x - 1), 0.5 * (f.y - 1), 0.5 * (f.z - 1));
    v->setOrigin(in.worldFromVoxel(firstCentre));
    v->description = in.description;
    for (int k = 0; k < out.z; ++k)
        for (int j = 0; j < out.y; ++j)
            for (int i = 0; i < out.x; ++i) {
                double sum = 0.0;
                for (int c = 0; c < f.z; ++c)
                    for (int b = 0; b < f.y; ++b)
                        for (int a = 0; a < f.x; ++a) {
                            sum += in.scalar(i * f.x + a, j * f.y + b, k * f.z + c);
                        }
                v->setScalar(i, j, k, float(sum / double(f.x * f.y * f.z)));
            }
    return v;
}

// Bone, muscle and skin in Hounsfield units, opacities per reference step (the CT's smallest
// spacing after downsampling, about 2.5 mm): skin is the soft-tissue band next to air, muscle
// faint so bone shows through, bone nearly opaque.
std::vector<Material> boneMuscleSkin() {
    return {makeMaterial("skin", -250, -20, 80, 0.25f, {0.9f, 0.7f, 0.6f}, 0.9f, 1.40f),
            makeMaterial("muscle", 10, 120, 30, 0.04f, {0.8f, 0.35f, 0.3f}, 0.85f, 1.38f),
            makeMaterial("bone", 250, 3000, 120, 0.8f, {0.95f, 0.92f, 0.85f}, 0.95f, 1.55f)};
}
#endif

}  // namespace

std::string defaultDataRoot() {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("DIAPHANE_TEST_DATA"); env && *env) {
        candidates.push_back(env);
    }
#ifdef DIAPHANE_BENCH_DEFAULT_DATA
    candidates.push_back(DIAPHANE_BENCH_DEFAULT_DATA);
#endif
    candidates.push_back("../shared/data");
    for (const std::string& c : candidates) {
        std::error_code ec;
        if (std::filesystem::is_directory(c, ec)) {
            return std::filesystem::weakly_canonical(c, ec).string();
        }
    }
    return {};
}

BenchScene benchPhantom(const std::string& name, bool color, int size) {
    PhantomOptions options;
    options.color = color;
    options.size = size;
    BenchScene s;
    s.id = name + (color ? "-colour" : "");
    s.scene = makePhantom(name, options);
    const glm::ivec3 d = s.scene.volume->dims();
    s.description = name + " phantom" +
                    (color ? " (RGB8 colour, classified by luminance)" : " (int16 HU-like)") +
                    ", " + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" +
                    std::to_string(d.z) + " voxels";
    fixCameraAndLight(s.scene);
    s.editMaterial = materialIndex(s.scene, "skin");
    return s;
}

std::vector<BenchScene> makeBenchScenes(const BenchPlan& plan, const BenchOptions& options,
                                        std::vector<std::string>& notes) {
    std::vector<BenchScene> scenes;
    scenes.push_back(benchPhantom("head", false, plan.phantomSize));
    if (plan.colorScenes) {
        scenes.push_back(benchPhantom("head", true, plan.phantomSize));
        scenes.push_back(benchPhantom("hand", true, plan.phantomSize));
    }
    if (!plan.ctScene) return scenes;
    const std::filesystem::path ct = std::filesystem::path(options.dataRoot) / kCtFolder;
    if (options.dataRoot.empty() || !std::filesystem::is_directory(ct)) {
        notes.push_back("LIDC CT scene skipped: " +
                        (options.dataRoot.empty() ? std::string("no data folder given")
                                                  : ct.string() + " does not exist") +
                        ".");
        return scenes;
    }
#ifdef DIAPHANE_BENCH_CT
    try {
        io::LoadRequest request;
        request.path = ct.string();
        request.resampleIrregularSpacing = true;
        const io::LoadedVolume loaded = io::loadVolume(request);
        const Volume& full = *loaded.volume;
        BenchScene s;
        s.id = "lidc-ct";
        // The subset is a 48 mm slab of the chest: at least 128 voxels across keeps the ribs,
        // and it is seen from above the slab so the axial anatomy shows.
        s.scene.volume = downsampled(full, std::max(128, plan.phantomSize));
        s.scene.materials = boneMuscleSkin();
        fixCameraAndLight(s.scene, kCtAzimuthDeg, kCtElevationDeg);
        s.editMaterial = materialIndex(s.scene, "skin");
        const glm::ivec3 d0 = full.dims(), d = s.scene.volume->dims();
        char text[256];
        std::snprintf(text, sizeof text,
                      "LIDC-IDRI-0314 chest CT subset (%dx%dx%d, box-filtered to %dx%dx%d, "
                      "%.2fx%.2fx%.2f mm), bone/muscle/skin in HU",
                      d0.x, d0.y, d0.z, d.x, d.y, d.z, s.scene.volume->spacing().x,
                      s.scene.volume->spacing().y, s.scene.volume->spacing().z);
        s.description = text;
        scenes.push_back(std::move(s));
    } catch (const Error& e) {
        notes.push_back(std::string("LIDC CT scene skipped: ") + e.what());
    }
#else
    notes.push_back("LIDC CT scene skipped: this build has no file readers (core/io).");
#endif
    return scenes;
}

}  // namespace diaphane::bench
