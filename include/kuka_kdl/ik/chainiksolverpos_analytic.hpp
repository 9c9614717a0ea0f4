/// \file
/// \brief The common part of kuka_kdl's closed-form position IK solvers for ortho-parallel arms with
///        a spherical wrist: a drop-in KDL::ChainIkSolverPos (replaces KDL::ChainIkSolverPos_NR_JL for
///        the KR 16 KS and KR 6). The solvers differ only in how they compute the eight branches:
///        ChainIkSolverPos_OPW (chainiksolverpos_opw.hpp), ChainIkSolverPos_Paul and
///        ChainIkSolverPos_Quadratic (the two papers' methods, done right).
#pragma once

#include <kuka_kdl/ik/ik_solution.hpp>
#include <kuka_kdl/ik/options.hpp>
#include <kuka_kdl/ik/opw_model.hpp>

#include <kdl/chainiksolver.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace kuka_kdl::ik {

struct Branch;  // one branch of a kernel (private: src/ik/kernels/opw_kernel.hpp)

namespace detail {
class Kernel;         // the private interface of a method's kernel (src/ik/kernels/kernel.hpp)
struct BatchAccess;   // the batch functions' door to the solver (src/ik/batch.cpp, batch.hpp)
struct BranchLimits;  // the solver's limits for the AVX2 steps after the kernel (src/ik/simd/branches_avx2.hpp)
}  // namespace detail
enum class SimdLevel;  // kuka_kdl/ik/batch.hpp
namespace detail {
enum class Method { opw, paul, quadratic };
/// Bytes the solver reserves for its kernel, inside the solver object: the kernel's virtual call on the
/// hot path then needs no pointer to another allocation (each kernel static_asserts that it fits).
inline constexpr std::size_t kKernelBytes = 640;
}  // namespace detail

/// \brief Closed-form IK of an OPW-class chain, with its parameters measured on the KDL chain itself
///        (opw_model.hpp). The three methods (ChainIkSolverPos_OPW, _Paul, _Quadratic) differ only in
///        their private kernel, which computes the eight branches; everything else is here.
///
/// CartToJnt returns the solution nearest to the seed, among all eight branches and all their 2π
/// variants inside the joint limits (A4 and A6 of the KUKA arms have ±350°), by the chosen metric;
/// ties go to the lower branch index, so the result is deterministic. CartToJntAll returns every
/// branch in the fixed order of IkSolutionSet with its KUKA Status and Turn.
///
/// Free joints. Where the closed form leaves a joint undetermined (a free joint), the solver
/// chooses it inside the limits, nearest to the seed by the metric:
///   - wrist (|sin A5| < 1e-12: only A4 + A6 (A5 at 0) or A4 − A6 (A5 at π) is defined): the split of
///     A4 and A6 is the exact minimiser of the metric on that line inside both joints' limits, over all
///     their 2π variants;
///   - shoulder (wrist centre within 1e-12 of the arm's size from the A1 axis): A1 is searched on a grid
///     of 721 points over a full turn of its range, the one nearest the seed, or over the whole range if
///     it is narrower (0.5° or finer; a narrower window also shifted by π, for the other shoulder); every
///     value is taken at its 2π variant inside the limits nearest the seed; ten times finer when
///     that finds nothing inside the limits, then refined by golden section around the best point;
///     every candidate is solved exactly. This costs about 1 ms per call (Paul's kernel 3×; up to
///     ~15 ms when no A1 works), and a set of feasible A1 narrower than the fine grid's step can be
///     missed;
///   - both at once (and with the elbow as well, code 107): the same search, with the wrist split at
///     every A1 candidate.
/// E_NO_SOLUTION_IN_LIMITS then means that no value of the free joint (on the wrist: exactly; on the
/// shoulder: on that grid) gives a solution inside the limits. In the warning band (|sin A5| or the wrist centre's
/// distance from A1 between 1e-12 and 1e-6) nothing is free: the solution is unique up to the branches and exact, and
/// the code only warns that a small change of the target can move A4/A6 (or A1) a lot. CartToJntAll chooses the free
/// joints the same way, nearest to its seed (or to zero without one), with one A1 for all branches.
///
/// Targets. \p p_in must be a proper rigid transform: finite, its rotation orthonormal within
/// Options::tolerances.target (max |RᵀR − I|) and det R = +1; a mirror frame (det −1) or a
/// non-orthonormal one gives E_INVALID_TARGET, NaN or Inf E_NON_FINITE_INPUT.
///
/// \note KDL conventions: like KDL's solvers it keeps a reference to \p chain, which must outlive the
///       solver. The constructor measures the chain: a solver is ready as soon as it is built. After
///       changing the chain call updateInternalDataStructures(); until then CartToJnt returns
///       E_NOT_UP_TO_DATE. CartToJnt allocates nothing and touches no shared state: separate
///       instances may run on separate threads, also on the same chain, and may be constructed in
///       parallel (construction only reads the chain; it evaluates a private copy, since
///       KDL::Joint::pose() writes a cache inside the joint). One instance is NOT shareable between
///       threads: like every KDL solver, each call stores its result code in the member \c error
///       (KDL::SolverI), so two concurrent calls on one instance race on it. Give each thread its own.
/// \note Units: m, rad. Frames: \p p_in is the chain's tip frame in the chain's base frame.
class ChainIkSolverPos_Analytic : public KDL::ChainIkSolverPos {
 public:
  // Solver-specific codes (beyond ±100, as KDL's own solvers do). One table, kCodes, drives strError.
  static constexpr int E_OUT_OF_REACH = -101;           ///< no branch reaches the target
  static constexpr int E_NO_SOLUTION_IN_LIMITS = -102;  ///< branches reach it, none inside the limits
  static constexpr int E_NOT_OPW_CHAIN = -103;          ///< the chain is not OPW-class (see extraction())
  static constexpr int E_NON_FINITE_INPUT = -104;       ///< NaN or Inf in the target or the seed
  static constexpr int E_INVALID_TARGET = -105;         ///< the target's rotation is not a proper rotation
  /// Success at or near a singularity: W_SINGULAR + Singularity bits (101 wrist, 102 shoulder, 104
  /// elbow, and their sums, e.g. 103 = wrist and shoulder, 107 all three). The solution is exact; a
  /// neighbourhood of the target may need large joint motion.
  static constexpr int W_SINGULAR = 100;

