// core::detail::parallelFor (parallel_for.hpp): one pool of worker threads for the whole process, started on
// the first call that wants a second thread and grown to the most threads any call asked for. A call posts
// its job (a shared counter of chunks); idle workers join it while it has chunks left, busy ones do not, and
// the calling thread works on it too: a job never waits for a worker to arrive, so a nested call (from a
// body) or a call while every worker is busy elsewhere is finished by its caller alone if need be.
#include "parallel_for.hpp"

#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace kuka_kdl::core::detail {

namespace {

// What the threads working on one call share (on the caller's stack; the pool's mutex guards joined/active).
class Job {
 public:
  Job(std::size_t n, std::size_t chunk, unsigned wanted, const ChunkBody& body, const std::atomic<bool>* cancel)
      : n_(n), chunk_(chunk), wanted_(wanted), body_(body), cancel_(cancel) {}

  // Chunks until none is left (or a failure or \p cancel stops the job); \p between after each one.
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
  // Whether a worker joining now would find a chunk and a worker index (the pool's mutex held).
  bool open() const noexcept {
    return joined_ + 1 < wanted_ && next_.load(std::memory_order_relaxed) < n_ &&
           !(cancel_ && cancel_->load(std::memory_order_relaxed));
  }
  std::size_t done() const noexcept { return done_.load(std::memory_order_relaxed); }
  void rethrow() const {
    if (failure_) std::rethrow_exception(failure_);
  }

  unsigned joined_ = 0;              // workers that joined (their indices 1 …)
  std::atomic<unsigned> active_{0};  // those still in it (changed with the pool's mutex held)
  std::condition_variable left_;     // active_ fell to 0

 private:
  void fail(std::exception_ptr e) noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_) failure_ = std::move(e);
    next_.store(n_, std::memory_order_relaxed);  // the others stop at their next chunk
  }
  const std::size_t n_, chunk_;
  const unsigned wanted_;
  const ChunkBody& body_;
  const std::atomic<bool>* cancel_;
  // next_ may run past n_ by a chunk per worker: bounded by n + threads · chunk, far from overflow.
  std::atomic<std::size_t> next_{0}, done_{0};
  std::mutex mutex_;
  std::exception_ptr failure_;
};

// A worker that found no job spins this long for the next one before it sleeps, and a caller as long for
// its workers' last chunks: calls in a row (the blocks of a batch file, the chunks of a Python stack) then
// find the workers awake, and an idle process burns no CPU.
constexpr auto kSpin = std::chrono::microseconds(50);

inline void cpuRelax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins while \p busy() holds, for kSpin at most.
template <class Busy>
void spinWhile(const Busy& busy) noexcept {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (unsigned k = 1; busy(); ++k) {
    cpuRelax();
    if (k % 64 == 0 && std::chrono::steady_clock::now() > until) return;
  }
}

