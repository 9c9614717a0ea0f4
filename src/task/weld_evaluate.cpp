// The weld job's last stage: torques by RNE with the payload, the use of every axis, the violations and
// the margins along the path (weld_stages.hpp).
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <algorithm>
#include <cmath>

namespace kuka_kdl::task {

namespace {

using core::kDeg;

std::string fmt(double v, int decimals) { return core::fixed(v, decimals); }

std::vector<JointUsage> emptyUsage(const WeldAxes& a) {
  std::vector<JointUsage> joints(6);
  for (unsigned i = 0; i < 6; ++i) {
    JointUsage& u = joints[i];
    u.name = a.names[i];
    u.lower = a.lower[i];
    u.upper = a.upper[i];
    u.min_q = INFINITY;
    u.max_q = -INFINITY;
    u.velocity_limit = a.v_max[i];
    u.acceleration_limit = a.a_max[i];
    u.effort_limit = a.effort[i];
  }
  return joints;
}

void use(JointUsage& u, const WeldSample& s, unsigned i) {
  u.min_q = std::min(u.min_q, s.q(i));
  u.max_q = std::max(u.max_q, s.q(i));
  u.max_abs_qd = std::max(u.max_abs_qd, std::abs(s.qd(i)));
  u.max_abs_qdd = std::max(u.max_abs_qdd, std::abs(s.qdd(i)));
  u.max_abs_tau = std::max(u.max_abs_tau, std::abs(s.tau(i)));
}

// Singularity and reach margins where the TCP is commanded (at the points and along LIN moves), from the
// solver's OPW model: the wrist centre of the canonical flange, and the A2 axis at θ1.
class CartesianMargins {
 public:
  explicit CartesianMargins(const ik::OpwModel& m)
      : m_(m), base_inv_(core::toKdl(m.baseInverse())), tool_inv_(core::toKdl(m.toolInverse())),
        len3_(m.forearmLength()) {}

  void add(const KDL::JntArray& q, const KDL::Frame& tcp, PathEvaluation& e) const {
    const KDL::Frame flange = base_inv_ * tcp * tool_inv_;  // canonical flange
    const KDL::Vector wc = flange.p - flange.M.UnitX() * m_.g.c4;
    const double th1 = m_.sign[0] * q(0) + m_.offset[0];
    const KDL::Vector a2(m_.g.a1 * std::cos(th1) - m_.g.b * std::sin(th1),
                         m_.g.a1 * std::sin(th1) + m_.g.b * std::cos(th1), m_.g.c1);
    e.min_abs_a5_deg = std::min(e.min_abs_a5_deg, std::abs(q(4)) / kDeg);
    e.min_wrist_axis_distance = std::min(e.min_wrist_axis_distance, std::hypot(wc.x(), wc.y()));
    e.max_reach_ratio = std::max(e.max_reach_ratio, core::norm(wc - a2) / (m_.g.c2 + len3_));
  }

 private:
  const ik::OpwModel& m_;
  KDL::Frame base_inv_, tool_inv_;
  double len3_;
};

void limitViolations(const std::vector<JointUsage>& joints, std::vector<std::string>& out) {
  for (const JointUsage& u : joints) {
    if (u.min_q < u.lower - 1e-9 || u.max_q > u.upper + 1e-9)
      out.push_back("axis " + u.name + " leaves its range [" + fmt(u.lower / kDeg, 1) + ", " + fmt(u.upper / kDeg, 1) +
                    "] deg: reaches " + fmt(u.min_q / kDeg, 1) + " .. " + fmt(u.max_q / kDeg, 1));
    if (u.max_abs_qd > u.velocity_limit * (1 + 1e-6))
      out.push_back("axis " + u.name + " speed " + fmt(u.max_abs_qd / kDeg, 1) + " deg/s exceeds " +
                    fmt(u.velocity_limit / kDeg, 1));
    if (u.max_abs_qdd > u.acceleration_limit * (1 + 1e-3))
      out.push_back("axis " + u.name + " acceleration " + fmt(u.max_abs_qdd / kDeg, 1) + " deg/s^2 exceeds " +
                    fmt(u.acceleration_limit / kDeg, 1));
    if (u.effort_limit > 0 && u.max_abs_tau > u.effort_limit)
      out.push_back("axis " + u.name + " torque " + fmt(u.max_abs_tau, 1) + " N·m exceeds its effort limit " +
                    fmt(u.effort_limit, 1));
  }
}

}  // namespace

PathEvaluation evaluateWeldPath(WeldRobot& robot, std::vector<WeldSample>& samples,
                                const std::vector<WeldSegment>& segments, const std::vector<WeldPoint>& points) {
  KDL::ChainIdSolver_RNE rne(robot.loaded_chain, core::uprightGravity());
  const KDL::Wrenches none(robot.loaded_chain.getNrOfSegments(), KDL::Wrench::Zero());
  const CartesianMargins margins(robot.ik.model());
  PathEvaluation e;
  e.joints = emptyUsage(robot.axes);
  e.min_limit_margin_deg = INFINITY;
  e.min_abs_a5_deg = INFINITY;
  e.min_wrist_axis_distance = INFINITY;
  for (WeldSample& s : samples) {
    if (s.qd.rows() != 6) s.qd = KDL::JntArray(6);
    if (s.qdd.rows() != 6) s.qdd = KDL::JntArray(6);
    s.tau.resize(6);
    rne.CartToJnt(s.q, s.qd, s.qdd, none, s.tau);
    robot.fk.JntToCart(s.q, s.tcp);
    for (unsigned i = 0; i < 6; ++i) use(e.joints[i], s, i);
    e.min_limit_margin_deg = std::min(e.min_limit_margin_deg, robot.axes.limitMarginDeg(s.q));
    if (segments[s.segment].motion == Motion::lin) margins.add(s.q, s.tcp, e);
  }
  for (const WeldPoint& p : points) margins.add(p.q, p.target, e);
  limitViolations(e.joints, e.violations);
  for (const WeldSample& smp : samples)
    if (!smp.q.data.allFinite() || !smp.qd.data.allFinite() || !smp.qdd.data.allFinite() || !smp.tau.data.allFinite()) {
      e.violations.push_back("non-finite joint values or torques at t = " + fmt(smp.t, 3) + " s");
      break;
    }
  return e;
}

}  // namespace kuka_kdl::task
