// Sampled checks on the chain, each comparing two computations that share no code: KDL's FK with
// urdfdom's pose algebra, the chain with its analytic (OPW) model and IK, KDL's RNE with the
// Lagrange-Euler trace model. Seeded: the same model and options give the same report.
#include "checks.hpp"
#include "../core/parallel_for.hpp"

#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/ik/opw_model.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/norm.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <system_error>
#include <unordered_map>

namespace kuka_kdl::validation::detail {

namespace {

constexpr double kFkTolerance = 1e-9;        // m and rad: fidelity, IK residual
constexpr double kRoundTripJointTol = 1e-6;  // rad or m: the generating q among the IK branches
constexpr double kDynamicsTolerance = 1e-8;  // relative
constexpr double kTorqueFloor = 1e-6;        // N·m: the denominator for (nearly) unloaded states
constexpr unsigned kMaxDynamicsDof = 24;     // longer chains skip the RNE vs Lagrange-Euler comparison
// States between two progress calls: well under 50 ms each (fidelity: ~2 µs a state; dynamics: ~20 µs a
// state of 6 joints, ~2 ms of 24).
constexpr int kFidelityBlock = 1024;
constexpr int kDynamicsBlock = 16;

// Uniform random joint states inside the URDF limits (joints without limits: ±π, or ±1 m).
class Sampler {
 public:
  Sampler(const model::KinematicChain& kc, std::uint64_t seed) : rng_(seed) {
    for (const model::JointInfo& j : kc.joints) {
      const bool prismatic = j.type == model::JointType::prismatic;
      const double span = prismatic ? 1.0 : core::kPi;
      const double cap = prismatic ? 100.0 : 4 * core::kPi;  // absurd limits (1e300) would overflow the span
      const model::JointLimits& l = j.limits;
      const bool limited =
          l.has_position_limits && std::isfinite(l.lower) && std::isfinite(l.upper) && l.lower < l.upper;
      double lo = limited ? std::max(l.lower, -cap) : -span, hi = limited ? std::min(l.upper, cap) : span;
      if (!(lo < hi)) {  // limits entirely beyond the cap: a window at the lower limit
        lo = l.lower;
        hi = l.lower + std::min(l.upper - l.lower, 2 * cap);
      }
      lo_.push_back(lo);
      hi_.push_back(hi);
      vel_.push_back(std::isfinite(l.velocity) && l.velocity > 0 ? std::min(l.velocity, span) : span);
    }
  }
  void position(KDL::JntArray& q) {
    for (unsigned i = 0; i < q.rows(); ++i) q(i) = lo_[i] + (hi_[i] - lo_[i]) * unit_(rng_);
  }
  void velocity(KDL::JntArray& qd) {
    for (unsigned i = 0; i < qd.rows(); ++i) qd(i) = vel_[i] * (2 * unit_(rng_) - 1);
  }
  void acceleration(KDL::JntArray& qdd) {
    for (unsigned i = 0; i < qdd.rows(); ++i) qdd(i) = 4 * vel_[i] * (2 * unit_(rng_) - 1);
  }

