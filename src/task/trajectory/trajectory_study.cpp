// The trajectory study (trajectory_study.hpp) as stages: the options checked, positions by IK along the
// path, accelerations and torques (RNE checked by Lagrange–Euler), and the simulated resolved-rate control.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/dynamics/payload.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/task/trajectory_study.hpp>

#include <Eigen/Dense>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <cmath>

namespace kuka_kdl::task {

namespace {

using Twist6 = Eigen::Matrix<double, 6, 1>;

// A number for a message: 6 significant digits ("1e+300", never 300 digits of %f).
std::string text(double v) {
  return core::general(v);
}

core::Result failure(core::Outcome outcome, const std::string& message, const std::string& where) {
  return core::Result::failure(outcome, message, where);
}

Eigen::Matrix<double, 6, 6> jacobian(KDL::ChainJntToJacSolver& solver, const KDL::JntArray& q) {
  KDL::Jacobian j(q.rows());
  solver.JntToJac(q, j);
  return j.data;
}

// q̇ = J⁻¹·(v, ω); the 6×6 solve by LU (exact away from singularities, large near them: that is the point).
KDL::JntArray jointVelocity(const Eigen::Matrix<double, 6, 6>& j, const Twist6& twist) {
  KDL::JntArray qd(6);
  qd.data = j.partialPivLu().solve(twist);
  return qd;
}

// The study's progress (StudyOptions::progress): each sample counted once in each of the three stages
// (IK along the path, torques, control); the callback told every kBlock of them and at the end.
class StudyProgress {
 public:
  static constexpr std::size_t kBlock = 256;  // samples: a few ms of any stage
  StudyProgress(const StudyOptions& o, std::size_t samples) : callback_(o.progress), total_(3 * samples) {}
  /// Sample \p k of stage \p stage (0, 1, 2) is next.
  void at(int stage, std::size_t k) const {
    if (callback_ && k % kBlock == 0 && k > 0) callback_(stage * total_ / 3 + k, total_);
  }
  void finish() const {
    if (callback_) callback_(total_, total_);
  }

