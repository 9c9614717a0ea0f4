// core::detail::parallelFor, the library's one pool: every index exactly once for many (n, threads,
// chunk), the worker indices in range, progress on the calling thread only (increasing, ending at n),
// the first exception of a body or of progress rethrown after all workers stopped, and cancel; the pool:
// its threads reused from call to call, nested calls, concurrent callers, a fork.
#include "src/core/parallel_for.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace kuka_kdl {
namespace {

using core::detail::parallelFor;
using core::detail::parallelWorkers;
using core::detail::poolThreads;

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
    // Counted from when the exception has left the body (a guard's destructor while it unwinds): the
    // pool's workers are running already, and the unwinding of a throw can take long enough for them to
    // do many of these empty chunks; the first throw of a process most of all (done here beforehand).
    try {
      throw std::runtime_error("warm-up");
    } catch (const std::runtime_error&) {
    }
    struct Left {
      std::atomic<bool>& flag;
      ~Left() { flag = true; }
    };
    EXPECT_THROW(parallelFor(
                     100000, threads, 10,
                     [&](std::size_t b, std::size_t, unsigned) {
                       if (thrown) ++after;
                       if (b == 500) {
                         const Left left{thrown};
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

// A thread's first body on it: counted once per thread (a thread_local is fresh on every new thread, even
// when the OS hands out the id of a thread that ended).
std::atomic<unsigned> threads_seen{0};
void countThread() {
  thread_local bool seen = false;
  if (!seen) seen = true, ++threads_seen;
}

TEST(ParallelFor, TheWorkersAreReusedFromCallToCall) {
  const std::thread::id caller = std::this_thread::get_id();
  std::mutex mutex;
  std::set<std::thread::id> ids;
  const unsigned before = threads_seen;
  std::atomic<unsigned> ran{0};
  for (int call = 0; call < 100; ++call)
    ran += parallelFor(64, 2, 1, [&](std::size_t, std::size_t, unsigned) {
      countThread();
      const std::lock_guard<std::mutex> lock(mutex);
      if (std::this_thread::get_id() != caller) ids.insert(std::this_thread::get_id());
    });
  EXPECT_GE(poolThreads(), 1u);
  EXPECT_LE(ids.size(), poolThreads());
  EXPECT_LE(threads_seen - before, poolThreads() + 1) << "new threads for the calls";
  EXPECT_EQ(ran.load(), 200u) << "each call may use the caller and a worker";
}

TEST(ParallelFor, TheWorkerIndexIsOneThreadsAtATime) {
  for (const unsigned threads : {2u, 3u, 8u}) {
    const unsigned workers = parallelWorkers(4000, threads, 1);
    std::vector<std::atomic<int>> in_use(workers);
    std::atomic<bool> shared{false};
    parallelFor(4000, threads, 1, [&](std::size_t, std::size_t, unsigned w) {
      if (in_use[w]++ != 0) shared = true;
      --in_use[w];
    });
    EXPECT_FALSE(shared) << threads;
  }
}

TEST(ParallelFor, NestedCallsFinish) {
  // Every body makes a call of its own, and those bodies again: the workers are busy with the outer
  // calls, so the inner ones must be finished by whoever makes them.
  for (const unsigned threads : {1u, 2u, 4u}) {
    std::atomic<std::size_t> leaves{0};
    parallelFor(16, threads, 1, [&](std::size_t, std::size_t, unsigned) {
      parallelFor(8, threads, 1, [&](std::size_t, std::size_t, unsigned) {
        parallelFor(100, threads, 7, [&](std::size_t b, std::size_t e, unsigned) { leaves += e - b; });
      });
    });
    EXPECT_EQ(leaves.load(), 16u * 8u * 100u) << threads;
  }
}

TEST(ParallelFor, ANestedExceptionReachesTheOuterCaller) {
  EXPECT_THROW(parallelFor(8, 2, 1,
                           [&](std::size_t b, std::size_t, unsigned) {
                             parallelFor(8, 2, 1, [&](std::size_t c, std::size_t, unsigned) {
                               if (b == 5 && c == 3) throw std::out_of_range("inner");
                             });
                           }),
               std::out_of_range);
}

TEST(ParallelFor, ConcurrentCallersEachGetTheirOwnIndices) {
  constexpr int kCallers = 4, kCalls = 50;
  constexpr std::size_t kN = 3000;
  std::vector<std::thread> callers;
  std::atomic<int> wrong{0};
  for (int c = 0; c < kCallers; ++c)
    callers.emplace_back([&wrong, c] {
      for (int call = 0; call < kCalls; ++call) {
        std::vector<std::atomic<int>> hits(kN);
        const std::thread::id me = std::this_thread::get_id();
        bool progress_elsewhere = false;
        parallelFor(
            kN, 2 + c % 2, 5,
            [&](std::size_t b, std::size_t e, unsigned) {
              for (std::size_t i = b; i < e; ++i) ++hits[i];
            },
            [&](std::size_t, std::size_t) { progress_elsewhere |= std::this_thread::get_id() != me; });
        for (std::size_t i = 0; i < kN; ++i) wrong += hits[i] != 1;
        wrong += progress_elsewhere;
      }
    });
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(wrong.load(), 0);
}

TEST(ParallelFor, ExceptionsOfConcurrentCallersStayTheirs) {
  std::vector<std::thread> callers;
  std::atomic<int> wrong{0};
  for (int c = 0; c < 3; ++c)
    callers.emplace_back([&wrong, c] {
      for (int call = 0; call < 30; ++call) {
        try {
          parallelFor(1000, 2, 3, [c](std::size_t b, std::size_t, unsigned) {
            if (b == 300) throw std::runtime_error(std::to_string(c));
          });
          ++wrong;
        } catch (const std::runtime_error& e) {
          wrong += e.what() != std::to_string(c);
        }
      }
    });
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(wrong.load(), 0);
}

TEST(ParallelFor, AChildOfForkRunsItsCallsAlone) {
  parallelFor(100, 2, 1, [](std::size_t, std::size_t, unsigned) {});  // the pool is running
  ASSERT_GE(poolThreads(), 1u);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // only async-signal-safe calls would be portable; the pool keeps off its mutex here
    std::size_t sum = 0;
    const unsigned ran = parallelFor(1000, 2, 10, [&](std::size_t b, std::size_t e, unsigned) { sum += e - b; });
    ::_exit(sum == 1000 && ran == 1 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

}  // namespace
}  // namespace kuka_kdl