  struct CodeInfo {
    int code;
    const char* name;
    const char* text;
  };
  /// Every code these solvers return besides KDL's E_NOERROR, E_SIZE_MISMATCH and E_NOT_UP_TO_DATE.
  static constexpr CodeInfo kCodes[] = {
      {E_OUT_OF_REACH, "E_OUT_OF_REACH", "Target out of reach: no IK branch reaches it"},
      {E_NO_SOLUTION_IN_LIMITS, "E_NO_SOLUTION_IN_LIMITS",
       "Target reachable, but no IK solution is inside the joint limits"},
      {E_NOT_OPW_CHAIN, "E_NOT_OPW_CHAIN", "Chain is not an ortho-parallel arm with a spherical wrist"},
      {E_NON_FINITE_INPUT, "E_NON_FINITE_INPUT", "Target frame or seed contains NaN or Inf"},
      {E_INVALID_TARGET, "E_INVALID_TARGET",
       "Target rotation is not a proper rotation (not orthonormal, or a mirror with determinant -1)"},
      {W_SINGULAR + kWristSingular, "W_WRIST_SINGULAR",
       "Solved at or near a wrist singularity (A5 near 0: A4 and A6 nearly aligned)"},
      {W_SINGULAR + kShoulderSingular, "W_SHOULDER_SINGULAR",
       "Solved at or near a shoulder singularity (wrist centre near the A1 axis)"},
      {W_SINGULAR + kElbowSingular, "W_ELBOW_SINGULAR", "Solved at an elbow singularity (arm stretched or folded)"},
  };

  using Options = SolverOptions;

  ChainIkSolverPos_Analytic& operator=(const ChainIkSolverPos_Analytic&) = delete;
  ~ChainIkSolverPos_Analytic() override;

