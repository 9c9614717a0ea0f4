// Private to the library (any src/ area may include it as "../core/parallel_for.hpp"; never the CLI or
// the bindings): the one pool of worker threads behind every parallel loop of the library (batch IK,
// reach maps, placement searches, the validation's round trips).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace kuka_kdl::core::detail {

/// Runs indices [begin, end) on worker \p worker (0 = the calling thread, always < parallelWorkers()).
using ChunkBody = std::function<void(std::size_t begin, std::size_t end, unsigned worker)>;
/// Called with the indices done so far and the total.
using ChunkProgress = std::function<void(std::size_t done, std::size_t total)>;

/// The most workers parallelFor(n, threads, chunk, …) runs: \p threads (0 = all cores), at least 1, at
/// most the number of chunks. Size per-worker scratch with it.
unsigned parallelWorkers(std::size_t n, unsigned threads, std::size_t chunk) noexcept;

/// \brief body(b, e, worker) for consecutive chunks [b, e) of [0, n) (\p chunk indices each, the last one
///        shorter), each chunk exactly once, taken from a shared counter by up to parallelWorkers() threads.
///        The calling thread works too; a thread that cannot be started leaves its share to the others.
///
/// The workers are the process's one pool, started by the first call that wants a second thread, grown when a
/// call wants more threads than it has, and kept for every later call (they sleep after ~50 µs without a
/// job; the pool is never destroyed, so exit never waits for them). A worker busy with another call (from
/// another thread, or the call whose body makes this one: calls may nest) does not join, and the calling
/// thread alone finishes what no worker takes: a call never waits for a worker to become free. Several
/// threads may call at once. In the child of a fork() every call runs on the calling thread alone.
///
/// \p progress (may be empty) is called on the calling thread only, between its chunks, when about 1 % more
/// of the indices are done (done < n, increasing), and once with (n, n) when all are done. The first
/// exception of a body or of progress makes every worker stop after its current chunk and is rethrown
/// here, once all have stopped. When *\p cancel (may be null) becomes true, no further chunk begins, and
/// the final progress call is left out. Which worker runs which chunk varies from run to run: a body's
/// results must depend on its indices only.
/// \return the threads the call could use (the calling thread included): min(parallelWorkers(), the pool's
///         threads + 1), whether or not each of them took a chunk.
unsigned parallelFor(std::size_t n, unsigned threads, std::size_t chunk, const ChunkBody& body,
                     const ChunkProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

/// The worker threads the pool has started so far (besides the callers; never fewer later): for tests.
unsigned poolThreads();

}  // namespace kuka_kdl::core::detail