 private:
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::vector<double> lo_, hi_, vel_;
};

std::string qText(const KDL::JntArray& q) {
  std::string s;
  for (unsigned i = 0; i < q.rows(); ++i) s += (i ? ", " : "") + core::general(q(i));
  return "q = (" + s + ")";
}

// ---- urdfdom's pose algebra, independent of KDL and of the loader's conversions ----
struct UPose {
  urdf::Rotation r;  // identity by default
  urdf::Vector3 p;
};

UPose compose(const UPose& a, const UPose& b) {
  const urdf::Vector3 rp = a.r * b.p;
  return {a.r * b.r, urdf::Vector3(a.p.x + rp.x, a.p.y + rp.y, a.p.z + rp.z)};
}

UPose inverse(const UPose& a) {
  const urdf::Rotation ri = a.r.GetInverse();
  const urdf::Vector3 p = ri * a.p;
  return {ri, urdf::Vector3(-p.x, -p.y, -p.z)};
}

// The child link's frame in the parent link's frame for joint value q.
UPose jointPose(const urdf::Joint& j, double q) {
  UPose motion;
  const urdf::Vector3& ax = j.axis;
  const double n = std::hypot(ax.x, ax.y, ax.z);  // no overflow for an axis of length 1e155 or more
  if (n > 0 && (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS)) {
    const double s = std::sin(q / 2) / n;
    motion.r = urdf::Rotation(ax.x * s, ax.y * s, ax.z * s, std::cos(q / 2));
  } else if (n > 0 && j.type == urdf::Joint::PRISMATIC) {
    motion.p = urdf::Vector3(ax.x / n * q, ax.y / n * q, ax.z / n * q);
  }
  const urdf::Pose& o = j.parent_to_joint_origin_transform;
  return compose(UPose{o.rotation, o.position}, motion);
}

// The joints from the root down to \p link.
std::vector<const urdf::Joint*> pathFromRoot(const urdf::ModelInterface& urdf, const std::string& link) {
  std::vector<const urdf::Joint*> path;
  urdf::LinkConstSharedPtr l = urdf.getLink(link);
  for (std::size_t guard = 0; l && l->parent_joint && guard <= model::RobotModel::kMaxTreeDepth; ++guard) {
    path.push_back(l->parent_joint.get());
    l = urdf.getLink(l->parent_joint->parent_link_name);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

double wrappedDistance(const std::array<double, 6>& a, const KDL::JntArray& q) {
  double d = 0;
  for (unsigned i = 0; i < 6; ++i) d = std::max(d, std::abs(std::remainder(a[i] - q(i), core::kTwoPi)));
  return d;
}

double poseError(const KDL::Frame& a, const KDL::Frame& b) {
  return std::max(core::norm(a.p - b.p), core::norm(a.M.UnitX() - b.M.UnitX()) + core::norm(a.M.UnitY() - b.M.UnitY()));
}

// The round trips' findings over a range of trips.
struct RoundTrips {
  long missed = 0;
  double residual = 0;       // NaN once any residual is NaN (in any order: NaN sticks)
  long first_miss = -1;      // the index of the first trip that did not find its q
  std::string first_miss_q;  // and its q
};

// One block of drawn trips (q as seeds, FK targets, every IK branch).
struct TripBlock {
  std::vector<double> q;
  std::vector<KDL::Frame> targets;
  std::vector<ik::IkSolutionSet> sets;
};

// Checks trips [begin, end) of \p block (trip index offset + k): the generating q among the in-limit
// branches, and KDL's FK of every branch at the target.
void checkTrips(const KDL::Chain& chain, const TripBlock& block, std::size_t begin, std::size_t end, long offset,
                RoundTrips& r) {
  const KDL::Chain own = chain;  // KDL's Joint::pose caches its last value: no chain shared between threads
  KDL::ChainFkSolverPos_recursive fk(own);
  KDL::JntArray q(6), qs(6);
  for (std::size_t k = begin; k < end; ++k) {
    for (unsigned i = 0; i < 6; ++i) q(i) = block.q[6 * k + i];
    bool found = false;
    for (const ik::IkSolution& s : block.sets[k].solutions) {
      if (!s.valid) continue;
      for (unsigned i = 0; i < 6; ++i) qs(i) = s.q[i];
      KDL::Frame f;
      fk.JntToCart(qs, f);
      const double e = poseError(f, block.targets[k]);
      r.residual = std::isnan(e) ? e : std::max(r.residual, e);
      found = found || (s.in_limits && wrappedDistance(s.q, q) < kRoundTripJointTol);
    }
    if (!found && r.missed++ == 0) r.first_miss = offset + static_cast<long>(k), r.first_miss_q = qText(q);
  }
}

// \p later's findings after \p r's (later trips).
void merge(RoundTrips& r, const RoundTrips& later) {
  if (r.missed == 0 && later.missed > 0) r.first_miss = later.first_miss, r.first_miss_q = later.first_miss_q;
  r.missed += later.missed;
  r.residual = std::isnan(r.residual) || std::isnan(later.residual) ? std::numeric_limits<double>::quiet_NaN()
                                                                    : std::max(r.residual, later.residual);
}

// \p n round trips: random q in limits -> FK -> every IK branch (seeded with q), in blocks: the IK through
// ik::solveAllBatch on all cores, the checks split among the cores; the findings are those of one loop.
// Progress: within a block as the batch reports its IK, each block counted after its checks.
RoundTrips roundTrips(const model::KinematicChain& kc, std::uint64_t seed, long n, Progress& progress) {
  constexpr long kBlock = 8192;
  const ChainIkSolverPos_OPW solver(kc.chain, kc.lowerLimits(), kc.upperLimits());
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  Sampler sampler(kc, seed);
  const std::size_t size = static_cast<std::size_t>(std::min(n, kBlock));
  TripBlock block{std::vector<double>(6 * size), std::vector<KDL::Frame>(size), std::vector<ik::IkSolutionSet>(size)};
  std::vector<int> codes(size);
  ik::BatchOptions options;
  options.threads = 0;
  if (progress.callback()) options.progress = [&progress](std::size_t done, std::size_t) { progress.within(done); };
  constexpr std::size_t kParts = 8;  // the checks' share of a block per task (each copies the chain)
  KDL::JntArray q(6);
  RoundTrips r;
  for (long b = 0; b < n; b += kBlock) {
    const std::size_t m = static_cast<std::size_t>(std::min(kBlock, n - b));
    for (std::size_t k = 0; k < m; ++k) {
      sampler.position(q);
      std::copy(q.data.data(), q.data.data() + 6, block.q.data() + 6 * k);
      fk.JntToCart(q, block.targets[k]);
    }
    ik::solveAllBatch(solver, block.targets.data(), m, block.sets.data(), codes.data(), {block.q.data(), m}, options);
    std::vector<RoundTrips> found(kParts);  // fixed parts, merged in order: the findings of one loop
    core::detail::parallelFor(kParts, 0, 1, [&](std::size_t p, std::size_t, unsigned) {
      checkTrips(kc.chain, block, m * p / kParts, m * (p + 1) / kParts, b, found[p]);
    });
    for (const RoundTrips& f : found) merge(r, f);
    progress.advance(m);
  }
  return r;
}

}  // namespace

std::size_t sampledItems(const Options& options, bool fidelity) {
  const std::size_t states = options.states > 0 ? static_cast<std::size_t>(options.states) : 0;
  return (fidelity ? states : 0) + 10 * states + states;
}

void checkFidelity(const urdf::ModelInterface& urdf, const model::KinematicChain& kc, const Options& options,
                   Report& report, Progress& progress) {
  const auto base_path = pathFromRoot(urdf, kc.base), tip_path = pathFromRoot(urdf, kc.tip);
  std::unordered_map<std::string, unsigned> index;  // chain joint name -> q index
  for (unsigned i = 0; i < kc.joints.size(); ++i) index.emplace(kc.joints[i].name, i);
  const auto poseOf = [&index](const std::vector<const urdf::Joint*>& path, const KDL::JntArray& q) {
    UPose p;
    for (const urdf::Joint* j : path) {
      const auto it = index.find(j->name);
      p = compose(p, jointPose(*j, it == index.end() ? 0.0 : q(it->second)));
    }
    return p;
  };
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  Sampler sampler(kc, options.seed);
  KDL::JntArray q(kc.dof());
  double max_p = 0, max_r = 0;
  KDL::JntArray worst = q;
  const int n = std::max(1, options.states);
  for (int s = 0; s < n; ++s) {
    if (s > 0 && s % kFidelityBlock == 0) progress.advance(kFidelityBlock);
    sampler.position(q);
    KDL::Frame f;
    fk.JntToCart(q, f);
    const UPose u = compose(inverse(poseOf(base_path, q)), poseOf(tip_path, q));
    const double ep = std::hypot(f.p.x() - u.p.x, f.p.y() - u.p.y, f.p.z() - u.p.z);  // scaled: no overflow
    double er = 0;
    const KDL::Vector cols[3] = {f.M.UnitX(), f.M.UnitY(), f.M.UnitZ()};
    const urdf::Vector3 units[3] = {urdf::Vector3(1, 0, 0), urdf::Vector3(0, 1, 0), urdf::Vector3(0, 0, 1)};
    for (int k = 0; k < 3; ++k) {
      const urdf::Vector3 c = u.r * units[k];
      er = std::max(er, std::hypot(cols[k].x() - c.x, cols[k].y() - c.y, cols[k].z() - c.z));
    }
    if (std::isnan(ep) || std::isnan(er)) {
      max_p = max_r = std::numeric_limits<double>::quiet_NaN();
      worst = q;
      break;
    }
    if (std::max(ep, er) > std::max(max_p, max_r)) worst = q;
    max_p = std::max(max_p, ep);
    max_r = std::max(max_r, er);
  }
  progress.advance(static_cast<std::size_t>((n - 1) % kFidelityBlock + 1));  // a break's rest: finish()
  report.metrics["fidelity.configurations"] = n;
  report.metrics["fidelity.fk_max_position_error"] = max_p;
  report.metrics["fidelity.fk_max_rotation_error"] = max_r;
  const std::string figures = std::to_string(n) + " random configurations: largest difference " + core::general(max_p) +
                              " m, " + core::general(max_r) + " rad";
  if (max_p <= kFkTolerance && max_r <= kFkTolerance)
    report.add("fidelity.fk", "", "KDL chain FK equals the URDF's pose composition on " + figures);
  else
    report.add(
        "fidelity.fk_mismatch", "",
        "KDL chain FK differs from the URDF's pose composition on " + figures + " (worst at " + qText(worst) + ")");
}

void checkAnalyticIk(const model::KinematicChain& kc, const Options& options, Report& report, Progress& progress) {
  const ik::OpwExtraction ex = ik::extractOpwModel(kc.chain);
  if (!ex.ok) {
    report.add("ik.not_opw", "",
               "chain is not OPW-class (property '" + ex.property + "'): " + ex.message + "; no analytic IK");
    return;
  }
  const ik::OpwGeometry& g = ex.model.g;
  for (const auto& [name, v] : {std::pair<const char*, double>{"a1", g.a1},
                                {"a2", g.a2},
                                {"b", g.b},
                                {"c1", g.c1},
                                {"c2", g.c2},
                                {"c3", g.c3},
                                {"c4", g.c4}})
    report.metrics[std::string("ik.") + name] = v;
  report.metrics["ik.fk_residual"] = ex.fk_residual;
  std::string signs, offsets;
  for (int i = 0; i < 6; ++i) {
    signs += (i ? " " : "") + core::general(ex.model.sign[static_cast<std::size_t>(i)]);
    offsets += (i ? " " : "") + core::general(ex.model.offset[static_cast<std::size_t>(i)]);
  }
  report.add("ik.opw", "",
             "OPW-class: a1 " + core::general(g.a1) + ", a2 " + core::general(g.a2) + ", b " + core::general(g.b) +
                 ", c1 " + core::general(g.c1) + ", c2 " + core::general(g.c2) + ", c3 " + core::general(g.c3) +
                 ", c4 " + core::general(g.c4) + " m; signs " + signs + "; offsets " + offsets +
                 " rad; FK residual of the analytic model " + core::general(ex.fk_residual));
  if (options.states <= 0) return;

  const long n = 10L * options.states;
  const RoundTrips trips = roundTrips(kc, options.seed + 1, n, progress);
  const long missed = trips.missed;
  const double residual = trips.residual;
  const std::string& first_miss = trips.first_miss_q;
  report.metrics["ik.round_trips"] = static_cast<double>(n);
  report.metrics["ik.round_trip_misses"] = static_cast<double>(missed);
  report.metrics["ik.round_trip_max_residual"] = residual;
  const std::string summary = std::to_string(n) + " round trips (random q in limits -> FK -> all IK branches): ";
  if (missed == 0 && residual <= kFkTolerance)
    report.add("ik.round_trip", "",
               summary + "the generating q found every time, largest residual " + core::general(residual));
  else
    report.add("ik.round_trip_failed", "",
               summary + std::to_string(missed) + " did not find the generating q" +
                   (missed ? " (first: " + first_miss + ")" : std::string()) + ", largest residual " +
                   core::general(residual));
}

void checkDynamics(const model::KinematicChain& kc, const Options& options, Report& report, Progress& progress) {
  if (options.states <= 0) return;
  if (kc.dof() > kMaxDynamicsDof) {  // the trace model's h_ikm is O(n⁴) per state
    report.add("structure.checks_skipped", "",
               "the chain has " + std::to_string(kc.dof()) + " joints: the dynamics comparison stops at " +
                   std::to_string(kMaxDynamicsDof) + " (the Lagrange-Euler model is O(n^4) per state)");
    return;
  }
  const KDL::Vector gravity = core::uprightGravity();
  const dynamics::LagrangeEuler le(kc.chain, gravity);
  KDL::ChainIdSolver_RNE rne(kc.chain, gravity);
  const unsigned n = kc.dof();
  KDL::JntArray q(n), qd(n), qdd(n), tau(n);
  const KDL::Wrenches f_ext(kc.chain.getNrOfSegments(), KDL::Wrench::Zero());
  Eigen::VectorXd tau_le;
  Sampler sampler(kc, options.seed + 2);
  double worst = 0;
  KDL::JntArray worst_q = q;
  for (int s = 0; s < options.states; ++s) {
    if (s > 0 && s % kDynamicsBlock == 0) progress.advance(kDynamicsBlock);
    sampler.position(q);
    sampler.velocity(qd);
    sampler.acceleration(qdd);
    if (rne.CartToJnt(q, qd, qdd, f_ext, tau) < 0 || le.inverseDynamics(q, qd, qdd, tau_le) != 0) {
      worst = std::numeric_limits<double>::infinity();
      worst_q = q;
      break;
    }
    double diff = 0, scale = kTorqueFloor;
    for (unsigned i = 0; i < n; ++i) {
      diff = std::max(diff, std::abs(tau(i) - tau_le(i)));
      scale = std::max(scale, std::abs(tau(i)));
    }
    const double rel = diff / scale;
    if (!(rel <= worst)) {
      worst = rel;
      worst_q = q;
    }
  }
  progress.advance(static_cast<std::size_t>((options.states - 1) % kDynamicsBlock + 1));
  report.metrics["dynamics.states"] = options.states;
  report.metrics["dynamics.max_rel_diff"] = worst;
  const std::string summary = std::to_string(options.states) +
                              " random states (q in limits, |qd| within the velocity limits): largest relative "
                              "difference of the joint torques " +
                              core::general(worst);
  if (worst <= kDynamicsTolerance)
    report.add("dynamics.rne_vs_lagrange", "", "KDL RNE vs Lagrange-Euler on " + summary);
  else
    report.add("dynamics.mismatch", "",
               "KDL RNE vs Lagrange-Euler on " + summary + " (worst at " + qText(worst_q) + ")");
}

}  // namespace kuka_kdl::validation::detail
