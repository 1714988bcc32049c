#include "core/StreamedVolume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "core/Error.h"
#include "core/Methods.h"

namespace diaphane {
namespace {

// Widens each brick's range by its 26 neighbours' (trilinear samples near a face read them).
std::vector<glm::vec2> withNeighbours(const BrickLevel& l, const std::vector<glm::vec2>& own) {
    std::vector<glm::vec2> out(own.size());
    for (int i = 0; i < l.bricks(); ++i) {
        const glm::ivec3 b = l.brickOf(i);
        glm::vec2 r = own[std::size_t(i)];
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const glm::ivec3 n = b + glm::ivec3(dx, dy, dz);
                    if (glm::any(glm::lessThan(n, glm::ivec3(0))) ||
                        glm::any(glm::greaterThanEqual(n, l.brickCount)))
                        continue;
                    const glm::vec2 o = own[std::size_t(l.brickIndex(n))];
                    r = {std::min(r.x, o.x), std::max(r.y, o.y)};
                }
        out[std::size_t(i)] = r;
    }
    return out;
}

}  // namespace

StreamedVolume::StreamedVolume(std::shared_ptr<const BrickSource> source,
                               const StreamOptions& options)
    : source_(std::move(source)), options_(options) {
    for (int l = 0; l < source_->levelCount(); ++l) levels_.push_back(source_->level(l));
    const glm::ivec3 bs = levels_.front().brickSize;
    if (bs.x != bs.y || bs.y != bs.z) {
        throw Error("streaming needs cubic bricks at level 0; these are " + std::to_string(bs.x) +
                    "x" + std::to_string(bs.y) + "x" + std::to_string(bs.z) +
                    " (convert the store again with diaphane-cli convert --brick N)");
    }
    worldFromVoxel_ = source_->worldFromVoxel();
    spacing_ = source_->spacing();
    referenceStep_ = std::min({spacing_.x, spacing_.y, spacing_.z});
    // Stored ranges; a source without them (BigDataViewer's own files) shows every brick.
    const std::optional<glm::dvec2> range = source_->valueRange();
    valueRange_ = range.value_or(glm::dvec2(0.0));
    bool haveRange = bool(range);
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        std::vector<glm::vec2> own(std::size_t(levels_[l].bricks()));
        std::vector<float> middle(own.size());
        for (int i = 0; i < levels_[l].bricks(); ++i) {
            const auto r = source_->brickRange(int(l), levels_[l].brickOf(i));
            own[std::size_t(i)] = r.value_or(
                glm::vec2(-std::numeric_limits<float>::max(), std::numeric_limits<float>::max()));
            middle[std::size_t(i)] = r ? 0.5f * (r->x + r->y) : 0.0f;
            if (l == 0 && r && !range) {
                valueRange_ = haveRange ? glm::dvec2(std::min(valueRange_.x, double(r->x)),
                                                     std::max(valueRange_.y, double(r->y)))
                                        : glm::dvec2(r->x, r->y);
                haveRange = true;
            }
        }
        apronRanges_.push_back(withNeighbours(levels_[l], own));
        middles_.push_back(std::move(middle));
    }
    cache_ = std::make_unique<BrickCache>(source_, options_.budgetBytes);
    const BrickLevel& l0 = levels_.front();
    blocks_ = BlockGrid(bs.x, l0.brickCount, apronRanges_.front());
}

void StreamedVolume::classify(const Scene& scene, double stepMm) {
    if (classification_ && scene.transferFunction == transferFunction_ &&
        scene.materials == materials_ && classification_->tabulatedStepMm() == stepMm) {
        return;
    }
    transferFunction_ = scene.transferFunction;
    materials_ = scene.materials;
    auto c = std::make_shared<Classification>(transferFunction_, materials_, valueRange_,
                                              referenceStep_);
    c->tabulateStep(stepMm);
    classification_ = c;
    visible_.assign(levels_.size(), {});
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        visible_[l].resize(apronRanges_[l].size());
        for (std::size_t i = 0; i < apronRanges_[l].size(); ++i) {
            const glm::vec2 r = glm::clamp(apronRanges_[l][i], glm::vec2(float(valueRange_.x)),
                                           glm::vec2(float(valueRange_.y)));
            visible_[l][i] = c->anyVisible(r.x, r.y) ? 1 : 0;
        }
    }
}