 private:
  const std::function<void(std::size_t, std::size_t)>& callback_;
  std::size_t total_;
};

double sampleCount(const StudyOptions& o) {
  return std::ceil(core::norm(o.to - o.from) / o.speed / o.dt) + 1;
}

// The solvers of one study, built once.
struct StudySolvers {
  StudySolvers(const KinematicChain& kc, const StudyOptions& o)
      : ik(kc.chain, kc.lowerLimits(), kc.upperLimits(), kc.velocityLimits(), ikOptions()),
        jac(kc.chain),
        fk(kc.chain),
        loaded(dynamics::withPayload(kc.chain, KDL::RigidBodyInertia(o.payload, o.payload_cog))),
        rne(loaded, core::uprightGravity()),
        le(kc.chain, core::uprightGravity()) {
    if (o.payload > 0) le.setPayload(KDL::RigidBodyInertia(o.payload, o.payload_cog));
  }
  static ChainIkSolverPos_OPW::Options ikOptions() {
    ChainIkSolverPos_OPW::Options io;
    io.metric = ik::DistanceMetric::max_abs;  // hold the branch along the path
    return io;
  }
  ChainIkSolverPos_OPW ik;
  KDL::ChainJntToJacSolver jac;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::Chain loaded;
  KDL::ChainIdSolver_RNE rne;
  dynamics::LagrangeEuler le;
};

// Positions by IK along the path, one branch: the seed is the previous sample; velocities by J⁻¹.
core::Result samplePath(StudySolvers& s, const StudyOptions& o, const Twist6& twist, const StudyProgress& progress,
                        StudyResult& r) {
  const double length = core::norm(o.to - o.from);
  const KDL::Vector dir = (o.to - o.from) / length;
  const int n = static_cast<int>(sampleCount(o));
  KDL::JntArray seed(6);
  for (int k = 0; k < n; ++k) {
    progress.at(0, static_cast<std::size_t>(k));
    StudySample smp;
    smp.t = std::min(k * o.dt, length / o.speed);
    smp.desired = KDL::Frame(o.orientation, o.from + dir * (o.speed * smp.t));
    smp.q.resize(6);
    const std::string where = "sample " + std::to_string(k);
    const int code = s.ik.CartToJnt(seed, smp.desired, smp.q);
    if (code < 0)
      return failure(core::Outcome::no_solution, where + " (t = " + text(smp.t) + " s): " + s.ik.strError(code), where);
    if (k > 0)
      for (unsigned i = 0; i < 6; ++i)
        if (std::abs(smp.q(i) - seed(i)) > 0.5)
          return failure(core::Outcome::no_solution,
                         where + ": joint " + r.joint_names[i] + " jumps " + text(smp.q(i) - seed(i)) +
                             " rad: the path leaves the seed's branch (a singularity or a joint limit)",
                         where);
    seed = smp.q;
    const Eigen::Matrix<double, 6, 6> j = jacobian(s.jac, smp.q);
    smp.manipulability = std::sqrt(std::max(0.0, (j * j.transpose()).determinant()));
    smp.qd = jointVelocity(j, twist);
    r.samples.push_back(smp);
  }
  return core::Result::success();
}

// Accelerations by central differences of the velocities; torques by RNE, checked by Lagrange–Euler.
core::Result computeTorques(StudySolvers& s, const KinematicChain& kc, const StudyProgress& progress, StudyResult& r) {
  const KDL::Wrenches none(s.loaded.getNrOfSegments(), KDL::Wrench::Zero());
  r.max_abs_tau.assign(6, 0);
  r.max_abs_qd.assign(6, 0);
  r.velocity_limit.assign(6, 0);
  r.effort_limit.assign(6, 0);
  for (unsigned i = 0; i < 6; ++i) {
    r.velocity_limit[i] = kc.joints[i].limits.velocity;
    r.effort_limit[i] = kc.joints[i].limits.effort;
  }
  r.min_manipulability = 1e300;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    progress.at(1, k);
    StudySample& smp = r.samples[k];
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == r.samples.size() ? k : k + 1;
    smp.qdd.resize(6);
    smp.qdd.data = (r.samples[b].qd.data - r.samples[a].qd.data) / (r.samples[b].t - r.samples[a].t);
    smp.tau.resize(6);
    s.rne.CartToJnt(smp.q, smp.qd, smp.qdd, none, smp.tau);
    Eigen::VectorXd t;
    s.le.inverseDynamics(smp.q, smp.qd, smp.qdd, t);
    smp.tau_le.resize(6);
    smp.tau_le.data = t;
    r.max_rel_diff_le = std::max(r.max_rel_diff_le, (t - smp.tau.data).cwiseAbs().maxCoeff() /
                                                        std::max(1e-9, smp.tau.data.cwiseAbs().maxCoeff()));
    for (unsigned i = 0; i < 6; ++i) {
      if (!std::isfinite(smp.tau(i)) || !std::isfinite(smp.tau_le(i)) || !std::isfinite(smp.qdd(i))) {
        const std::string where = "sample " + std::to_string(k);
        core::Result bad = failure(core::Outcome::no_solution,
                                   where + " (t = " + text(smp.t) + " s): joint " + r.joint_names[i] +
                                       ": the torque is not finite (acceleration " + text(smp.qdd(i)) +
                                       " rad/s², torque " + text(smp.tau(i)) + " N·m)",
                                   where);
        r.samples.clear();  // smp is gone
        return bad;
      }
      r.max_abs_tau[i] = std::max(r.max_abs_tau[i], std::abs(smp.tau(i)));
      r.max_abs_qd[i] = std::max(r.max_abs_qd[i], std::abs(smp.qd(i)));
    }
    r.min_manipulability = std::min(r.min_manipulability, smp.manipulability);
  }
  return core::Result::success();
}

// Kinematic control (Eq. 21): q̇ = J⁻¹·(ẋ_d + K·(x_d − x)), integrated by Euler steps from a start
// initial_error off the path; position and orientation errors both fed back.
void simulateControl(StudySolvers& s, const StudyOptions& o, const Twist6& twist, const StudyProgress& progress,
                     StudyResult& r) {
  KDL::JntArray q = r.samples.front().q;
  {
    KDL::Frame f;
    s.fk.JntToCart(q, f);
    const KDL::Frame off(f.M, f.p + KDL::Vector(o.initial_error, 0, 0));
    KDL::JntArray qs(6);
    if (s.ik.CartToJnt(q, off, qs) >= 0) q = qs;
  }
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    progress.at(2, k);
    StudySample& smp = r.samples[k];
    KDL::Frame x;
    s.fk.JntToCart(q, x);
    smp.control_error = core::norm(smp.desired.p - x.p);
    const KDL::Twist e = KDL::diff(x, smp.desired);
    Twist6 u = twist;
    for (int i = 0; i < 6; ++i) u(i) += o.gain * e(i);
    const KDL::JntArray qd = jointVelocity(jacobian(s.jac, q), u);
    for (unsigned i = 0; i < 6; ++i) q(i) += qd(i) * o.dt;
  }
  r.final_control_error = r.samples.back().control_error;
}

}  // namespace

