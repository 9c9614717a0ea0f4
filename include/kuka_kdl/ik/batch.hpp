/// \file
/// \brief Inverse kinematics in bulk: many targets through one analytic solver, on SIMD lanes (several
///        poses per register) and on all cores. The results are those of the solver's own CartToJntAll
///        and CartToJnt for each target (the same branches, codes, Status and Turn; joint values within
///        1e-12 rad); only the speed differs. docs/ik.md "Batch IK" has the design and the figures.
#pragma once

#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>
#include <kuka_kdl/ik/ik_solution.hpp>

#include <kdl/frames.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>

namespace kuka_kdl::ik {

/// \brief The instruction set of the batch kernel. The OPW method has a SIMD kernel; the Paul and
///        quadratic methods solve each pose with their one-pose kernel at every level.
enum class SimdLevel {
  automatic,  ///< the best this CPU supports (chosen at run time: the package needs no AVX2)
  scalar,     ///< the one-pose kernel, pose by pose
  sse2,       ///< 2 poses per register (x86-64 baseline; NEON on arm64)
  avx2,       ///< 4 poses per register (x86-64 CPUs with AVX2)
  avx512,     ///< 8 poses per register (x86-64 CPUs with AVX-512 F and DQ); the OPW batch only, else as avx2
};
/// The level SimdLevel::automatic resolves to on this CPU.
SimdLevel detectedSimdLevel() noexcept;
/// \p level lowered to what this CPU and build support (automatic → detectedSimdLevel()).
SimdLevel effectiveSimdLevel(SimdLevel level) noexcept;
/// "scalar", "sse2", "avx2", "avx512" ("automatic" for automatic).
const char* simdLevelName(SimdLevel level) noexcept;

/// \brief How a batch runs.
struct BatchOptions {
  unsigned threads = 1;                   ///< worker threads; 0 = all cores (std::thread::hardware_concurrency)
  SimdLevel simd = SimdLevel::automatic;  ///< a level above the CPU's is lowered to it
  /// Called on the calling thread now and then (about every 1 % of the targets, and once at the end)
  /// with the number of targets done; may be empty. An exception from it cancels the batch: the workers
  /// stop after their current 256 targets and the batch rethrows it (the outputs of the targets not yet
  /// solved are then unspecified).
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/// \brief Seeds of a batch: 6 joint values per seed, contiguous (seed i at q + 6·i).
struct BatchSeeds {
  const double* q = nullptr;  ///< nullptr: no seed
  std::size_t count = 0;      ///< 0 (no seed), 1 (one seed for every target), or the number of targets
};

/// \brief What a batch did.
struct BatchSummary {
  std::size_t solved = 0;              ///< targets whose code is >= 0 (E_NOERROR or a W_SINGULAR warning)
  std::size_t failed = 0;              ///< targets whose code is < 0
  SimdLevel simd = SimdLevel::scalar;  ///< the level that ran
  unsigned threads = 1;                ///< the threads that ran
};

/// \brief All branches of \p n targets: out[i] and codes[i] are what solver.CartToJntAll(targets[i],
///        out[i], seed) returns, with seed i of \p seeds (the reference for the free joints; none: zero).
/// \param out, codes caller-provided, n elements each; nothing is allocated per target.
/// \throws std::invalid_argument for a null array with n > 0 or a seed count other than 0, 1 or n
///         (broken preconditions; bad targets only get their code).
/// \note The solver is only read: several batches may run on one solver at once. Its member \c error
///       is not changed.
BatchSummary solveAllBatch(const ChainIkSolverPos_Analytic& solver, const KDL::Frame* targets, std::size_t n,
                           IkSolutionSet* out, int* codes, const BatchSeeds& seeds = {},
                           const BatchOptions& options = {});

/// \brief The solution nearest to the seed for \p n targets: q_out[6i … 6i+5] and codes[i] are what
///        solver.CartToJnt(seed, targets[i], q) gives; on an error code the six values are left unchanged.
/// \param seeds count 1 (one seed for all) or n.
/// \throws std::invalid_argument as solveAllBatch, and for a seed count of 0.
BatchSummary solveNearestBatch(const ChainIkSolverPos_Analytic& solver, const KDL::Frame* targets, std::size_t n,
                               const BatchSeeds& seeds, double* q_out, int* codes, const BatchOptions& options = {});

/// \brief The branch of \p set that \p q (6 values) is: its joint values equal q's mod 2π within 1e-6 rad (the
///        highest such valid branch), or -1. With the set of CartToJntAll seeded with q, this classifies a
///        solution of any solver (its KUKA Status is that branch's).
int branchOf(const IkSolutionSet& set, const double* q) noexcept;

/// \brief Targets as plain data: target i is the homogeneous 4x4 matrix, row-major (metres), at
///        data + stride·i; its last row is not read.
struct FrameRows {
  const double* data = nullptr;
  std::size_t stride = 16;  ///< doubles from one target to the next (16: contiguous)
};

/// The frame of a 4x4 homogeneous matrix, row-major (16 values; the last row is not read), as FrameRows are read.
KDL::Frame frameFromRows(const double* m) noexcept;

/// \brief Where the plain-data solveAllBatch writes, in caller-provided arrays (nothing is allocated per
///        target). Branch b of target i is entry 8i + b (its joint values at q + 6·(8i + b)), in the fixed
///        order of IkSolutionSet; each field is that of IkSolution. A null array is not written, except
///        \c codes, which is required.
struct BranchArrays {
  double* q = nullptr;               ///< n·8·6 joint values (rad); those of a branch that is not valid are invalid_q
  bool* valid = nullptr;             ///< n·8
  bool* in_limits = nullptr;         ///< n·8
  std::uint8_t* status = nullptr;    ///< n·8, KUKA Status
  std::uint8_t* turn = nullptr;      ///< n·8, KUKA Turn
  std::uint8_t* singular = nullptr;  ///< n·8, Singularity bits
  int* codes = nullptr;              ///< n, what CartToJntAll returns
  double invalid_q = 0.0;            ///< the joint values of a branch that does not reach the target (IkSolution: 0)
};

/// \brief Where the plain-data solveNearestBatch writes: \c q and \c codes are required, the others may be
///        null (not written, and not computed: the Status costs the description of the eight branches).
struct NearestArrays {
  double* q = nullptr;   ///< n·6 joint values; on an error code the six values are left unchanged
  int* codes = nullptr;  ///< n, what CartToJnt returns
  /// n: the KUKA Status of the branch this q is a 2π variant of (within 1e-6 rad; the highest such branch
  /// of CartToJntAll seeded with q), -1 on an error code or when no branch matches.
  std::int8_t* status = nullptr;
  std::int8_t* branch = nullptr;  ///< n: that branch's index (0 … 7), -1 as for status
  std::uint8_t* turn = nullptr;   ///< n: the KUKA Turn of q (conventions::kukaTurn), 0 on an error code
  bool* in_limits = nullptr;      ///< n: q inside every joint limit of the solver, false on an error code
};

/// \brief solveAllBatch on plain data: the same results, bit for bit, written into \p out (the scatter
///        runs on the worker threads).
/// \throws std::invalid_argument as solveAllBatch, and for a stride below 16.
BatchSummary solveAllBatch(const ChainIkSolverPos_Analytic& solver, const FrameRows& targets, std::size_t n,
                           const BranchArrays& out, const BatchSeeds& seeds = {}, const BatchOptions& options = {});

/// \brief solveNearestBatch on plain data: the same joint values and codes, bit for bit, and with them the
///        Status, branch, Turn and limit check of each solution (no second solve needed to classify it).
/// \throws std::invalid_argument as solveNearestBatch, and for a stride below 16.
BatchSummary solveNearestBatch(const ChainIkSolverPos_Analytic& solver, const FrameRows& targets, std::size_t n,
                               const BatchSeeds& seeds, const NearestArrays& out, const BatchOptions& options = {});

}  // namespace kuka_kdl::ik