// The worker threads and the jobs open to them. Made once and never destroyed (see pool()).
class Pool {
 public:
  // Runs \p job with up to \p wanted − 1 workers beside the calling thread: the threads it may use.
  unsigned run(Job& job, unsigned wanted, const std::function<void()>& between) {
    unsigned threads = 0;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      grow(wanted - 1);
      threads = std::min(wanted, started_ + 1);
      jobs_.push_back(&job);
      posted_.fetch_add(1, std::memory_order_release);
      if (sleeping_ > 0) wake_.notify_all();
    }
    job.work(0, between);
    std::unique_lock<std::mutex> lock(mutex_);
    jobs_.erase(std::find(jobs_.begin(), jobs_.end(), &job));  // no worker joins it any more
    if (job.active_.load(std::memory_order_relaxed) != 0) {
      // The workers' last chunks: spun out first. A sleep here costs a wake-up per call (on the 2-vCPU
      // reference machine tens of µs to milliseconds, the woken thread perhaps on the worker's core): with
      // it, 10,000 indices of 60-190 ns on 2 threads took as long as on 1; with the spin 1.9x less.
      lock.unlock();
      spinWhile([&job] { return job.active_.load(std::memory_order_acquire) != 0; });
      lock.lock();  // (the last worker holds the mutex until it is done with the job)
      job.left_.wait(lock, [&job] { return job.active_.load(std::memory_order_relaxed) == 0; });
    }
    return threads;
  }
  unsigned started() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return started_;
  }

 private:
  // Starts threads until there are \p threads (a thread that cannot be started leaves its share to the others).
  void grow(unsigned threads) noexcept {
    while (started_ < threads) {
      try {
        std::thread([this] { loop(); }).detach();
      } catch (...) {
        return;
      }
      ++started_;
    }
  }
  Job* openJob() const noexcept {
    for (Job* j : jobs_)
      if (j->open()) return j;
    return nullptr;
  }
  // A worker: the open jobs, one after the other; between them a short spin, then sleep.
  void loop() noexcept {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      if (Job* job = openJob()) {
        const unsigned worker = ++job->joined_;
        ++job->active_;
        lock.unlock();
        job->work(worker, {});
        lock.lock();
        if (--job->active_ == 0) job->left_.notify_all();  // (under the mutex: the job outlives this line)
        continue;
      }
      const std::uint64_t seen = posted_.load(std::memory_order_acquire);
      lock.unlock();
      spinWhile([&] { return posted_.load(std::memory_order_acquire) == seen; });
      lock.lock();
      ++sleeping_;
      wake_.wait(lock, [&] { return posted_.load(std::memory_order_relaxed) != seen; });
      --sleeping_;
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Job*> jobs_;                // the running calls, oldest first
  std::atomic<std::uint64_t> posted_{0};  // jobs posted so far (a worker sleeps until it changes)
  unsigned started_ = 0, sleeping_ = 0;
};

// In a child of fork() the workers are gone and the pool's mutex may have been held by one of them: there
// every call runs on the calling thread alone and never touches the pool.
std::atomic<bool> forked{false};

// The pool, made on first use and leaked on purpose: its workers sleep on its mutex and condition variable
// until the process ends, so no exit path (a static destructor, a Python interpreter unloading the module, a
// std::exit from a worker's body) ever waits for them or destroys what they use; the OS ends them.
Pool& pool() {
  static Pool* const p = [] {
    ::pthread_atfork(nullptr, nullptr, [] { forked.store(true, std::memory_order_relaxed); });
    return new Pool;
  }();
  return *p;
}

unsigned cores() noexcept {
  static const unsigned n = std::max(1u, std::thread::hardware_concurrency());  // (reads /sys: once)
  return n;
}

}  // namespace

unsigned poolThreads() {
  return forked.load(std::memory_order_relaxed) ? 0 : pool().started();
}

unsigned parallelWorkers(std::size_t n, unsigned threads, std::size_t chunk) noexcept {
  const unsigned wanted = threads == 0 ? cores() : threads;
  const std::size_t chunks = (n + std::max<std::size_t>(1, chunk) - 1) / std::max<std::size_t>(1, chunk);
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(wanted, chunks)));
}

unsigned parallelFor(std::size_t n, unsigned threads, std::size_t chunk, const ChunkBody& body,
                     const ChunkProgress& progress, const std::atomic<bool>* cancel) {
  chunk = std::max<std::size_t>(1, chunk);
  const unsigned wanted = forked.load(std::memory_order_relaxed) ? 1 : parallelWorkers(n, threads, chunk);
  Job job(n, chunk, wanted, body, cancel);
  std::size_t reported = 0;
  const std::size_t step = std::max<std::size_t>(1, n / 100);
  const std::function<void()> report = [&] {
    const std::size_t d = job.done();
    if (d >= reported + step && d < n) progress(reported = d, n);
  };
  const std::function<void()> between = progress ? report : std::function<void()>();
  unsigned ran = 1;
  if (wanted == 1)
    job.work(0, between);
  else
    ran = pool().run(job, wanted, between);
  job.rethrow();
  if (progress && !(cancel && cancel->load())) progress(n, n);
  return ran;
}

}  // namespace kuka_kdl::core::detail
