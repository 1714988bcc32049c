#include "core/Parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace diaphane {
namespace {

// One parallelFor call. Its caller always works on it too, so it finishes even when every pool
// thread is busy elsewhere (another caller's job, or the job that called it, when nested).
struct Job {
    const std::function<void(int)>* body = nullptr;
    int count = 0;
    int helpersWanted = 0;  ///< pool threads that may join (the thread limit less the caller)
    std::atomic<int> next{0};
    int helpers = 0;  ///< pool threads working on it now; guarded by mutex
    std::mutex mutex;
    std::condition_variable finished;
    std::exception_ptr error;

    // Runs indices until none is left; the first exception stops the job.
    void work() {
        for (int i; (i = next.fetch_add(1)) < count;) {
            try {
                (*body)(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!error) error = std::current_exception();
                next.store(count);
            }
        }
    }
};

// Threads started once and kept: a parallelFor costs a queue push and a wake-up instead of
// starting and joining threads (about 100 us per call on the 2-core machine, and the diffusion
// solve alone makes thousands of calls).
class Pool {
public:
    static Pool& instance() {
        // Never destroyed: its threads wait on the queue until the process ends.
        static Pool* pool = new Pool(std::max(1, int(std::thread::hardware_concurrency())) - 1);
        return *pool;
    }

    int threads() const { return int(workers_.size()); }

    void run(const std::shared_ptr<Job>& job) {
        if (job->helpersWanted > 0) {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                queue_.push_back(job);
            }
            if (job->helpersWanted == 1)
                wake_.notify_one();
            else
                wake_.notify_all();
        }
        job->work();
        std::unique_lock<std::mutex> lock(job->mutex);
        job->finished.wait(lock, [&] { return job->helpers == 0; });
    }

private:
    explicit Pool(int threads) {
        for (int t = 0; t < threads; ++t) workers_.emplace_back([this] { loop(); });
    }

    void loop() {
        for (;;) {
            std::shared_ptr<Job> job;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return !queue_.empty(); });
                // Jobs whose indices are all taken or whose helpers are complete leave the queue.
                while (!queue_.empty()) {
                    // A reference of our own, declared before the lock: popping may drop the
                    // last other one (the caller has returned), and the job's mutex must outlive
                    // the lock on it.
                    const std::shared_ptr<Job> front = queue_.front();
                    std::lock_guard<std::mutex> jobLock(front->mutex);
                    if (front->next.load() >= front->count ||
                        front->helpers >= front->helpersWanted) {
                        queue_.pop_front();
                        continue;
                    }
                    ++front->helpers;
                    job = front;
                    break;
                }
            }
            if (!job) continue;
            job->work();
            std::lock_guard<std::mutex> lock(job->mutex);
            if (--job->helpers == 0) job->finished.notify_all();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::shared_ptr<Job>> queue_;
    std::vector<std::thread> workers_;
};

}  // namespace

int resolveThreadCount(int requested) {
    if (requested > 0) return requested;
    return std::max(1, int(std::thread::hardware_concurrency()));
}

void parallelFor(int count, int threads, const std::function<void(int)>& body) {
    if (count <= 0) return;
    const int n = std::min(resolveThreadCount(threads), count);
    auto job = std::make_shared<Job>();
    job->body = &body;
    job->count = count;
    job->helpersWanted = n > 1 ? std::min(n - 1, Pool::instance().threads()) : 0;
    if (job->helpersWanted == 0) {
        job->work();
    } else {
        Pool::instance().run(job);
    }
    if (job->error) std::rethrow_exception(job->error);
}

}  // namespace diaphane
