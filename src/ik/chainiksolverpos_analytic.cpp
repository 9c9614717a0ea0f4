#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>

#include <cmath>
#include <limits>

namespace kuka_kdl {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kLimitTol = 1e-12;  // a value this far outside a limit is on it (rounding)
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

ChainIkSolverPos_Analytic::ChainIkSolverPos_Analytic(const KDL::Chain& chain, const KDL::JntArray& q_min,
                                                     const KDL::JntArray& q_max, const KDL::JntArray& v_max,
                                                     const Options& options)
    : chain_(chain), options_(options) {
  for (unsigned i = 0; i < 6; ++i) {
    q_min_[i] = i < q_min.rows() ? q_min(i) : -kInf;
    q_max_[i] = i < q_max.rows() ? q_max(i) : kInf;
    v_max_[i] = i < v_max.rows() && v_max(i) > 0 ? v_max(i) : 1.0;
    // A range that contains (−π, π] holds every wrapped value; one inside (−π, π) holds none of
    // their 2π variants (both up to kLimitTol). Only the others need the variant search in describe().
    const double lo = q_min_[i] - kLimitTol, hi = q_max_[i] + kLimitTol;
    wraps_[i] = !(lo <= -kPi && hi >= kPi) && !(lo > -kPi && hi <= kPi);
  }
}

void ChainIkSolverPos_Analytic::updateInternalDataStructures() {
  nj_ = chain_.getNrOfJoints();
  ns_ = chain_.getNrOfSegments();
  extraction_ = ik::extractOpwModel(chain_);
  rebuild_error_.clear();
  if (extraction_.ok && !rebuild(&rebuild_error_)) {
    extraction_.ok = false;
    extraction_.property = "solver";
    extraction_.message = rebuild_error_;
  }
  error = extraction_.ok ? E_NOERROR : E_NOT_OPW_CHAIN;
}

const char* ChainIkSolverPos_Analytic::strError(const int code) const {
  for (const CodeInfo& c : kCodes)
    if (c.code == code) return c.text;
  if (code > W_SINGULAR && code < W_SINGULAR + 8)
    return "Solved at a combination of singularities (see the bits of code - 100)";
  return KDL::ChainIkSolverPos::strError(code);
}

int ChainIkSolverPos_Analytic::checkInputs(const KDL::Frame& p_in, const double* seed) const noexcept {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(p_in.p(i))) return E_NON_FINITE_INPUT;
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p_in.M(i, k))) return E_NON_FINITE_INPUT;
  }
  if (seed)
    for (int i = 0; i < 6; ++i)
      if (!std::isfinite(seed[i])) return E_NON_FINITE_INPUT;
  return E_NOERROR;
}

namespace {
// Rounding without libm calls (the baseline x86-64 target has no roundsd): exact for |x| < 2⁵¹.
inline double roundNearest(double x) noexcept {
  constexpr double kRound = 6755399441055744.0;  // 1.5·2⁵²
  return (x + kRound) - kRound;
}
inline double floorFast(double x) noexcept {
  const double r = roundNearest(x);
  return r > x ? r - 1 : r;
}
inline double ceilFast(double x) noexcept {
  const double r = roundNearest(x);
  return r < x ? r + 1 : r;
}
}  // namespace

bool ik::nearestVariant(double value, double reference, double lo, double hi, double* out) noexcept {
  // |value + 2πk − reference| is convex in k: the rounded k, moved into the limits' range of k.
  if (value >= lo && value <= hi && std::abs(value - reference) <= 0.5 * kTwoPi) {  // k = 0, the common case
    *out = value;
    return true;
  }
  constexpr double kInvTwoPi = 1.0 / kTwoPi;
  double k = roundNearest((reference - value) * kInvTwoPi);
  if (std::isfinite(lo)) k = std::max(k, ceilFast((lo - kLimitTol - value) * kInvTwoPi));
  if (std::isfinite(hi)) k = std::min(k, floorFast((hi + kLimitTol - value) * kInvTwoPi));
  const double v = value + kTwoPi * k;
  if (v < lo - kLimitTol || v > hi + kLimitTol) return false;
  *out = std::min(hi, std::max(lo, v));
  return true;
}

void ChainIkSolverPos_Analytic::describe(const ik::OpwBranch& b, int index, ik::IkSolution& s) const noexcept {
  // Writes every field of \p s. Branch-free except for the variant search of a joint whose range
  // reaches beyond ±π on one side only: which branches are in limits is data, not control flow.
  if (!b.valid) {
    s = ik::IkSolution{};
    s.branch = static_cast<std::uint8_t>(index);
    return;
  }
  s.branch = static_cast<std::uint8_t>(index);
  s.valid = true;
  s.singular = b.singular;
  unsigned outside = 0, turn = 0;
  for (unsigned i = 0; i < 6; ++i) {
    const double v = b.q[i];
    const bool in = (v >= q_min_[i] - kLimitTol) & (v <= q_max_[i] + kLimitTol);
    double c = in ? std::min(q_max_[i], std::max(q_min_[i], v)) : v;
    bool ok = in;
    if (!in & wraps_[i]) ok = ik::nearestVariant(v, v, q_min_[i], q_max_[i], &c);
    c = std::abs(c) < 1e-12 ? 0.0 : c;  // a rounding residue must not set a Turn bit
    s.q[i] = c;
    outside |= static_cast<unsigned>(!ok) << i;
    turn |= static_cast<unsigned>(c < 0) << i;  // KUKA Turn
  }
  s.in_limits = outside == 0;
  s.turn = static_cast<std::uint8_t>(turn);
  s.status = kukaStatus(b.overhead, s.q[2] >= extraction_.model.q3_stretched, s.q[4] < 0);
}

