#include "core/BrickCache.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/Error.h"
#include "core/Image.h"

namespace diaphane {
namespace {

std::size_t voxelsOf(glm::ivec3 e) {
    return std::size_t(e.x) * std::size_t(e.y) * std::size_t(e.z);
}

std::string mib(std::size_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20); }

// The voxels as the in-memory sampler sees them (Volume::scalarAt, VolumeSampler): the value
// as float; for RGB8 the Rec. 709 luma of the bytes and the sRGB-decoded colour.
void convert(ScalarType type, const std::uint8_t* raw, std::size_t n, BrickCache::Brick& b) {
    switch (type) {
        case ScalarType::UInt8:
            for (std::size_t i = 0; i < n; ++i) b.scalars[i] = float(raw[i]);
            break;
        case ScalarType::Int16:
            for (std::size_t i = 0; i < n; ++i) {
                std::int16_t v;
                std::memcpy(&v, raw + 2 * i, 2);
                b.scalars[i] = float(v);
            }
            break;
        case ScalarType::UInt16:
            for (std::size_t i = 0; i < n; ++i) {
                std::uint16_t v;
                std::memcpy(&v, raw + 2 * i, 2);
                b.scalars[i] = float(v);
            }
            break;
        case ScalarType::RGB8: {
            static const auto decode = [] {
                std::vector<float> d(256);
                for (int v = 0; v < 256; ++v) d[std::size_t(v)] = srgbDecode(v / 255.0f);
                return d;
            }();
            for (std::size_t i = 0; i < n; ++i) {
                const std::uint8_t* p = raw + 3 * i;
                b.scalars[i] = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
                b.color[i] = {decode[p[0]], decode[p[1]], decode[p[2]]};
            }
            break;
        }
        case ScalarType::Float32:
            std::memcpy(b.scalars.data(), raw, n * sizeof(float));
            break;
    }
}

}  // namespace

void BrickCache::Meter::add(std::size_t n) {
    const std::size_t now = bytes += n;
    std::size_t p = peak.load();
    while (now > p && !peak.compare_exchange_weak(p, now)) {
    }
}

BrickCache::Brick::Brick(std::shared_ptr<Meter> meter, std::size_t voxels, bool withColor)
    : scalars(voxels), color(withColor ? voxels : 0), meter_(std::move(meter)) {
    bytes = scalars.capacity() * sizeof(float) + color.capacity() * sizeof(glm::vec3);
    meter_->add(bytes);
}

BrickCache::Brick::~Brick() { meter_->remove(bytes); }

BrickCache::BrickCache(std::shared_ptr<const BrickSource> source, std::size_t budgetBytes)
    : source_(std::move(source)), budget_(budgetBytes) {
    for (int l = 0; l < source_->levelCount(); ++l) levels_.push_back(source_->level(l));
    coarsest_ = int(levels_.size()) - 1;
    const std::size_t rawPerVoxel = bytesPerVoxel(source_->type());
    for (const BrickLevel& l : levels_) {
        slack_ = std::max(slack_, voxelsOf(l.brickSize) * rawPerVoxel);
    }
    const BrickLevel& top = levels_.back();
    for (int b = 0; b < top.bricks(); ++b)
        coarsestBytes_ += residentBytes(coarsest_, top.brickOf(b));
    if (coarsestBytes_ + slack_ > budget_) {
        throw Error("the memory budget of " + mib(budget_) +
                    " MiB is smaller than the coarsest level (" + mib(coarsestBytes_ + slack_) +
                    " MiB with a brick being read)");
    }
    for (int b = 0; b < top.bricks(); ++b) {
        const Key key{coarsest_, b};
        entries_[key].brick = load(key);
        ++stats_.loads;
    }
    worker_ = std::thread([this] { work(); });
}

BrickCache::~BrickCache() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    worker_.join();
}

std::size_t BrickCache::residentBytes(int level, glm::ivec3 brick) const {
    const std::size_t n = voxelsOf(levels_[std::size_t(level)].brickExtent(brick));
    return n * (sizeof(float) + (source_->type() == ScalarType::RGB8 ? sizeof(glm::vec3) : 0));
}

std::shared_ptr<const BrickCache::Brick> BrickCache::load(Key key) const {
    const BrickLevel& l = levels_[std::size_t(key.level)];
    const glm::ivec3 b = l.brickOf(key.brick);
    const std::size_t n = voxelsOf(l.brickExtent(b));
    const std::size_t rawBytes = n * bytesPerVoxel(source_->type());
    auto brick = std::make_shared<Brick>(meter_, n, source_->type() == ScalarType::RGB8);
    std::vector<std::uint8_t> raw(rawBytes);
    meter_->add(raw.capacity());
    struct Release {
        Meter& m;
        std::size_t n;
        ~Release() { m.remove(n); }
    } release{*meter_, raw.capacity()};
    source_->readBrick(key.level, b, raw.data());
    convert(source_->type(), raw.data(), n, *brick);
    return brick;
}

