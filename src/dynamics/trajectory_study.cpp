#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/dynamics/trajectory_study.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/core/norm.hpp>

#include <Eigen/Dense>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <cmath>
#include <sstream>

namespace kuka_kdl::dynamics {

namespace {

// A number for a message: 6 significant digits ("1e+300", never 300 digits of %f).
std::string text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

Eigen::Matrix<double, 6, 6> jacobian(KDL::ChainJntToJacSolver& solver, const KDL::JntArray& q) {
  KDL::Jacobian j(q.rows());
  solver.JntToJac(q, j);
  return j.data;
}

// q̇ = J⁻¹·(v, ω); the 6×6 solve by LU (exact away from singularities, large near them: that is the point).
KDL::JntArray jointVelocity(const Eigen::Matrix<double, 6, 6>& j, const Eigen::Matrix<double, 6, 1>& twist) {
  KDL::JntArray qd(6);
  qd.data = j.partialPivLu().solve(twist);
  return qd;
}

}  // namespace

StudyResult runTrajectoryStudy(const KinematicChain& kc, const StudyOptions& o) {
  StudyResult r;
  if (kc.dof() != 6) {
    r.message = "the chain has " + std::to_string(kc.dof()) + " joints, not 6";
    return r;
  }
  ChainIkSolverPos_OPW::Options io;
  io.metric = ik::DistanceMetric::max_abs;  // hold the branch along the path
  ChainIkSolverPos_OPW ik(kc.chain, kc.lowerLimits(), kc.upperLimits(), kc.velocityLimits(), io);
  if (!ik.extraction().ok) {
    r.message = "not OPW-class: " + ik.extraction().message;
    return r;
  }
  const KDL::Vector path = o.to - o.from;
  const double length = core::norm(path);
  if (!(length > 0) || !(o.speed > 0) || !(o.dt > 0) || !std::isfinite(length) || !std::isfinite(o.speed) ||
      !std::isfinite(o.dt)) {
    r.message = "the path needs distinct finite end points, a finite speed > 0 and a finite dt > 0";
    return r;
  }
  if (!(o.payload >= 0) || !std::isfinite(o.payload) || !std::isfinite(o.gain) || !std::isfinite(o.initial_error) ||
      !std::isfinite(core::norm(o.payload_cog))) {
    r.message = "the payload needs a finite mass >= 0 and a finite centre of mass, the gain and initial error finite";
    return r;
  }
  const double samples = std::ceil(length / o.speed / o.dt) + 1;
  if (samples < 3 || samples > 1e7) {
    r.message = "the path would have " + text(samples) + " samples (3 to 10,000,000 allowed): adjust speed or dt";
    return r;
  }
  const KDL::Vector dir = path / length;
  const int n = static_cast<int>(samples);
  const Eigen::Matrix<double, 6, 1> twist =
      (Eigen::Matrix<double, 6, 1>() << dir.x() * o.speed, dir.y() * o.speed, dir.z() * o.speed, 0, 0, 0).finished();
  KDL::ChainJntToJacSolver jac(kc.chain);
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  KDL::Chain loaded = kc.chain;
  const KDL::RigidBodyInertia payload(o.payload, o.payload_cog);
  if (o.payload > 0)
    loaded.addSegment(KDL::Segment("payload", KDL::Joint(KDL::Joint::None), KDL::Frame::Identity(), payload));
  KDL::ChainIdSolver_RNE rne(loaded, KDL::Vector(0, 0, -9.81));
  LagrangeEuler le(kc.chain, KDL::Vector(0, 0, -9.81));
  if (o.payload > 0) le.setPayload(payload);
  r.joint_names = kc.jointNames();

  // Positions by IK along the path, one branch: the seed is the previous sample.
  KDL::JntArray seed(6);
  for (int k = 0; k < n; ++k) {
    StudySample s;
    s.t = std::min(k * o.dt, length / o.speed);
    s.desired = KDL::Frame(o.orientation, o.from + dir * (o.speed * s.t));
    s.q.resize(6);
    const int code = ik.CartToJnt(seed, s.desired, s.q);
    if (code < 0) {
      r.message = "sample " + std::to_string(k) + " (t = " + text(s.t) + " s): " + ik.strError(code);
      return r;
    }
    if (k > 0)
      for (unsigned i = 0; i < 6; ++i)
        if (std::abs(s.q(i) - seed(i)) > 0.5) {
          r.message = "sample " + std::to_string(k) + ": joint " + r.joint_names[i] + " jumps " +
                      text(s.q(i) - seed(i)) +
                      " rad: the path leaves the seed's branch (a singularity or a joint limit)";
          return r;
        }
    seed = s.q;
    const Eigen::Matrix<double, 6, 6> j = jacobian(jac, s.q);
    s.manipulability = std::sqrt(std::max(0.0, (j * j.transpose()).determinant()));
    s.qd = jointVelocity(j, twist);
    r.samples.push_back(s);
  }
  // Accelerations by central differences of the velocities; torques by RNE, checked by Lagrange–Euler.
  KDL::Wrenches none(loaded.getNrOfSegments(), KDL::Wrench::Zero());
  r.max_abs_tau.assign(6, 0);
  r.max_abs_qd.assign(6, 0);
  r.velocity_limit.assign(6, 0);
  for (unsigned i = 0; i < 6; ++i) r.velocity_limit[i] = kc.joints[i].limits.velocity;
  r.min_manipulability = 1e300;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    StudySample& s = r.samples[k];
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == r.samples.size() ? k : k + 1;
    s.qdd.resize(6);
    s.qdd.data = (r.samples[b].qd.data - r.samples[a].qd.data) / (r.samples[b].t - r.samples[a].t);
    s.tau.resize(6);
    rne.CartToJnt(s.q, s.qd, s.qdd, none, s.tau);
    Eigen::VectorXd t;
    le.inverseDynamics(s.q, s.qd, s.qdd, t);
    s.tau_le.resize(6);
    s.tau_le.data = t;
    r.max_rel_diff_le = std::max(
        r.max_rel_diff_le, (t - s.tau.data).cwiseAbs().maxCoeff() / std::max(1e-9, s.tau.data.cwiseAbs().maxCoeff()));
    for (unsigned i = 0; i < 6; ++i) {
      if (!std::isfinite(s.tau(i)) || !std::isfinite(s.tau_le(i)) || !std::isfinite(s.qdd(i))) {
        r.message = "sample " + std::to_string(k) + " (t = " + text(s.t) + " s): joint " + r.joint_names[i] +
                    ": the torque is not finite (acceleration " + text(s.qdd(i)) + " rad/s², torque " + text(s.tau(i)) +
                    " N·m)";
        r.samples.clear();
        return r;
      }
      r.max_abs_tau[i] = std::max(r.max_abs_tau[i], std::abs(s.tau(i)));
      r.max_abs_qd[i] = std::max(r.max_abs_qd[i], std::abs(s.qd(i)));
    }
    r.min_manipulability = std::min(r.min_manipulability, s.manipulability);
  }
  // Kinematic control (Eq. 21): q̇ = J⁻¹·(ẋ_d + K·(x_d − x)), integrated by Euler steps from a start
  // initial_error off the path; position and orientation errors both fed back.
  KDL::JntArray q = r.samples.front().q;
  {
    KDL::Frame f;
    fk.JntToCart(q, f);
    const KDL::Frame off(f.M, f.p + KDL::Vector(o.initial_error, 0, 0));
    KDL::JntArray qs(6);
    if (ik.CartToJnt(q, off, qs) >= 0) q = qs;
  }
  for (StudySample& s : r.samples) {
    KDL::Frame x;
    fk.JntToCart(q, x);
    s.control_error = core::norm(s.desired.p - x.p);
    const KDL::Twist e = KDL::diff(x, s.desired);
    Eigen::Matrix<double, 6, 1> u = twist;
    for (int i = 0; i < 6; ++i) u(i) += o.gain * e(i);
    const KDL::JntArray qd = jointVelocity(jacobian(jac, q), u);
    for (unsigned i = 0; i < 6; ++i) q(i) += qd(i) * o.dt;
  }
  r.final_control_error = r.samples.back().control_error;
  r.ok = true;
  return r;
}

}  // namespace kuka_kdl::dynamics