int ChainIkSolverPos_Analytic::CartToJntAll(const KDL::Frame& p_in, ik::IkSolutionSet& out, const KDL::JntArray* seed) {
  const auto fail = [&](int code) {
    out = ik::IkSolutionSet{};
    return (error = code);
  };
  if (nj_ != chain_.getNrOfJoints() || ns_ != chain_.getNrOfSegments()) return fail(E_NOT_UP_TO_DATE);
  if (seed && seed->rows() != 6) return fail(E_SIZE_MISMATCH);
  if (!extraction_.ok) return fail(E_NOT_OPW_CHAIN);
  const double* seed_data = seed ? seed->data.data() : nullptr;
  if (const int e = checkInputs(p_in, seed_data)) return fail(e);
  // On the stack, beside the kernel's scratch. As a member it sat at a random 4 KiB offset from the
  // stack (ASLR), and in about a third of the processes its loads aliased the kernel's stores (4K
  // aliasing): all solutions took 410 ns instead of 340 ns.
  ik::OpwBranches branches;
  out.valid_count = solveBranches(ik::toIsometry(p_in), seed_data, branches);
  out.in_limits_count = 0;
  unsigned singular = 0;
  for (int i = 0; i < 8; ++i) {
    describe(branches[static_cast<std::size_t>(i)], i, out.solutions[static_cast<std::size_t>(i)]);
    if (out.solutions[static_cast<std::size_t>(i)].in_limits) ++out.in_limits_count;
    singular |= out.solutions[static_cast<std::size_t>(i)].singular;
  }
  if (out.valid_count == 0) return (error = E_OUT_OF_REACH);
  if (out.in_limits_count == 0) return (error = E_NO_SOLUTION_IN_LIMITS);
  return (error = singular ? W_SINGULAR + static_cast<int>(singular) : E_NOERROR);
}

int ChainIkSolverPos_Analytic::CartToJntStatusTurn(const KDL::Frame& p_in, std::uint8_t status, std::uint8_t turn,
                                                   KDL::JntArray& q_out) {
  if (q_out.rows() != 6) return (error = E_SIZE_MISMATCH);
  ik::IkSolutionSet all;
  const int code = CartToJntAll(p_in, all);
  if (code < 0 && code != E_NO_SOLUTION_IN_LIMITS) return code;
  for (const ik::IkSolution& s : all.solutions) {
    if (!s.valid || s.status != status) continue;
    double q[6];
    bool ok = true;
    for (int i = 0; i < 6 && ok; ++i) {
      // Among the 2π variants inside the limits, the one whose sign is the Turn bit's; the smallest in
      // magnitude if several are (ranges wider than ±360°).
      const bool negative = (turn >> i) & 1u;
      ok = false;
      for (int k = -2; k <= 2; ++k) {
        const double c = s.q[static_cast<std::size_t>(i)] + k * kTwoPi;
        if (c < q_min_[i] || c > q_max_[i] || (c < 0) != negative) continue;
        if (!ok || std::abs(c) < std::abs(q[i])) q[i] = c;
        ok = true;
      }
    }
    if (!ok) continue;
    for (unsigned i = 0; i < 6; ++i) q_out(i) = q[i];
    return (error = s.singular ? W_SINGULAR + static_cast<int>(s.singular) : E_NOERROR);
  }
  return (error = E_NO_SOLUTION_IN_LIMITS);
}

int ChainIkSolverPos_Analytic::CartToJnt(const KDL::JntArray& q_init, const KDL::Frame& p_in, KDL::JntArray& q_out) {
  if (nj_ != chain_.getNrOfJoints() || ns_ != chain_.getNrOfSegments()) return (error = E_NOT_UP_TO_DATE);
  if (q_init.rows() != 6 || q_out.rows() != 6) return (error = E_SIZE_MISMATCH);
  if (!extraction_.ok) return (error = E_NOT_OPW_CHAIN);
  const double* seed = q_init.data.data();
  if (const int e = checkInputs(p_in, seed)) return (error = e);
  ik::OpwBranches branches;
  if (solveBranches(ik::toIsometry(p_in), seed, branches) == 0) return (error = E_OUT_OF_REACH);

  double best_cost = kInf;
  int best = -1;
  double best_q[6] = {0, 0, 0, 0, 0, 0};
  for (int b = 0; b < 8; ++b) {
    const ik::OpwBranch& br = branches[static_cast<std::size_t>(b)];
    if (!br.valid) continue;
    double q[6];
    double cost = 0;
    bool ok = true;
    for (int i = 0; i < 6 && ok; ++i) {
      ok = ik::nearestVariant(br.q[static_cast<std::size_t>(i)], seed[i], q_min_[i], q_max_[i], &q[i]);
      if (!ok) break;
      const double d = std::abs(q[i] - seed[i]);
      switch (options_.metric) {
        case ik::DistanceMetric::l2:
          cost += d * d;
          break;
        case ik::DistanceMetric::max_abs:
          cost = std::max(cost, d);
          break;
        case ik::DistanceMetric::time:
          cost = std::max(cost, d / v_max_[i]);
          break;
      }
      ok = cost < best_cost;  // every metric only grows joint by joint: this branch can no longer win
    }
    if (ok) {
      best_cost = cost;
      best = b;
      for (int i = 0; i < 6; ++i) best_q[i] = q[i];
    }
  }
  if (best < 0) return (error = E_NO_SOLUTION_IN_LIMITS);
  for (unsigned i = 0; i < 6; ++i) q_out(i) = best_q[i];
  const unsigned singular = branches[static_cast<std::size_t>(best)].singular;
  return (error = singular ? W_SINGULAR + static_cast<int>(singular) : E_NOERROR);
}

}  // namespace kuka_kdl
