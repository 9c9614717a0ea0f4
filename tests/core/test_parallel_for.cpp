// core::detail::parallelFor, the library's one pool: every index exactly once for many (n, threads,
// chunk), the worker indices in range, progress on the calling thread only (increasing, ending at n),
// the first exception of a body or of progress rethrown after all workers stopped, and cancel.
#include "src/core/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace kuka_kdl {
namespace {

using core::detail::parallelFor;
using core::detail::parallelWorkers;

TEST(ParallelFor, EveryIndexExactlyOnce) {
  for (const std::size_t n : {0u, 1u, 2u, 7u, 64u, 1000u, 4099u})
    for (const unsigned threads : {0u, 1u, 2u, 3u, 8u, 50u})
      for (const std::size_t chunk : {0u, 1u, 3u, 256u, 5000u}) {
        std::vector<std::atomic<int>> hits(n);
        const unsigned workers = parallelWorkers(n, threads, chunk);
        std::atomic<bool> bad_worker{false};
        const unsigned ran = parallelFor(n, threads, chunk, [&](std::size_t b, std::size_t e, unsigned w) {
          if (w >= workers || b >= e || e > n) bad_worker = true;
          for (std::size_t i = b; i < e; ++i) ++hits[i];
        });
        EXPECT_FALSE(bad_worker) << n << " " << threads << " " << chunk;
        EXPECT_GE(ran, 1u);
        EXPECT_LE(ran, workers);
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i], 1) << "index " << i << " of " << n;
      }
}

TEST(ParallelFor, WorkersAreBoundedByChunksAndThreads) {
  EXPECT_EQ(parallelWorkers(0, 8, 16), 1u);
  EXPECT_EQ(parallelWorkers(10, 8, 16), 1u);
  EXPECT_EQ(parallelWorkers(33, 8, 16), 3u);
  EXPECT_EQ(parallelWorkers(1000, 2, 1), 2u);
  EXPECT_EQ(parallelWorkers(1000, 0, 1), std::max(1u, std::thread::hardware_concurrency()));
}

TEST(ParallelFor, ProgressOnTheCallingThreadIncreasingAndEndingAtN) {
  for (const unsigned threads : {1u, 4u}) {
    const std::size_t n = 10000;
    const std::thread::id caller = std::this_thread::get_id();
    std::vector<std::size_t> seen;
    bool elsewhere = false;
    parallelFor(
        n, threads, 7, [](std::size_t, std::size_t, unsigned) {},
        [&](std::size_t done, std::size_t total) {
          elsewhere = elsewhere || std::this_thread::get_id() != caller || total != n;
          seen.push_back(done);
        });
    EXPECT_FALSE(elsewhere);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back(), n);
    for (std::size_t k = 1; k < seen.size(); ++k) EXPECT_LT(seen[k - 1], seen[k]);
  }
  std::vector<std::size_t> empty;
  parallelFor(
      0, 2, 4, [](std::size_t, std::size_t, unsigned) {},
      [&](std::size_t d, std::size_t t) { empty.push_back(d + t); });
  EXPECT_EQ(empty, std::vector<std::size_t>{0});
}

TEST(ParallelFor, AWorkersExceptionStopsTheOthersAndIsRethrown) {
  for (const unsigned threads : {1u, 2u, 4u}) {
    std::atomic<std::size_t> after{0};
    std::atomic<bool> thrown{false};
    bool final_progress = false;
    EXPECT_THROW(parallelFor(
                     100000, threads, 10,
                     [&](std::size_t b, std::size_t, unsigned) {
                       if (thrown) ++after;
                       if (b == 500) {
                         thrown = true;
                         throw std::runtime_error("chunk 50");
                       }
                     },
                     [&](std::size_t d, std::size_t t) { final_progress = final_progress || d == t; }),
                 std::runtime_error);
    EXPECT_LT(after.load(), 1000u) << "the other workers went on";  // at most a chunk each after the throw
    EXPECT_FALSE(final_progress);
  }
}

TEST(ParallelFor, AProgressExceptionIsRethrownAfterTheWorkersStop) {
  std::atomic<std::size_t> chunks{0};
  EXPECT_THROW(parallelFor(
                   1000000, 3, 1, [&](std::size_t, std::size_t, unsigned) { ++chunks; },
                   [](std::size_t, std::size_t) { throw std::logic_error("stop"); }),
               std::logic_error);
  EXPECT_LT(chunks.load(), 1000000u);
}

TEST(ParallelFor, CancelStopsBeforeTheNextChunk) {
  for (const unsigned threads : {1u, 3u}) {
    std::atomic<bool> cancel{false};
    std::atomic<std::size_t> chunks{0};
    bool final_progress = false;
    parallelFor(
        100000, threads, 1,
        [&](std::size_t b, std::size_t, unsigned) {
          ++chunks;
          if (b == 100) cancel = true;
        },
        [&](std::size_t d, std::size_t t) { final_progress = final_progress || d == t; }, &cancel);
    EXPECT_LT(chunks.load(), 100000u);
    EXPECT_FALSE(final_progress);
    cancel = true;  // set before the call: nothing runs
    std::atomic<std::size_t> none{0};
    parallelFor(
        50, threads, 1, [&](std::size_t, std::size_t, unsigned) { ++none; }, {}, &cancel);
    EXPECT_EQ(none.load(), 0u);
  }
}

}  // namespace
}  // namespace kuka_kdl
