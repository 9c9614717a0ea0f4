/// \file
/// \brief Closed-form position IK for ortho-parallel arms with a spherical wrist, as a drop-in
///        KDL::ChainIkSolverPos (replaces KDL::ChainIkSolverPos_NR_JL for the KR 16 KS and KR 6).
#pragma once

#include <kuka_kdl/ik/ik_solution.hpp>
#include <kuka_kdl/ik/opw_kernel.hpp>
#include <kuka_kdl/ik/opw_model.hpp>

#include <kdl/chainiksolver.hpp>

namespace kuka_kdl {

namespace ik {
/// \brief Options of ChainIkSolverPos_OPW.
struct OpwSolverOptions {
  DistanceMetric metric = DistanceMetric::l2;  ///< how CartToJnt picks the solution nearest the seed
  OpwTolerances tolerances;
};
}  // namespace ik

/// \brief OPW closed-form IK (Brandstötter, Angerer & Hofbaur 2014; derived for kuka_kdl, see
///        opw_model.hpp) with its parameters measured on the KDL chain itself.
///
/// CartToJnt returns the solution nearest to the seed, among all eight branches and all their 2π
/// variants inside the joint limits (A4 and A6 of the KUKA arms have ±350°), by the chosen metric;
/// ties go to the lower branch index, so the result is deterministic. CartToJntAll returns every
/// branch in the fixed order of opw_kernel.hpp with its KUKA Status and Turn.
///
/// \note KDL conventions: like KDL's solvers it keeps a reference to \p chain, which must outlive the
///       solver; after changing the chain call updateInternalDataStructures(), until then CartToJnt
///       returns E_NOT_UP_TO_DATE. CartToJnt allocates nothing and touches no shared state: separate
///       instances may run on separate threads, also on the same chain, and may be constructed in
///       parallel (construction only reads the chain; it evaluates a private copy, since
///       KDL::Joint::pose() writes a cache inside the joint).
/// \note Units: m, rad. Frames: \p p_in is the chain's tip frame in the chain's base frame.
class ChainIkSolverPos_OPW : public KDL::ChainIkSolverPos {
 public:
  // Solver-specific codes (beyond ±100, as KDL's own solvers do). One table, kCodes, drives strError.
  static constexpr int E_OUT_OF_REACH = -101;           ///< no branch reaches the target
  static constexpr int E_NO_SOLUTION_IN_LIMITS = -102;  ///< branches reach it, none inside the limits
  static constexpr int E_NOT_OPW_CHAIN = -103;          ///< the chain is not OPW-class (see extraction())
  static constexpr int E_NON_FINITE_INPUT = -104;       ///< NaN or Inf in the target or the seed
  /// Success near a singularity: W_SINGULAR + Singularity bits (101 wrist, 102 shoulder, 104 elbow,
  /// and their sums, e.g. 103 = wrist and shoulder). The solution is exact; a neighbourhood of the
  /// seed may need large joint motion.
  static constexpr int W_SINGULAR = 100;

  struct CodeInfo {
    int code;
    const char* name;
    const char* text;
  };
  /// Every code this solver returns besides KDL's E_NOERROR, E_SIZE_MISMATCH and E_NOT_UP_TO_DATE.
  static constexpr CodeInfo kCodes[] = {
      {E_OUT_OF_REACH, "E_OUT_OF_REACH", "Target out of reach: no IK branch reaches it"},
      {E_NO_SOLUTION_IN_LIMITS, "E_NO_SOLUTION_IN_LIMITS", "Target reachable, but no IK solution is inside the joint limits"},
      {E_NOT_OPW_CHAIN, "E_NOT_OPW_CHAIN", "Chain is not an ortho-parallel arm with a spherical wrist"},
      {E_NON_FINITE_INPUT, "E_NON_FINITE_INPUT", "Target frame or seed contains NaN or Inf"},
      {W_SINGULAR + ik::kWristSingular, "W_WRIST_SINGULAR", "Solved at a wrist singularity (A5 near 0): A4 taken from the seed"},
      {W_SINGULAR + ik::kShoulderSingular, "W_SHOULDER_SINGULAR", "Solved at a shoulder singularity (wrist centre on the A1 axis): A1 taken from the seed"},
      {W_SINGULAR + ik::kElbowSingular, "W_ELBOW_SINGULAR", "Solved at an elbow singularity (arm stretched or folded)"},
  };

  using Options = ik::OpwSolverOptions;

  /// \param q_min, q_max joint limits (rad, 6 values; ±infinity for none).
  /// \param v_max axis speed limits (rad/s), used by DistanceMetric::time; empty: all 1.
  ChainIkSolverPos_OPW(const KDL::Chain& chain, const KDL::JntArray& q_min, const KDL::JntArray& q_max,
                       const KDL::JntArray& v_max = KDL::JntArray(), const Options& options = Options());
  /// Without joint limits.
  explicit ChainIkSolverPos_OPW(const KDL::Chain& chain, const Options& options = Options());

  /// \return E_NOERROR, W_SINGULAR + bits (success), E_NOT_UP_TO_DATE, E_SIZE_MISMATCH,
  ///         E_NOT_OPW_CHAIN, E_NON_FINITE_INPUT, E_OUT_OF_REACH, E_NO_SOLUTION_IN_LIMITS. On error
  ///         \p q_out is unchanged.
  int CartToJnt(const KDL::JntArray& q_init, const KDL::Frame& p_in, KDL::JntArray& q_out) override;

  /// \brief All eight branches. \p seed (optional, 6 values) picks the free joint at a singularity.
  ///        Each solution's q is its branch value wrapped to (−π, π], or the 2π variant of a joint that
  ///        is inside that joint's limits when the wrapped value is not.
  /// \return as CartToJnt; E_NO_SOLUTION_IN_LIMITS when branches are valid but none is in limits
  ///         (\p out still holds them).
  int CartToJntAll(const KDL::Frame& p_in, ik::IkSolutionSet& out, const KDL::JntArray* seed = nullptr);

  /// \brief The configuration a KUKA controller would take for an E6POS with Status \p status and
  ///        Turn \p turn: the branch with that Status, each joint the 2π variant inside its limits
  ///        whose sign matches its Turn bit.
  /// \return as CartToJnt; E_NO_SOLUTION_IN_LIMITS when no branch has that Status and Turn in limits.
  int CartToJntStatusTurn(const KDL::Frame& p_in, std::uint8_t status, std::uint8_t turn, KDL::JntArray& q_out);

  void updateInternalDataStructures() override;
  const char* strError(const int error) const override;

  void setMetric(ik::DistanceMetric metric) noexcept { options_.metric = metric; }
  const ik::OpwExtraction& extraction() const noexcept { return extraction_; }
  const ik::OpwModel& model() const noexcept { return extraction_.model; }

 private:
  int checkInputs(const KDL::Frame& p_in, const double* seed) const noexcept;
  bool nearestVariant(int joint, double value, double seed, double* out) const noexcept;
  void describe(const ik::OpwBranch& b, int index, ik::IkSolution& s) const noexcept;

  const KDL::Chain& chain_;
  unsigned int nj_ = 0, ns_ = 0;
  double q_min_[6], q_max_[6], v_max_[6];
  Options options_;
  ik::OpwExtraction extraction_;
  ik::OpwBranches branches_;  // scratch, preallocated
};

}  // namespace kuka_kdl
