// parallelFor's thread pool: every index once, exceptions rethrown, nested calls, and many
// short calls from several threads at once. The last caught a use after free: a pool thread
// popped a finished job whose caller had returned, dropping the last reference while it still
// held the job's mutex (FluenceSolverVsPathTracer crashed 7 times in 20 runs under load).

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/Parallel.h"

namespace diaphane {
namespace {

TEST(ParallelFor, EveryIndexOnceAndTheFirstExceptionRethrown) {
    std::vector<std::atomic<int>> seen(1000);
    parallelFor(1000, 0, [&](int i) { seen[std::size_t(i)].fetch_add(1); });
    for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
    EXPECT_THROW(parallelFor(100, 0,
                             [](int i) {
                                 if (i == 37) throw std::runtime_error("index 37");
                             }),
                 std::runtime_error);
}

TEST(ParallelFor, NestedAndConcurrentShortCallsFinish) {
    std::atomic<long> sum{0};
    auto many = [&] {
        for (int n = 0; n < 3000; ++n) {
            parallelFor(2, 0, [&](int i) {
                if (n % 100 == 0) {
                    parallelFor(3, 0, [&](int j) { sum.fetch_add(j); });
                }
                sum.fetch_add(i);
            });
        }
    };
    std::thread a(many), b(many);
    many();
    a.join();
    b.join();
    // Per call 0 + 1, and every 100th call adds twice 0 + 1 + 2 from its nested calls.
    EXPECT_EQ(sum.load(), 3 * (3000 * 1 + 30 * 2 * 3));
}

}  // namespace
}  // namespace diaphane