std::shared_ptr<const StreamedFrame> StreamedVolume::frame(const Scene& scene, const Camera& camera,
                                                           int width, int height,
                                                           const RenderSettings& settings) {
    cache_->rethrowLoadError();
    if (settings.method != Method::Unlit && settings.method != Method::Phong) {
        throw Error("a streamed volume renders with methods unlit and phong, not '" +
                    std::string(methodName(settings.method)) + "'");
    }
    classify(scene, settings.stepFactor * referenceStep_);
    const int coarsest = int(levels_.size()) - 1;
    const BrickLevel& l0 = levels_.front();
    const int n0 = l0.bricks();

    // The visible level-0 bricks in view, their distance and the level their voxels ask for.
    struct Candidate {
        int brick;
        double distance;
        int level;
    };
    std::vector<Candidate> inView;
    const glm::dvec3 eye = camera.eye();
    const double tanHalf = std::tan(glm::radians(camera.fovYDeg) * 0.5);
    for (int i = 0; i < n0; ++i) {
        if (!visible_[0][std::size_t(i)]) continue;
        const glm::ivec3 b = l0.brickOf(i);
        const glm::dvec3 lo = glm::dvec3(l0.brickBegin(b)) - 0.5;
        const glm::dvec3 hi = lo + glm::dvec3(l0.brickExtent(b));
        glm::dvec2 pmin(std::numeric_limits<double>::max()), pmax(-pmin);
        int behind = 0;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 v(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
            glm::dvec2 px;
            if (!camera.pixelOf(glm::dvec3(worldFromVoxel_ * glm::dvec4(v, 1.0)), width, height,
                                px)) {
                ++behind;
                continue;
            }
            pmin = glm::min(pmin, px);
            pmax = glm::max(pmax, px);
        }
        // Out of view: every corner behind the eye, or all in front and off one side.
        if (behind == 8) continue;
        if (!behind && (pmax.x < 0 || pmax.y < 0 || pmin.x > width || pmin.y > height)) continue;
        const glm::dvec3 centre = glm::dvec3(worldFromVoxel_ * glm::dvec4(0.5 * (lo + hi), 1.0));
        const double distance = glm::length(centre - eye);
        // Pixels one level-0 voxel covers at the brick's centre.
        const double viewHeight = camera.projection == Projection::Orthographic
                                      ? camera.orthoHeight
                                      : 2.0 * std::max(distance, 1e-6) * tanHalf;
        const double pixels = referenceStep_ * height / viewHeight;
        int level = 0;
        if (options_.voxelPixels > 0.0) {
            while (level < coarsest && pixels * levels_[std::size_t(level + 1)].factor.x <=
                                           options_.voxelPixels + 1e-9) {
                ++level;
            }
        }
        inView.push_back({i, distance, level});
    }
    std::stable_sort(inView.begin(), inView.end(), [](const Candidate& a, const Candidate& b) {
        return a.distance < b.distance;
    });

    // Levels within the budget, nearest first; the bricks to request in that order.
    auto brickAt = [&](int level, int brick0) {
        const BrickLevel& l = levels_[std::size_t(level)];
        const glm::ivec3 v = l0.brickBegin(l0.brickOf(brick0)) / l.factor;
        return l.brickIndex(glm::min(v / l.brickSize, l.brickCount - 1));
    };
    const std::size_t slack = cache_->loadSlackBytes();
    std::size_t left =
        options_.budgetBytes - std::min(options_.budgetBytes, cache_->coarsestBytes() + slack);
    // Every brick starts at the coarsest level; passes in order of distance refine each by one
    // level toward its plan while the budget allows, so that the whole view gets finer before
    // the nearest bricks get their finest (a level where the brick is transparent costs nothing:
    // it is never read). A pass counts the coarser brick a refined one leaves; the next round
    // counts only the bricks planned, and refines with what that frees.
    std::vector<std::uint8_t> planned(static_cast<std::size_t>(n0),
                                      static_cast<std::uint8_t>(coarsest));
    const auto keyOf = [&](int level, int brick0) {
        return BrickCache::Key{level, brickAt(level, brick0)};
    };
    const auto isRead = [&](BrickCache::Key k) {
        return k.level < coarsest && visible_[std::size_t(k.level)][std::size_t(k.brick)];
    };
    const auto bytesOf = [&](BrickCache::Key k) {
        return cache_->residentBytes(k.level, levels_[std::size_t(k.level)].brickOf(k.brick));
    };
    const auto plannedKeys = [&](std::size_t& used) {
        std::set<BrickCache::Key> keys;
        used = 0;
        for (const Candidate& c : inView) {
            const BrickCache::Key k = keyOf(planned[std::size_t(c.brick)], c.brick);
            if (isRead(k) && keys.insert(k).second) used += bytesOf(k);
        }
        return keys;
    };
    for (int round = 0; round < coarsest; ++round) {
        std::size_t used;
        std::set<BrickCache::Key> chosen = plannedKeys(used);
        if (used > left) break;
        std::size_t room = left - used;
        bool any = false;
        for (bool refined = true; refined;) {
            refined = false;
            for (const Candidate& c : inView) {
                std::uint8_t& level = planned[std::size_t(c.brick)];
                if (level <= c.level) continue;
                const BrickCache::Key key = keyOf(level - 1, c.brick);
                if (isRead(key) && !chosen.count(key)) {
                    const std::size_t bytes = bytesOf(key);
                    if (bytes > room) continue;
                    room -= bytes;
                    chosen.insert(key);
                }
                level = std::uint8_t(key.level);
                refined = any = true;
            }
        }
        if (!any) break;
    }
    // Coarser before finer, nearest first within a level.
    std::vector<BrickCache::Key> wanted;
    {
        std::set<BrickCache::Key> seen;
        for (const Candidate& c : inView) {
            const BrickCache::Key k = keyOf(planned[std::size_t(c.brick)], c.brick);
            if (isRead(k) && seen.insert(k).second) wanted.push_back(k);
        }
    }
    std::stable_sort(
        wanted.begin(), wanted.end(),
        [](const BrickCache::Key& a, const BrickCache::Key& b) { return a.level > b.level; });
    cache_->request(wanted);

    // What is resident now: the tables the sampler reads.
    auto f = std::make_shared<StreamedFrame>();
    std::vector<BrickedSampler::Level> tables(levels_.size());
    for (std::size_t l = 0; l < levels_.size(); ++l) {
        BrickedSampler::Level& t = tables[l];
        t.grid = levels_[l];
        const std::size_t n = std::size_t(t.grid.bricks());
        t.scalars.assign(n, nullptr);
        t.colors.assign(n, nullptr);
        t.constant = middles_[l];
        t.state.assign(n, BrickedSampler::kMissing);
        for (std::size_t i = 0; i < n; ++i) {
            if (!visible_[l][i] && int(l) < coarsest) t.state[i] = BrickedSampler::kConstant;
        }
    }
    std::vector<std::shared_ptr<const BrickCache::Brick>> held;
    for (auto& [key, brick] : cache_->snapshot()) {
        BrickedSampler::Level& t = tables[std::size_t(key.level)];
        if (t.state[std::size_t(key.brick)] == BrickedSampler::kConstant) continue;
        t.state[std::size_t(key.brick)] = BrickedSampler::kResident;
        t.scalars[std::size_t(key.brick)] = brick->scalars.data();
        if (!brick->color.empty()) t.colors[std::size_t(key.brick)] = brick->color.data();
        held.push_back(std::move(brick));
    }
    // Each level-0 brick at the finest level at or above its plan that is there.
    std::vector<std::uint8_t> shown(static_cast<std::size_t>(n0));
    for (int i = 0; i < n0; ++i) {
        int level = planned[std::size_t(i)];
        // Bricks out of view or transparent: whatever finest level is there.
        if (level == coarsest) level = 0;
        while (level < coarsest &&
               tables[std::size_t(level)].state[std::size_t(brickAt(level, i))] ==
                   BrickedSampler::kMissing)
            ++level;
        shown[std::size_t(i)] = std::uint8_t(level);
    }
    f->shownAt.assign(levels_.size(), 0);
    f->plannedAt.assign(levels_.size(), 0);
    for (const Candidate& c : inView) {
        const int p = planned[std::size_t(c.brick)], s = shown[std::size_t(c.brick)];
        ++f->plannedAt[std::size_t(p)];
        ++f->shownAt[std::size_t(s)];
        if (s > p) ++f->bricksWaiting;
    }
    f->bricksInView = int(inView.size());
    f->bricksRequested = int(wanted.size());
    f->complete = f->bricksWaiting == 0;
    f->sampler = BrickedSampler(spacing_, source_->type() == ScalarType::RGB8, std::move(tables),
                                std::move(shown), std::move(held));
    f->blocks = blocks_;
    f->blockVisibility = visible_.front();
    f->classification = classification_;
    f->lighting = scene.lighting;
    f->voxelFromWorld = glm::inverse(worldFromVoxel_);
    f->worldFromVoxelLinear = glm::dmat3(worldFromVoxel_);
    f->referenceStepMm = referenceStep_;
    return f;
}

}  // namespace diaphane