core::Result validateStudyOptions(const StudyOptions& o) {
  const double length = core::norm(o.to - o.from);
  if (!(length > 0) || !(o.speed > 0) || !(o.dt > 0) || !std::isfinite(length) || !std::isfinite(o.speed) ||
      !std::isfinite(o.dt))
    return failure(core::Outcome::invalid_input,
                   "the path needs distinct finite end points, a finite speed > 0 and a finite dt > 0", "options.path");
  if (!(o.payload >= 0) || !std::isfinite(o.payload) || !std::isfinite(o.gain) || !std::isfinite(o.initial_error) ||
      !std::isfinite(core::norm(o.payload_cog)))
    return failure(
        core::Outcome::invalid_input,
        "the payload needs a finite mass >= 0 and a finite centre of mass, the gain and initial error finite",
        "options.payload");
  const double samples = sampleCount(o);
  if (samples < 3)
    return failure(core::Outcome::invalid_input,
                   "the path would have " + text(samples) + " samples (at least 3): adjust speed or dt", "options.dt");
  if (samples > static_cast<double>(o.max_samples)) {
    // Measured (kuka-kdl trajectory kr6 --dt 0.00002: 298,000 samples, 690 MB, 12.5 s): ~2.3 KB and
    // ~42 µs a sample, the CSV and the page of the CLI included.
    return failure(core::Outcome::invalid_input,
                   "the path would have " + core::general(samples, 3) + " samples (" +
                       core::general(core::norm(o.to - o.from), 3) + " m at " + text(o.speed) + " m/s every " +
                       text(o.dt) + " s): about " + core::general(samples * 2.3e3 / 1e9, 2) + " GB and " +
                       core::general(samples * 42e-6, 2) + " s; the cap is " + std::to_string(o.max_samples) +
                       " samples: raise dt or the speed, or raise max_samples (kuka-kdl trajectory --max-samples N)",
                   "options.max_samples");
  }
  return core::Result::success();
}

StudyResult runTrajectoryStudy(const KinematicChain& kc, const StudyOptions& o) {
  StudyResult r;
  if (kc.dof() != 6) {
    r.result =
        failure(core::Outcome::invalid_input, "the chain has " + std::to_string(kc.dof()) + " joints, not 6", "chain");
    return r;
  }
  StudySolvers s(kc, o);
  if (!s.ik.extraction().ok) {
    r.result = failure(core::Outcome::invalid_input, "not OPW-class: " + s.ik.extraction().message, "chain");
    return r;
  }
  if ((r.result = validateStudyOptions(o)), !r.result) return r;
  r.joint_names = kc.jointNames();
  const KDL::Vector dir = (o.to - o.from) / core::norm(o.to - o.from);
  const Twist6 twist = (Twist6() << dir.x() * o.speed, dir.y() * o.speed, dir.z() * o.speed, 0, 0, 0).finished();
  const StudyProgress progress(o, static_cast<std::size_t>(sampleCount(o)));
  if ((r.result = samplePath(s, o, twist, progress, r)) && (r.result = computeTorques(s, kc, progress, r)))
    simulateControl(s, o, twist, progress, r);
  progress.finish();
  return r;
}

}  // namespace kuka_kdl::task
