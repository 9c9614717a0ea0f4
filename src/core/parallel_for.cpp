// core::detail::parallelFor (parallel_for.hpp): a shared counter of chunks, the workers std::threads
// started per call (a batch is long against a thread's start), the first exception kept.
#include "parallel_for.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace kuka_kdl::core::detail {

namespace {

// What the workers of one call share.
class Pool {
 public:
  Pool(std::size_t n, std::size_t chunk, const ChunkBody& body, const std::atomic<bool>* cancel)
      : n_(n), chunk_(chunk), body_(body), cancel_(cancel) {}

  // Chunks until none is left (or a failure or \p cancel stops the pool); \p between after each one.
  void work(unsigned worker, const std::function<void()>& between) noexcept {
    try {
      for (;;) {
        if (cancel_ && cancel_->load(std::memory_order_relaxed)) return;
        const std::size_t b = next_.fetch_add(chunk_, std::memory_order_relaxed);
        if (b >= n_) return;
        const std::size_t e = std::min(n_, b + chunk_);
        body_(b, e, worker);
        done_.fetch_add(e - b, std::memory_order_relaxed);
        if (between) between();
      }
    } catch (...) {
      fail(std::current_exception());
    }
  }
  std::size_t done() const noexcept { return done_.load(std::memory_order_relaxed); }
  void rethrow() const {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  void fail(std::exception_ptr e) noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_) failure_ = std::move(e);
    next_.store(n_, std::memory_order_relaxed);  // the others stop at their next chunk
  }
  const std::size_t n_, chunk_;
  const ChunkBody& body_;
  const std::atomic<bool>* cancel_;
  // next_ may run past n_ by a chunk per worker: bounded by n + threads · chunk, far from overflow.
  std::atomic<std::size_t> next_{0}, done_{0};
  std::mutex mutex_;
  std::exception_ptr failure_;
};

}  // namespace

unsigned parallelWorkers(std::size_t n, unsigned threads, std::size_t chunk) noexcept {
  const unsigned wanted = threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
  const std::size_t chunks = (n + std::max<std::size_t>(1, chunk) - 1) / std::max<std::size_t>(1, chunk);
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(wanted, chunks)));
}

unsigned parallelFor(std::size_t n, unsigned threads, std::size_t chunk, const ChunkBody& body,
                     const ChunkProgress& progress, const std::atomic<bool>* cancel) {
  chunk = std::max<std::size_t>(1, chunk);
  const unsigned wanted = parallelWorkers(n, threads, chunk);
  Pool pool(n, chunk, body, cancel);
  std::size_t reported = 0;
  const std::size_t step = std::max<std::size_t>(1, n / 100);
  const std::function<void()> report = [&] {
    const std::size_t d = pool.done();
    if (d >= reported + step && d < n) progress(reported = d, n);
  };
  std::vector<std::thread> workers;
  workers.reserve(wanted - 1);
  for (unsigned t = 1; t < wanted; ++t) {
    try {
      workers.emplace_back([&pool, t] { pool.work(t, {}); });
    } catch (...) {  // no more threads to be had: the ones running share the work
      break;
    }
  }
  pool.work(0, progress ? report : std::function<void()>());
  for (std::thread& t : workers) t.join();
  pool.rethrow();
  if (progress && !(cancel && cancel->load())) progress(n, n);
  return static_cast<unsigned>(workers.size() + 1);
}

}  // namespace kuka_kdl::core::detail
