#pragma once
// The bricks of a BrickSource that the out-of-core renderers sample, held within a memory
// budget. The budget bounds the bytes of every brick alive (resident or still read by a frame)
// plus the read buffer of the brick being loaded; the meter counts them as they are allocated
// and freed, and a load that would pass the budget first evicts the least recently wanted
// bricks no frame holds, or waits for the next request. The coarsest level is read in the
// constructor and never evicted, so every frame has something to show everywhere.
//
// request() gives the bricks a frame wants, most urgent first; one worker thread loads the
// missing ones in that order (a newer request replaces what is still queued). A brick that
// cannot be read stops the loading; rethrowLoadError() then throws its Error (naming the file,
// the level and the brick) on the caller's thread.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/BrickSource.h"

namespace diaphane {

class BrickCache {
public:
    struct Key {
        int level = 0;
        int brick = 0;  ///< BrickLevel::brickIndex
        auto operator<=>(const Key&) const = default;
    };
    /// Bytes allocated by bricks and read buffers now, and the most ever.
    struct Meter {
        std::atomic<std::size_t> bytes{0};
        std::atomic<std::size_t> peak{0};
        void add(std::size_t n);
        void remove(std::size_t n) { bytes -= n; }
    };
    /// One brick as the samplers read it: float scalars (luma for RGB8) and, for colour, linear
    /// RGB; i fastest, over BrickLevel::brickExtent.
    struct Brick {
        Brick(std::shared_ptr<Meter> meter, std::size_t voxels, bool color);
        ~Brick();
        Brick(const Brick&) = delete;
        Brick& operator=(const Brick&) = delete;
        std::vector<float> scalars;
        std::vector<glm::vec3> color;
        std::size_t bytes = 0;

    private:
        std::shared_ptr<Meter> meter_;
    };
    struct Stats {
        std::uint64_t loads = 0;      ///< bricks read from the source (the coarsest level too)
        std::uint64_t hits = 0;       ///< requested bricks found resident
        std::uint64_t misses = 0;     ///< requested bricks queued for loading
        std::uint64_t evictions = 0;  ///< bricks dropped to make room
        std::size_t bytes = 0;        ///< metered bytes now
        std::size_t peakBytes = 0;    ///< the most metered bytes ever
        std::size_t budgetBytes = 0;
        std::size_t resident = 0;  ///< bricks held
    };

    /// Reads the coarsest level. Throws diaphane::Error when it does not fit the budget (with
    /// room to load one more brick), or naming the brick that cannot be read.
    BrickCache(std::shared_ptr<const BrickSource> source, std::size_t budgetBytes);
    ~BrickCache();
    BrickCache(const BrickCache&) = delete;
    BrickCache& operator=(const BrickCache&) = delete;

    const BrickSource& source() const { return *source_; }
    int coarsestLevel() const { return coarsest_; }
    std::size_t budgetBytes() const { return budget_; }
    /// Bytes a resident brick of this level holds (its floats and colours).
    std::size_t residentBytes(int level, glm::ivec3 brick) const;
    /// Bytes of the coarsest level, always resident.
    std::size_t coarsestBytes() const { return coarsestBytes_; }
    /// Room a load needs beyond the brick itself (its read buffer), at most.
    std::size_t loadSlackBytes() const { return slack_; }

    /// The bricks a frame wants, most urgent first (replaces the previous request).
    void request(const std::vector<Key>& wanted);
    /// Every resident brick (the frame that holds them keeps them alive).
    std::vector<std::pair<Key, std::shared_ptr<const Brick>>> snapshot() const;
    /// Whether the worker has loaded everything of the last request that fits.
    bool idle() const;
    /// Blocks until idle() (tests, the CLI's converging frames), or at most `ms` milliseconds.
    void waitIdle() const;
    void waitIdleFor(double ms) const;
    /// Throws the Error of a brick that could not be loaded, if any.
    void rethrowLoadError() const;
    /// Called on the worker after each brick it loads (a viewer asks for a new frame).
    void setOnLoaded(std::function<void()> onLoaded);
    Stats stats() const;

private:
    std::shared_ptr<const Brick> load(Key key) const;
    /// Evicts until `need` more bytes fit; false when they cannot (lock held).
    bool makeRoom(std::size_t need);
    void work();

    struct Entry {
        std::shared_ptr<const Brick> brick;
        std::uint64_t lastWanted = 0;
    };
    std::shared_ptr<const BrickSource> source_;
    std::vector<BrickLevel> levels_;
    int coarsest_ = 0;
    std::size_t budget_ = 0;
    std::size_t coarsestBytes_ = 0;
    std::size_t slack_ = 0;
    std::shared_ptr<Meter> meter_ = std::make_shared<Meter>();

    mutable std::mutex mutex_;
    mutable std::condition_variable wake_, done_;
    std::map<Key, Entry> entries_;
    std::vector<Key> queue_;               ///< the last request's missing bricks, in order
    std::size_t next_ = 0;                 ///< next queue_ entry to load
    std::map<Key, std::uint64_t> wanted_;  ///< the last request, for eviction
    std::uint64_t requestSerial_ = 0;
    bool loading_ = false;
    bool blocked_ = false;  ///< the next brick does not fit until frames release theirs
    bool stop_ = false;
    std::exception_ptr error_;
    std::function<void()> onLoaded_;
    Stats stats_;
    std::thread worker_;
};

}  // namespace diaphane
