#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>

#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include "simd/branches_avx2.hpp"
#include "kernels/fast_math.hpp"
#include "kernels/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <new>

namespace kuka_kdl::ik {

using core::kPi;
using core::kTwoPi;

namespace {
constexpr double kLimitTol = 1e-12;
// The layouts src/ik/simd/branches_avx2.cpp reads and writes as bytes, and the metric's numbers there.
namespace layout = detail::layout;
static_assert(sizeof(Branch) == layout::kBranchSize && offsetof(Branch, q) == layout::kBranchQ &&
              offsetof(Branch, valid) == layout::kBranchValid &&
              offsetof(Branch, overhead) == layout::kBranchOverhead &&
              offsetof(Branch, singular) == layout::kBranchSingular && offsetof(Branch, free) == layout::kBranchFree);
static_assert(sizeof(IkSolution) == layout::kSolutionSize && offsetof(IkSolution, q) == layout::kSolutionQ &&
              offsetof(IkSolution, valid) == layout::kSolutionValid &&
              offsetof(IkSolution, in_limits) == layout::kSolutionInLimits &&
              offsetof(IkSolution, branch) == layout::kSolutionBranch &&
              offsetof(IkSolution, status) == layout::kSolutionStatus &&
              offsetof(IkSolution, turn) == layout::kSolutionTurn &&
              offsetof(IkSolution, singular) == layout::kSolutionSingular &&
              offsetof(IkSolution, free) == layout::kSolutionFree);
static_assert(sizeof(bool) == 1 && sizeof(unsigned) == 4 && sizeof(std::array<double, 6>) == 48);
static_assert(static_cast<int>(DistanceMetric::l2) == 0 && static_cast<int>(DistanceMetric::max_abs) == 1 &&
              static_cast<int>(DistanceMetric::time) == 2);  // a value this far outside a limit is on it (rounding)
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinSpeed = 0x1p-500;
constexpr int kPlainDistanceExponent = 500;  // distances below 2^500: their squares and sums are finite
}  // namespace

/// The best choice found so far by nearest(); cost is +infinity until one is found.
struct ChainIkSolverPos_Analytic::Nearest {
  double cost;
  double q[6];
  double a1;  // the value passed to the kernel for A1 (matters where A1 is free)
  unsigned singular;
};

namespace {
detail::Kernel* constructKernel(detail::Method method, void* storage) {
  switch (method) {
    case detail::Method::paul:
      return detail::constructPaulKernel(storage);
    case detail::Method::quadratic:
      return detail::constructQuadraticKernel(storage);
    case detail::Method::opw:
      break;
  }
  return detail::constructOpwKernel(storage);
}
}  // namespace

ChainIkSolverPos_Analytic::ChainIkSolverPos_Analytic(detail::Method method, const KDL::Chain& chain,
                                                     const KDL::JntArray& q_min, const KDL::JntArray& q_max,
                                                     const KDL::JntArray& v_max, const Options& options)
    : chain_(chain), options_(options) {
  for (unsigned i = 0; i < 6; ++i) {
    q_min_[i] = i < q_min.rows() ? q_min(i) : -kInf;
    q_max_[i] = i < q_max.rows() ? q_max(i) : kInf;
    // A speed limit below 2^-500 rad/s (a hostile model's) counts as 2^-500: the time metric's d / v
    // then stays finite for every distance of distanceScale()'s size.
    v_max_[i] = i < v_max.rows() && v_max(i) > 0 ? std::max(v_max(i), kMinSpeed) : 1.0;
    // A range that contains (−π, π] holds every wrapped value; one inside (−π, π) holds none of
    // their 2π variants (both up to kLimitTol). Only the others need the variant search in describe().
    const double lo = q_min_[i] - kLimitTol, hi = q_max_[i] + kLimitTol;
    wraps_[i] = !(lo <= -kPi && hi >= kPi) && !(lo > -kPi && hi <= kPi);
  }
  constructKernel(method, kernel_);
  try {
    rebuild();     // complete: no second step
  } catch (...) {  // the destructor does not run for a constructor that throws: end the kernel here
    kernel().~Kernel();
    throw;
  }
}

ChainIkSolverPos_Analytic::ChainIkSolverPos_Analytic(const ChainIkSolverPos_Analytic& other)
    : KDL::ChainIkSolverPos(other),
      chain_(other.chain_),
      nj_(other.nj_),
      ns_(other.ns_),
      wrist_sigma_(other.wrist_sigma_),
      q3_stretched_(other.q3_stretched_),
      options_(other.options_),
      extraction_(other.extraction_),
      rebuild_error_(other.rebuild_error_) {
  std::copy(other.q_min_, other.q_min_ + 6, q_min_);
  std::copy(other.q_max_, other.q_max_ + 6, q_max_);
  std::copy(other.v_max_, other.v_max_ + 6, v_max_);
  std::copy(other.wraps_, other.wraps_ + 6, wraps_);
  other.kernel().copyInto(kernel_);
}

ChainIkSolverPos_Analytic::~ChainIkSolverPos_Analytic() {
  kernel().~Kernel();
}

const detail::Kernel& ChainIkSolverPos_Analytic::kernel() const noexcept {
  return *std::launder(reinterpret_cast<const detail::Kernel*>(kernel_));
}

const char* ChainIkSolverPos_Analytic::name() const noexcept {
  return kernel().name();
}

void ChainIkSolverPos_Analytic::updateInternalDataStructures() {
  rebuild();
}

void ChainIkSolverPos_Analytic::rebuild() {
  nj_ = chain_.getNrOfJoints();
  ns_ = chain_.getNrOfSegments();
  extraction_ = extractOpwModel(chain_);
  wrist_sigma_ = -extraction_.model.sign[3] * extraction_.model.sign[5];
  q3_stretched_ = extraction_.model.q3Stretched();
  rebuild_error_.clear();
  if (extraction_.ok) {
    auto& k = *std::launder(reinterpret_cast<detail::Kernel*>(kernel_));
    rebuild_error_ = k.rebuild(extraction_.model);
    if (!rebuild_error_.empty()) {
      extraction_.ok = false;
      extraction_.property = "solver";
      extraction_.message = rebuild_error_;
    }
  }
  error = extraction_.ok ? E_NOERROR : E_NOT_OPW_CHAIN;
}

// The one virtual call of the hot path: the kernel lives inside this object (no pointer to follow).
inline int ChainIkSolverPos_Analytic::solveBranches(const Eigen::Isometry3d& tip, const double* seed,
                                                    Branches& out) const noexcept {
  return kernel().solve(tip, seed, out, options_.tolerances);
}

const char* ChainIkSolverPos_Analytic::strError(const int code) const {
  for (const CodeInfo& c : kCodes)
    if (c.code == code) return c.text;
  if (code > W_SINGULAR && code < W_SINGULAR + 8)
    return "Solved at a combination of singularities (see the bits of code - 100)";
  return KDL::ChainIkSolverPos::strError(code);
}

int ChainIkSolverPos_Analytic::checkInputs(const KDL::Frame& p_in, const double* seed) const noexcept {
  // One test on the common path: NaN or Inf in R makes the rotation check fail (NaN or Inf), and in
  // p or the seed makes the sum of x − x (0 for every finite x) NaN. Only a failure is classified.
  const RotationCheck c = checkRotation(p_in.M);
  double zero = (p_in.p(0) - p_in.p(0)) + (p_in.p(1) - p_in.p(1)) + (p_in.p(2) - p_in.p(2));
  if (seed)
    for (int i = 0; i < 6; ++i) zero += seed[i] - seed[i];
  if (zero == 0 && c.orthonormality_error <= options_.tolerances.target && c.det > 0) return E_NOERROR;
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p_in.p(i))) return E_NON_FINITE_INPUT;
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(p_in.M.data[i])) return E_NON_FINITE_INPUT;
  if (seed)
    for (int i = 0; i < 6; ++i)
      if (!std::isfinite(seed[i])) return E_NON_FINITE_INPUT;
  return E_INVALID_TARGET;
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