  /// \return E_NOERROR, W_SINGULAR + bits (success), E_NOT_UP_TO_DATE, E_NOT_OPW_CHAIN (checked before
  ///         the sizes: a 7-joint chain is not OPW-class), E_SIZE_MISMATCH, E_NON_FINITE_INPUT,
  ///         E_INVALID_TARGET, E_OUT_OF_REACH, E_NO_SOLUTION_IN_LIMITS. On error \p q_out is unchanged.
  int CartToJnt(const KDL::JntArray& q_init, const KDL::Frame& p_in, KDL::JntArray& q_out) override;

  /// \brief All eight branches. \p seed (optional, 6 values) is the reference for the free joints (see
  ///        above; zero without a seed).
  ///        Each solution's q is its branch value wrapped to (−π, π], or the 2π variant of a joint that
  ///        is inside that joint's limits when the wrapped value is not.
  /// \return as CartToJnt; E_NO_SOLUTION_IN_LIMITS when branches are valid but none is in limits
  ///         (\p out still holds them).
  int CartToJntAll(const KDL::Frame& p_in, IkSolutionSet& out, const KDL::JntArray* seed = nullptr);

  /// \brief The configuration a KUKA controller would take for an E6POS with Status \p status and
  ///        Turn \p turn: the branch with that Status, each joint the 2π variant inside its limits
  ///        whose sign matches its Turn bit.
  /// \return as CartToJnt; E_NO_SOLUTION_IN_LIMITS when no branch has that Status and Turn in limits.
  int CartToJntStatusTurn(const KDL::Frame& p_in, std::uint8_t status, std::uint8_t turn, KDL::JntArray& q_out);

  /// Re-measures the chain and rebuilds what the method derives from the model.
  void updateInternalDataStructures() override;
  const char* strError(const int error) const override;

  void setMetric(DistanceMetric metric) noexcept { options_.metric = metric; }
  const OpwExtraction& extraction() const noexcept { return extraction_; }
  /// Empty, or why the method refused the measured chain (then CartToJnt returns E_NOT_OPW_CHAIN).
  const std::string& rebuildError() const noexcept { return rebuild_error_; }
  const OpwModel& model() const noexcept { return extraction_.model; }
  /// Short name, as makeIkSolver knows it ("opw", "paul", "quadratic").
  const char* name() const noexcept;

 protected:
  /// The one constructor of every method (detail::AnalyticSolver forwards to it): builds the kernel of
  /// \p method and measures the chain, so the solver is complete when it returns.
  /// \param q_min, q_max joint limits (rad, 6 values; ±infinity for none).
  /// \param v_max axis speed limits (rad/s), used by DistanceMetric::time; empty: all 1.
  ChainIkSolverPos_Analytic(detail::Method method, const KDL::Chain& chain, const KDL::JntArray& q_min,
                            const KDL::JntArray& q_max, const KDL::JntArray& v_max, const Options& options);
  /// A copy refers to the same chain (as KDL's solvers do). Protected: copy a solver as its own class
  /// (ChainIkSolverPos_OPW, ...), never as this base, which would slice it and could outlive the chain
  /// of a makeIkSolver handle.
  ChainIkSolverPos_Analytic(const ChainIkSolverPos_Analytic& other);

  const Options& options() const noexcept { return options_; }
  const detail::Kernel& kernel() const noexcept;