void BrickCache::request(const std::vector<Key>& wanted) {
    {
        std::lock_guard lock(mutex_);
        ++requestSerial_;
        queue_.clear();
        next_ = 0;
        wanted_.clear();
        for (const Key& k : wanted) {
            wanted_[k] = requestSerial_;
            const auto it = entries_.find(k);
            if (it != entries_.end()) {
                it->second.lastWanted = requestSerial_;
                ++stats_.hits;
            } else {
                queue_.push_back(k);
                ++stats_.misses;
            }
        }
        blocked_ = false;
    }
    wake_.notify_all();
}

bool BrickCache::makeRoom(std::size_t need) {
    while (meter_->bytes + need > budget_) {
        // The least recently wanted brick that no request wants and no frame holds.
        auto victim = entries_.end();
        for (auto it = entries_.begin(); it != entries_.end(); ++it) {
            if (it->first.level == coarsest_ || wanted_.count(it->first)) continue;
            if (it->second.brick.use_count() > 1) continue;
            if (victim == entries_.end() || it->second.lastWanted < victim->second.lastWanted) {
                victim = it;
            }
        }
        if (victim == entries_.end()) return false;
        entries_.erase(victim);
        ++stats_.evictions;
    }
    return true;
}

void BrickCache::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || (!blocked_ && !error_ && next_ < queue_.size()); });
        if (stop_) return;
        const Key key = queue_[next_];
        if (entries_.count(key)) {
            ++next_;
            continue;
        }
        const BrickLevel& l = levels_[std::size_t(key.level)];
        const std::size_t need =
            residentBytes(key.level, l.brickOf(key.brick)) +
            voxelsOf(l.brickExtent(l.brickOf(key.brick))) * bytesPerVoxel(source_->type());
        if (!makeRoom(need)) {
            blocked_ = true;  // until a frame lets go of its bricks and asks again
            done_.notify_all();
            continue;
        }
        ++next_;
        loading_ = true;
        const std::uint64_t serial = requestSerial_;
        lock.unlock();
        std::shared_ptr<const Brick> brick;
        std::exception_ptr failed;
        try {
            brick = load(key);
        } catch (...) {
            failed = std::current_exception();
        }
        lock.lock();
        loading_ = false;
        if (failed) {
            error_ = failed;
        } else {
            Entry& e = entries_[key];
            e.brick = std::move(brick);
            e.lastWanted = serial;
            ++stats_.loads;
        }
        const auto onLoaded = onLoaded_;
        done_.notify_all();
        if (onLoaded) {
            lock.unlock();
            onLoaded();
            lock.lock();
        }
    }
}

std::vector<std::pair<BrickCache::Key, std::shared_ptr<const BrickCache::Brick>>>
BrickCache::snapshot() const {
    std::lock_guard lock(mutex_);
    std::vector<std::pair<Key, std::shared_ptr<const Brick>>> out;
    out.reserve(entries_.size());
    for (const auto& [k, e] : entries_) out.emplace_back(k, e.brick);
    return out;
}

bool BrickCache::idle() const {
    std::lock_guard lock(mutex_);
    return !loading_ && (blocked_ || error_ || next_ >= queue_.size());
}

void BrickCache::waitIdle() const {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return !loading_ && (blocked_ || error_ || next_ >= queue_.size()); });
}

void BrickCache::waitIdleFor(double ms) const {
    std::unique_lock lock(mutex_);
    done_.wait_for(lock, std::chrono::duration<double, std::milli>(ms),
                   [&] { return !loading_ && (blocked_ || error_ || next_ >= queue_.size()); });
}

void BrickCache::rethrowLoadError() const {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(error_);
}

void BrickCache::setOnLoaded(std::function<void()> onLoaded) {
    std::lock_guard lock(mutex_);
    onLoaded_ = std::move(onLoaded);
}

BrickCache::Stats BrickCache::stats() const {
    std::lock_guard lock(mutex_);
    Stats s = stats_;
    s.bytes = meter_->bytes;
    s.peakBytes = meter_->peak;
    s.budgetBytes = budget_;
    s.resident = entries_.size();
    return s;
}

}  // namespace diaphane