bool nearestVariant(double value, double reference, double lo, double hi, double* out) noexcept {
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

void ChainIkSolverPos_Analytic::describe(const Branch& b, int index, IkSolution& s) const noexcept {
  // Writes every field of \p s. Branch-free except for the variant search of a joint whose range
  // reaches beyond ±π on one side only: which branches are in limits is data, not control flow.
  if (!b.valid) {
    s = IkSolution{};
    s.branch = static_cast<std::uint8_t>(index);
    return;
  }
  s.branch = static_cast<std::uint8_t>(index);
  s.valid = true;
  s.singular = b.singular;
  s.free = b.free;
  unsigned outside = 0, turn = 0;
  for (unsigned i = 0; i < 6; ++i) {
    const double v = b.q[i];
    const bool in = (v >= q_min_[i] - kLimitTol) & (v <= q_max_[i] + kLimitTol);
    double c = in ? std::min(q_max_[i], std::max(q_min_[i], v)) : v;
    bool ok = in;
    if (!in & wraps_[i]) ok = nearestVariant(v, v, q_min_[i], q_max_[i], &c);
    c = std::abs(c) < 1e-12 ? 0.0 : c;  // a rounding residue must not set a Turn bit
    s.q[i] = c;
    outside |= static_cast<unsigned>(!ok) << i;
    turn |= static_cast<unsigned>(c < 0) << i;  // KUKA Turn
  }
  s.in_limits = outside == 0;
  s.turn = static_cast<std::uint8_t>(turn);
  s.status = conventions::kukaStatus(b.overhead, s.q[2] >= q3_stretched_, s.q[4] < 0);
}

double ChainIkSolverPos_Analytic::distanceScale(const double* seed) const noexcept {
  // |q − seed| < 2^e for every candidate q: q is inside the finite limits or within π of the seed.
  int e = 0;
  for (int i = 0; i < 6; ++i) {
    double b = std::max(std::abs(seed[i]), 4.0);
    if (std::isfinite(q_min_[i])) b = std::max(b, std::abs(q_min_[i]));
    if (std::isfinite(q_max_[i])) b = std::max(b, std::abs(q_max_[i]));
    e = std::max(e, std::ilogb(b) + 3);
  }
  return e <= kPlainDistanceExponent ? 1.0 : std::ldexp(1.0, -e);
}

namespace {
// |a − b|·scale without overflow (scale a power of two; 1: exactly |a − b|).
inline double scaledDistance(double a, double b, double scale) noexcept {
  return std::abs(a * scale - b * scale);
}

// One joint's distance added to a metric's running cost: every metric only grows joint by joint.
inline double addDistance(DistanceMetric metric, double cost, double d, double v) noexcept {
  switch (metric) {
    case DistanceMetric::l2:
      return cost + d * d;
    case DistanceMetric::max_abs:
      return std::max(cost, d);
    case DistanceMetric::time:
      return std::max(cost, d / v);
  }
  return cost;
}
}  // namespace

double ChainIkSolverPos_Analytic::wristSigma(const Branch& b) const noexcept {
  // At θ5 = 0 the wrist is Rx(θ4 + θ6), at θ5 = π it is Rx(θ4 − θ6)·Ry(π): the line turns with cos θ5.
  const OpwModel& m = extraction_.model;
  return std::cos(m.sign[4] * b.q[4] + m.offset[4]) >= 0 ? wrist_sigma_ : -wrist_sigma_;
}

bool ChainIkSolverPos_Analytic::splitWrist(double q4, double q6, double sg, double s4, double s6, double scale,
                                           double* o4, double* o6) const noexcept {
  // The aligned wrist's solutions: A4 = x (any real), A6 = a_m + σ·x with a_m = a0 + 2πm. For each line m
  // the metric on (x, A6) is convex in x, so its minimiser inside the limits is the free minimiser
  // clamped to the feasible interval; and the best cost over the lines is convex in m (a distance to
  // parallel sections of a convex box), so a descent from the line nearest the seed finds the best m.
  const double a0 = q6 - sg * q4;
  const double lo4 = q_min_[3] - kLimitTol, hi4 = q_max_[3] + kLimitTol;
  const double lo6 = q_min_[5] - kLimitTol, hi6 = q_max_[5] + kLimitTol;
  const double v4 = v_max_[3], v6 = v_max_[5];
  constexpr double kInvTwoPi = 1.0 / kTwoPi;
  // a = A6 − σ·A4 over the limit box is [a_min, a_max]: exactly the lines that meet the box.
  const double a_min = lo6 - std::max(sg * lo4, sg * hi4), a_max = hi6 - std::min(sg * lo4, sg * hi4);
  const double m_lo = std::ceil((a_min - a0) * kInvTwoPi), m_hi = std::floor((a_max - a0) * kInvTwoPi);
  if (!(m_lo <= m_hi)) return false;
  const auto solveLine = [&](double m, double* x_out) {
    const double a = a0 + kTwoPi * m;
    double x_lo = sg > 0 ? lo6 - a : a - hi6, x_hi = sg > 0 ? hi6 - a : a - lo6;
    x_lo = std::max(x_lo, lo4);
    x_hi = std::min(x_hi, hi4);
    if (!(x_lo <= x_hi)) return kInf;
    const double p = sg * (s6 - a);  // the A4 value at which A6 equals the seed's
    double x = options_.metric == DistanceMetric::time ? (s4 * v6 + p * v4) / (v4 + v6) : 0.5 * (s4 + p);
    if (!std::isfinite(x))  // seeds near the largest doubles: the same weighted means, without overflow
      x = options_.metric == DistanceMetric::time ? s4 * (v6 / (v4 + v6)) + p * (v4 / (v4 + v6)) : 0.5 * s4 + 0.5 * p;
    x = std::min(x_hi, std::max(x_lo, x));
    *x_out = x;
    const double d4 = scaledDistance(x, s4, scale), d6 = scaledDistance(a + sg * x, s6, scale);
    return addDistance(options_.metric, addDistance(options_.metric, 0.0, d4, v4), d6, v6);
  };
  double m = std::round((s6 - sg * s4 - a0) * kInvTwoPi);
  if (!std::isfinite(m)) m = std::round(s6 * kInvTwoPi - sg * s4 * kInvTwoPi - a0 * kInvTwoPi);  // huge seeds
  m = std::min(m_hi, std::max(m_lo, m));
  double x = 0;
  double best = solveLine(m, &x);
  for (const double dir : {1.0, -1.0}) {
    for (int step = 0; step < 64; ++step) {  // bounded: the cost grows quadratically away from the seed
      const double k = m + dir;
      if (k < m_lo || k > m_hi) break;
      double xk = 0;
      const double c = solveLine(k, &xk);
      if (!(c < best)) break;
      best = c, m = k, x = xk;
    }
  }
  if (!std::isfinite(best)) return false;
  *o4 = std::min(q_max_[3], std::max(q_min_[3], x));
  *o6 = std::min(q_max_[5], std::max(q_min_[5], a0 + kTwoPi * m + sg * x));
  return true;
}

bool ChainIkSolverPos_Analytic::nearestSplit(const Branch& br, const double* seed, double scale, double* q,
                                             double* cost) const noexcept {
  // The aligned wrist: A4 and A6 chosen together, the other joints as usual.
  if (!splitWrist(br.q[3], br.q[5], wristSigma(br), seed[3], seed[5], scale, &q[3], &q[5])) return false;
  double c = 0;
  for (int i = 0; i < 6; ++i) {
    if (i != 3 && i != 5 && !nearestVariant(br.q[static_cast<std::size_t>(i)], seed[i], q_min_[i], q_max_[i], &q[i]))
      return false;
    c = addDistance(options_.metric, c, scaledDistance(q[i], seed[i], scale), v_max_[i]);
  }
  *cost = c;
  return true;
}

// Inlined into CartToJnt, its hot caller (the rare aligned wrist is a call to nearestSplit).
inline void ChainIkSolverPos_Analytic::nearest(const Branches& branches, const double* seed, double scale, double a1,
                                               Nearest& best) const noexcept {
  for (int b = 0; b < 8; ++b) {
    const Branch& br = branches[static_cast<std::size_t>(b)];
    if (!br.valid) continue;
    double q[6];
    double cost = 0;
    bool ok = true;
    if (br.free & kWristSingular) {
      ok = nearestSplit(br, seed, scale, q, &cost) && cost < best.cost;
    } else {
      for (int i = 0; i < 6 && ok; ++i) {
        ok = nearestVariant(br.q[static_cast<std::size_t>(i)], seed[i], q_min_[i], q_max_[i], &q[i]);
        if (!ok) break;
        cost = addDistance(options_.metric, cost, scaledDistance(q[i], seed[i], scale), v_max_[i]);
        ok = cost < best.cost;  // every metric only grows joint by joint: this branch can no longer win
      }
    }
    if (ok) {
      best.cost = cost;
      best.a1 = a1;
      best.singular = br.singular;
      for (int i = 0; i < 6; ++i) best.q[i] = q[i];
    }
  }
}

void ChainIkSolverPos_Analytic::searchFreeA1(const Eigen::Isometry3d& tip, const double* seed, double scale,
                                             Nearest& best) const noexcept {
  // \p best already holds the seed's own A1. Every candidate is solved exactly by the kernel (which
  // takes the free A1 from the seed it is given); the cost is measured from the real seed.
  double s[6];
  for (int i = 0; i < 6; ++i) s[i] = seed[i];
  Branches branches;
  const auto cost = [&](double x) {
    Nearest local{kInf, {0, 0, 0, 0, 0, 0}, x, 0};
    s[0] = x;
    if (solveBranches(tip, s, branches) > 0) nearest(branches, seed, scale, x, local);
    if (local.cost < best.cost) best = local;
    return local.cost;
  };
  // The A1 values to try: a full turn of the limits' range, the one nearest the seed (every angle the
  // limits allow then has a value in it; the cost takes each at its variant nearest the seed), or the
  // whole range when it is narrower. The kernel's other shoulder is the same A1 + π, so a narrower
  // window is tried shifted by π as well.
  double lo = q_min_[0], hi = q_max_[0];
  if (!(hi - lo < kTwoPi)) {  // also for infinite limits
    lo = std::min(std::max(seed[0] - kPi, q_min_[0]), q_max_[0] - kTwoPi);
    hi = lo + kTwoPi;
  }
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return;
  const bool full_turn = hi - lo >= kTwoPi * (1 - 1e-12);
  double h = 0;
  for (const int n : {720, 7200}) {  // 0.5° or finer, and ten times finer only when nothing was found
    h = (hi - lo) / n;
    for (const double shift : {0.0, -kPi}) {
      if (shift != 0 && full_turn) break;
      for (int j = 0; j <= n; ++j) cost(lo + shift + h * j);  // both ends included
    }
    if (std::isfinite(best.cost)) break;
  }
  if (!std::isfinite(best.cost) || !(h > 0)) return;
  // Golden-section refinement in the two grid cells around the best point (each probe exact; the best
  // probe wins, so a kink or a limit inside the bracket cannot make it worse than the grid).
  constexpr double kGold = 0.6180339887498949;
  double a = best.a1 - h, b = best.a1 + h;
  double x1 = b - kGold * (b - a), x2 = a + kGold * (b - a);
  double f1 = cost(x1), f2 = cost(x2);
  for (int it = 0; it < 48; ++it) {
    if (f1 <= f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - kGold * (b - a);
      f1 = cost(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + kGold * (b - a);
      f2 = cost(x2);
    }
  }
}

void ChainIkSolverPos_Analytic::chooseFreeJoints(const Eigen::Isometry3d& tip, const double* seed_data, unsigned free,
                                                 Branches& branches, int& valid_count) const noexcept {
  static constexpr double kZero[6] = {0, 0, 0, 0, 0, 0};
  const double* ref = seed_data ? seed_data : kZero;
  const double scale = distanceScale(ref);
  if (free & kShoulderSingular) {
    Nearest best{kInf, {0, 0, 0, 0, 0, 0}, ref[0], 0};
    nearest(branches, ref, scale, ref[0], best);
    searchFreeA1(tip, ref, scale, best);
    double s[6];
    for (int i = 0; i < 6; ++i) s[i] = ref[i];
    s[0] = best.a1;
    valid_count = solveBranches(tip, s, branches);
  }
  for (Branch& b : branches) {
    if (!b.valid || !(b.free & kWristSingular)) continue;
    double q4, q6;
    if (splitWrist(b.q[3], b.q[5], wristSigma(b), ref[3], ref[5], scale, &q4, &q6)) {
      b.q[3] = wrapAngle(q4);
      b.q[5] = wrapAngle(q6);
    } else {
      b.free &= ~static_cast<unsigned>(kWristSingular);  // not chosen: no split is inside the limits
    }
  }
}

int ChainIkSolverPos_Analytic::readiness() const noexcept {
  if (nj_ != chain_.getNrOfJoints() || ns_ != chain_.getNrOfSegments()) return E_NOT_UP_TO_DATE;
  return extraction_.ok ? E_NOERROR : E_NOT_OPW_CHAIN;
}

detail::BranchLimits ChainIkSolverPos_Analytic::branchLimits() const noexcept {
  return {q_min_, q_max_, wraps_, q3_stretched_, v_max_, static_cast<int>(options_.metric)};
}

int ChainIkSolverPos_Analytic::CartToJntAll(const KDL::Frame& p_in, IkSolutionSet& out, const KDL::JntArray* seed) {
  const auto fail = [&](int code) {
    out = IkSolutionSet{};
    return (error = code);
  };
  if (const int e = readiness()) return fail(e);
  if (seed && seed->rows() != 6) return fail(E_SIZE_MISMATCH);
  const double* seed_data = seed ? seed->data.data() : nullptr;
  if (const int e = checkInputs(p_in, seed_data)) return fail(e);
  // On the stack, beside the kernel's scratch. As a member it sat at a random 4 KiB offset from the
  // stack (ASLR), and in about a third of the processes its loads aliased the kernel's stores (4K
  // aliasing): all solutions took 410 ns instead of 340 ns.
  Branches branches;
  const int valid_count = solveBranches(core::toEigen(p_in), seed_data, branches);
  return (error = allFromBranches(p_in, seed_data, branches, valid_count, out, SimdLevel::scalar));
}

int ChainIkSolverPos_Analytic::allFromBranches(const KDL::Frame& p_in, const double* seed_data, Branches& branches,
                                               int valid_count, IkSolutionSet& out, SimdLevel level) const noexcept {
  out.valid_count = valid_count;
  unsigned free = 0;
  for (const Branch& b : branches) free |= b.free;  // invalid branches have none
  if (free) chooseFreeJoints(core::toEigen(p_in), seed_data, free, branches, out.valid_count);
#if defined(KUKA_KDL_HAVE_AVX2_KERNEL)
  if (level == SimdLevel::avx2 || level == SimdLevel::avx512) {  // granted only on CPUs with AVX2
    detail::describeBranchesAvx2(branchLimits(), reinterpret_cast<const unsigned char*>(branches.data()),
                                 reinterpret_cast<unsigned char*>(out.solutions.data()));
  } else
#endif
  {
    (void)level;
    for (int i = 0; i < 8; ++i)
      describe(branches[static_cast<std::size_t>(i)], i, out.solutions[static_cast<std::size_t>(i)]);
  }
  out.in_limits_count = 0;
  unsigned singular = 0;
  for (const IkSolution& s : out.solutions) {
    out.in_limits_count += s.in_limits;
    singular |= s.singular;
  }
  if (out.valid_count == 0) return E_OUT_OF_REACH;
  if (out.in_limits_count == 0) return E_NO_SOLUTION_IN_LIMITS;
  return singular ? W_SINGULAR + static_cast<int>(singular) : E_NOERROR;
}

int ChainIkSolverPos_Analytic::CartToJntStatusTurn(const KDL::Frame& p_in, std::uint8_t status, std::uint8_t turn,
                                                   KDL::JntArray& q_out) {
  if (const int e = readiness()) return (error = e);
  if (q_out.rows() != 6) return (error = E_SIZE_MISMATCH);
  IkSolutionSet all;
  const int code = CartToJntAll(p_in, all);
  if (code < 0 && code != E_NO_SOLUTION_IN_LIMITS) return code;
  for (const IkSolution& s : all.solutions) {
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
  if (const int e = readiness()) return (error = e);
  if (q_init.rows() != 6 || q_out.rows() != 6) return (error = E_SIZE_MISMATCH);
  const double* seed = q_init.data.data();
  if (const int e = checkInputs(p_in, seed)) return (error = e);
  Branches branches;
  const int valid_count = solveBranches(core::toEigen(p_in), seed, branches);
  return (error = nearestFromBranches(p_in, seed, branches, valid_count, q_out.data.data(), SimdLevel::scalar));
}

int ChainIkSolverPos_Analytic::nearestFromBranches(const KDL::Frame& p_in, const double* seed, const Branches& branches,
                                                   int valid_count, double* q, SimdLevel level) const noexcept {
  if (valid_count == 0) return E_OUT_OF_REACH;
  Nearest best{kInf, {0, 0, 0, 0, 0, 0}, seed[0], 0};
  unsigned free = 0;
  for (const Branch& b : branches) free |= b.free;
  const double scale = distanceScale(seed);
#if defined(KUKA_KDL_HAVE_AVX2_KERNEL)
  // An aligned wrist's split and seeds of extreme size (scaled distances) stay scalar.
  if ((level == SimdLevel::avx2 || level == SimdLevel::avx512) && !(free & kWristSingular) && scale == 1.0) {
    const int k = detail::nearestBranchAvx2(branchLimits(), reinterpret_cast<const unsigned char*>(branches.data()),
                                            seed, best.q, &best.cost);
    if (k >= 0) best.singular = branches[static_cast<std::size_t>(k)].singular;
  } else
#endif
  {
    (void)level;
    nearest(branches, seed, scale, seed[0], best);
  }
  // A1 is free for all branches or none (the wrist centre on the A1 axis); invalid branches have no bits.
  if (free & kShoulderSingular) searchFreeA1(core::toEigen(p_in), seed, scale, best);
  if (!std::isfinite(best.cost)) return E_NO_SOLUTION_IN_LIMITS;
  for (unsigned i = 0; i < 6; ++i) q[i] = best.q[i];
  return best.singular ? W_SINGULAR + static_cast<int>(best.singular) : E_NOERROR;
}

}  // namespace kuka_kdl::ik
