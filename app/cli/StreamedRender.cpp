#include "StreamedRender.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/CpuRayCaster.h"
#include "core/Image.h"
#include "core/StreamedVolume.h"
#include "io/StoreBrickSource.h"

namespace diaphane::cli {
namespace {

bool isStorePath(std::string path) {
    std::transform(path.begin(), path.end(), path.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* ext : {".h5", ".hdf5", ".xml"}) {
        const std::string e(ext);
        if (path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0) {
            return true;
        }
    }
    return false;
}

double mib(std::size_t bytes) { return double(bytes) / double(1 << 20); }

double msSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

std::string framePath(const std::string& out, int frame) {
    const std::size_t dot = out.rfind('.');
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "-f%03d", frame);
    return dot == std::string::npos ? out + suffix : out.substr(0, dot) + suffix + out.substr(dot);
}

}  // namespace

std::optional<StreamPlan> planStreaming(const Args& args) {
    if (!args.has("budget-mib")) return std::nullopt;
    const std::size_t budget = std::size_t(args.getInt("budget-mib", 1024, 1, 1 << 20)) << 20;
    if (args.positional().empty() || !isStorePath(args.positional().front())) {
        std::fprintf(stderr,
                     "diaphane-cli: --budget-mib streams brick stores only; loading in "
                     "memory\n");
        return std::nullopt;
    }
    StreamPlan plan;
    plan.source = io::StoreBrickSource::open(args.positional().front());
    plan.budgetBytes = budget;
    const BrickLevel l0 = plan.source->level(0);
    const std::size_t perVoxel =
        sizeof(float) + (plan.source->type() == ScalarType::RGB8 ? sizeof(glm::vec3) : 0);
    const std::size_t full = std::size_t(l0.dims.x) * l0.dims.y * l0.dims.z * perVoxel;
    if (full <= budget) {
        std::fprintf(stderr,
                     "full resolution (%dx%dx%d, %.0f MiB as floats) fits the %.0f MiB budget: "
                     "rendering in memory\n",
                     l0.dims.x, l0.dims.y, l0.dims.z, mib(full), mib(budget));
        return std::nullopt;
    }
    // The scene (preset, transfer function, framing) from a level of at most 1/16 the budget.
    plan.proxyBudgetBytes = std::max<std::size_t>(budget / 16, std::size_t(1) << 20);
    std::fprintf(stderr,
                 "streaming %dx%dx%d %s (%.0f MiB as floats, %d levels, %dx%dx%d bricks) within "
                 "a %.0f MiB budget; the scene (preset, framing) from a coarse level:\n",
                 l0.dims.x, l0.dims.y, l0.dims.z,
                 std::string(scalarTypeName(plan.source->type())).c_str(), mib(full),
                 plan.source->levelCount(), l0.brickSize.x, l0.brickSize.y, l0.brickSize.z,
                 mib(budget));
    return plan;
}

int renderStreamed(const StreamPlan& plan, const Args& args, const Scene& scene, glm::ivec2 size,
                   const RenderSettings& settings, const ToneMapping& tone,
                   const std::string& out) {
    const auto start = std::chrono::steady_clock::now();
    StreamOptions options;
    options.budgetBytes = plan.budgetBytes;
    StreamedVolume volume(plan.source, options);
    const int maxFrames = args.getInt("stream-frames", 100, 1, 100000);
    const double interval = args.getDouble("frame-interval-ms", 0.0, 0.0, 1e6);
    const bool saveFrames = args.flag("save-frames");
    std::fprintf(stderr, "coarsest level resident: %.1f MiB, read in %.0f ms\n",
                 mib(volume.cache().coarsestBytes()), msSince(start));
    std::vector<Image> frames;
    Image image;
    int frame = 0;
    bool complete = false;
    for (; frame < maxFrames && !complete; ++frame) {
        const auto t = std::chrono::steady_clock::now();
        std::shared_ptr<const StreamedFrame> f =
            volume.frame(scene, scene.camera, size.x, size.y, settings);
        image = CpuRayCaster(*f).render(scene.camera, size.x, size.y, settings);
        complete = f->complete;
        std::fprintf(stderr, "frame %d: %d bricks in view, %d waiting; shown per level", frame,
                     f->bricksInView, f->bricksWaiting);
        for (std::size_t l = 0; l < f->shownAt.size(); ++l) {
            std::fprintf(stderr, " L%zu %d/%d", l, f->shownAt[l], f->plannedAt[l]);
        }
        const BrickCache::Stats st = volume.cache().stats();
        std::fprintf(stderr, " (shown/planned); cache %.1f of %.0f MiB; %.0f ms\n", mib(st.bytes),
                     mib(st.budgetBytes), msSince(t));
        if (saveFrames) frames.push_back(image);
        f.reset();
        if (!complete) {
            if (interval > 0.0) {
                volume.cache().waitIdleFor(interval);
            } else {
                volume.cache().waitIdle();
            }
        }
    }
    // One exposure for every frame: the converged one's.
    const ToneMapping fixed = resolvedToneMapping(tone, image);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        writePng(framePath(out, int(i)), frames[i], fixed);
    }
    writePng(out, image, fixed);
    std::printf("%s\n", out.c_str());
    const BrickCache::Stats st = volume.cache().stats();
    const double hitRate = st.hits + st.misses ? double(st.hits) / double(st.hits + st.misses) : 0;
    std::fprintf(stderr,
                 "%s after %d frames in %.0f ms; exposure %.4g (%s); bricks read %llu, evicted "
                 "%llu, request hit rate %.0f%%; cache peak %.1f MiB of the %.0f MiB budget\n",
                 complete ? "converged" : "stopped unconverged", frame, msSince(start),
                 fixed.exposure, tone.autoExposure ? "automatic" : "fixed",
                 (unsigned long long)st.loads, (unsigned long long)st.evictions, 100.0 * hitRate,
                 mib(st.peakBytes), mib(st.budgetBytes));
    return 0;
}

}  // namespace diaphane::cli