 private:
  friend struct detail::BatchAccess;
  struct Nearest;
  using Branches = std::array<Branch, 8>;
  void rebuild();
  /// E_NOT_UP_TO_DATE, E_NOT_OPW_CHAIN or E_NOERROR: whether the solver can solve at all.
  int readiness() const noexcept;
  /// CartToJntAll after the kernel: \p branches (\p valid_count valid) for \p p_in and \p seed
  /// (nullptr: zero) → \p out and the code, the branches described at \p level (the same result at every
  /// level). Reads only this solver (the batch runs it on many threads).
  int allFromBranches(const KDL::Frame& p_in, const double* seed, Branches& branches, int valid_count,
                      IkSolutionSet& out, SimdLevel level) const noexcept;
  /// CartToJnt after the kernel: the solution nearest to \p seed into \p q (unchanged on error) and the code,
  /// chosen at \p level (the same result at every level).
  int nearestFromBranches(const KDL::Frame& p_in, const double* seed, const Branches& branches, int valid_count,
                          double* q, SimdLevel level) const noexcept;
  /// What src/ik/simd/branches_avx2.cpp needs of this solver.
  detail::BranchLimits branchLimits() const noexcept;
  int solveBranches(const Eigen::Isometry3d& tip, const double* seed, Branches& out) const noexcept;
  int checkInputs(const KDL::Frame& p_in, const double* seed) const noexcept;
  void describe(const Branch& b, int index, IkSolution& s) const noexcept;
  /// The power of two every distance to \p seed is multiplied by before the metric (its squares and
  /// sums then finite, whatever the seed and the limits): 1 (the plain distances) unless a seed value or
  /// a finite limit is beyond 2^497.
  double distanceScale(const double* seed) const noexcept;
  /// Updates \p best with the branch of \p branches nearest to \p seed (2π variants and the wrist
  /// split inside the limits; distances times \p scale, distanceScale()); \p a1 is recorded with it.
  void nearest(const Branches& branches, const double* seed, double scale, double a1, Nearest& best) const noexcept;
  /// nearest() for a branch with an aligned wrist: \p q and \p cost of its best choice; false if none.
  bool nearestSplit(const Branch& br, const double* seed, double scale, double* q, double* cost) const noexcept;
  /// The split of an aligned wrist (A4 = \p q4, A6 = \p q6 solve it; A6 moves by \p sigma per unit of
  /// A4 along the solutions) nearest to (\p s4, \p s6) inside the limits (distances times \p scale).
  /// \return false if none is inside.
  bool splitWrist(double q4, double q6, double sigma, double s4, double s6, double scale, double* o4,
                  double* o6) const noexcept;
  /// dA6/dA4 along the aligned wrist of branch \p b (its sign depends on whether A5 is at 0 or π).
  double wristSigma(const Branch& b) const noexcept;
  /// Where A1 is free: searches it over a full turn around \p seed[0] and updates \p best.
  void searchFreeA1(const Eigen::Isometry3d& tip, const double* seed, double scale, Nearest& best) const noexcept;
  /// CartToJntAll's free joints (Singularity bits \p free) of \p branches, chosen nearest to \p seed (or
  /// zero) as CartToJnt chooses them; \p valid_count is updated when A1 is re-solved.
  void chooseFreeJoints(const Eigen::Isometry3d& tip, const double* seed, unsigned free, Branches& branches,
                        int& valid_count) const noexcept;

  const KDL::Chain& chain_;
  unsigned int nj_ = 0, ns_ = 0;
  double q_min_[6], q_max_[6], v_max_[6];
  bool wraps_[6];  // the joint's range reaches beyond ±π on one side only (describe() searches 2π variants)
  double wrist_sigma_ = -1;  // dA6/dA4 along the aligned wrist (−sign4·sign6 of the model)
  double q3_stretched_ = 0;  // OpwModel::q3Stretched() of the measured model (KUKA Status bit 1)
  Options options_;
  OpwExtraction extraction_;
  std::string rebuild_error_;
  alignas(16) unsigned char kernel_[detail::kKernelBytes];  // the method's detail::Kernel
};

namespace detail {
/// \brief The public constructors of a method, written once: ChainIkSolverPos_OPW, _Paul and _Quadratic
///        inherit them.
template <Method M>
class AnalyticSolver : public ChainIkSolverPos_Analytic {
 public:
  /// \param q_min, q_max joint limits (rad, 6 values; ±infinity for none).
  /// \param v_max axis speed limits (rad/s), used by DistanceMetric::time; empty: all 1.
  AnalyticSolver(const KDL::Chain& chain, const KDL::JntArray& q_min, const KDL::JntArray& q_max,
                 const KDL::JntArray& v_max = KDL::JntArray(), const Options& options = Options())
      : ChainIkSolverPos_Analytic(M, chain, q_min, q_max, v_max, options) {}
  /// Without joint limits.
  explicit AnalyticSolver(const KDL::Chain& chain, const Options& options = Options())
      : ChainIkSolverPos_Analytic(M, chain, KDL::JntArray(), KDL::JntArray(), KDL::JntArray(), options) {}
};
}  // namespace detail

}  // namespace kuka_kdl::ik

// Top-level names (docs/architecture.md "Namespaces")
namespace kuka_kdl {
using ik::ChainIkSolverPos_Analytic;
}  // namespace kuka_kdl
