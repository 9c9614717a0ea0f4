// The weld job's last stage: torques by RNE with the payload, the use of every axis, the violations and
// the margins along the path (weld_stages.hpp).
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include "wrist_geometry.hpp"

#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <algorithm>
#include <cmath>

namespace kuka_kdl::task {

namespace {

using core::kDeg;

std::string fmt(double v, int decimals) {
  return core::fixed(v, decimals);
}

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
  explicit CartesianMargins(const ik::OpwModel& m) : m_(m), geometry_(m) {}

  void add(const KDL::JntArray& q, const KDL::Frame& tcp, PathEvaluation& e) const {
    add(q, geometry_.wristCentre(tcp), e);
  }
  // The same with the wrist centre \p wc of the canonical flange given.
  void add(const KDL::JntArray& q, const KDL::Vector& wc, PathEvaluation& e) const {
    e.min_abs_a5_deg = std::min(e.min_abs_a5_deg, std::abs(q(4)) / kDeg);
    e.min_wrist_axis_distance = std::min(e.min_wrist_axis_distance, detail::WristGeometry::axisDistance(wc));
    e.max_reach_ratio = std::max(e.max_reach_ratio, geometry_.reachRatio(wc, q(0)));
  }
  // The wrist centre of the canonical flange by the closed form (opw_model.hpp), without the TCP frame:
  // equal to the one from KDL's FK to rounding (and the model's measurement).
  KDL::Vector wristCentre(const KDL::JntArray& q) const {
    double c[3], s[3];
    for (unsigned i = 0; i < 3; ++i) {
      const double t = m_.sign[i] * q.data[i] + m_.offset[i];
      c[i] = std::cos(t);
      s[i] = std::sin(t);
    }
    const ik::OpwGeometry& g = m_.g;
    const double c23 = c[1] * c[2] - s[1] * s[2], s23 = s[1] * c[2] + c[1] * s[2];
    const double rx = g.a1 + g.c2 * c[1] + (g.c3 * c23 - g.a2 * s23);
    const double rz = g.c1 - g.c2 * s[1] - (g.c3 * s23 + g.a2 * c23);
    return {c[0] * rx - s[0] * g.b, s[0] * rx + c[0] * g.b, rz};
  }

 private:
  const ik::OpwModel& m_;
  detail::WristGeometry geometry_;
};

// "a exceeds b" with both written so that they differ (a value a hair over its limit is not "190.2 exceeds 190.2").
std::string overLimit(double value, double limit, const char* unit) {
  const int d = core::distinctDecimals(value, limit);
  return core::fixedNoNegativeZero(value, d) + " " + unit + " exceeds " + core::fixedNoNegativeZero(limit, d) + " by " +
         core::general(100 * (value - limit) / limit, 3) + " %";
}

void limitViolations(const std::vector<JointUsage>& joints, std::vector<std::string>& out) {
  for (const JointUsage& u : joints) {
    if (u.min_q < u.lower - 1e-9 || u.max_q > u.upper + 1e-9) {
      // The value, the limit it passes and by how much, in degrees with enough decimals to differ.
      const bool below = u.min_q < u.lower - 1e-9;
      const double q = (below ? u.min_q : u.max_q) / kDeg, limit = (below ? u.lower : u.upper) / kDeg;
      const int d = core::distinctDecimals(q, limit);
      out.push_back("axis " + u.name + " leaves its range [" + core::fixedNoNegativeZero(u.lower / kDeg, d) + ", " +
                    core::fixedNoNegativeZero(u.upper / kDeg, d) + "] deg: reaches " + core::fixedNoNegativeZero(q, d) +
                    ", " + core::general(std::abs(q - limit), 3) + " deg " + (below ? "below" : "above") + " its " +
                    (below ? "lower" : "upper") + " limit");
    }
    if (u.max_abs_qd > u.velocity_limit * (1 + 1e-6))
      out.push_back("axis " + u.name + " speed " + overLimit(u.max_abs_qd / kDeg, u.velocity_limit / kDeg, "deg/s"));
    if (u.max_abs_qdd > u.acceleration_limit * (1 + 1e-3))
      out.push_back("axis " + u.name + " acceleration " +
                    overLimit(u.max_abs_qdd / kDeg, u.acceleration_limit / kDeg, "deg/s^2"));
    if (u.effort_limit > 0 && u.max_abs_tau > u.effort_limit)
      out.push_back("axis " + u.name + " torque " + overLimit(u.max_abs_tau, u.effort_limit, "N·m") +
                    " (its effort limit)");
  }
}

// screenWeldPath's slacks: a torque nearer its effort limit than this fraction of it, or a wrist margin
// nearer its limit than this (m, or of the reach ratio), is left to evaluateWeldPath. Far above the
// differences of the fast numbers from KDL's (1e-12 relative for the torques, tests/dynamics; 1e-15 m for
// the wrist centre) and of the OPW model from the chain (measured to 1e-9 m or better, ik/opw_model.hpp).
constexpr double kTorqueSlack = 1e-6;
constexpr double kMarginSlack = 1e-6;

// What the screen finds about one number or sample: clear of every limit, within a slack of one (left to
// the exact stage), or certainly beyond one.
enum class Finding { clear, near, beyond };

Finding worse(Finding a, Finding b) {
  return static_cast<int>(a) > static_cast<int>(b) ? a : b;
}

// limitViolations' range, speed and acceleration tests on one sample (the same comparisons), and its
// finiteness: beyond when one fails (evaluateWeldPath reports it).
Finding axisFinding(const WeldSample& s, const WeldAxes& a) {
  if (!s.q.data.allFinite() || !s.qd.data.allFinite() || !s.qdd.data.allFinite()) return Finding::beyond;
  const double *q = s.q.data.data(), *qd = s.qd.data.data(), *qdd = s.qdd.data.data();
  for (unsigned i = 0; i < 6; ++i)
    if (q[i] < a.lower[i] - 1e-9 || q[i] > a.upper[i] + 1e-9 || std::abs(qd[i]) > a.v_max[i] * (1 + 1e-6) ||
        std::abs(qdd[i]) > a.a_max[i] * (1 + 1e-3))
      return Finding::beyond;
  return Finding::clear;
}

// The fast torques of one sample against the effort limits (limitViolations: a limit > 0 is exceeded by
// a larger |τ|).
Finding torqueFinding(const dynamics::RevoluteRne& rne, const WeldSample& s, const WeldAxes& a) {
  double tau[6];
  rne.torques(s.q.data.data(), s.qd.data.data(), s.qdd.data.data(), tau);
  Finding f = Finding::clear;
  for (unsigned i = 0; i < 6; ++i) {
    if (!(a.effort[i] > 0)) continue;
    const double t = std::abs(tau[i]);
    if (!std::isfinite(t)) return Finding::near;
    if (t > a.effort[i] * (1 + kTorqueSlack)) return Finding::beyond;
    if (t >= a.effort[i] * (1 - kTorqueSlack)) f = Finding::near;
  }
  return f;
}

// The wrist margins of \p e against the acceptance limits, each number within \p slack of its limit near.
Finding marginFinding(const PathEvaluation& e, const PathLimits& limits, double slack) {
  if (e.max_reach_ratio > limits.max_reach_ratio + slack ||
      e.min_wrist_axis_distance < limits.min_wrist_axis_distance - slack)
    return Finding::beyond;
  if (e.max_reach_ratio > limits.max_reach_ratio - slack ||
      e.min_wrist_axis_distance < limits.min_wrist_axis_distance + slack)
    return Finding::near;
  return Finding::clear;
}

}  // namespace

PathEvaluation evaluateWeldPath(WeldRobot& robot, std::vector<WeldSample>& samples,
                                const std::vector<WeldSegment>& segments, const std::vector<WeldPoint>& points,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
  constexpr std::size_t kBlock = 256;  // samples between progress calls: about a millisecond
  KDL::ChainIdSolver_RNE rne(robot.loaded_chain, core::uprightGravity());
  const KDL::Wrenches none(robot.loaded_chain.getNrOfSegments(), KDL::Wrench::Zero());
  const CartesianMargins margins(robot.ik.model());
  PathEvaluation e;
  e.joints = emptyUsage(robot.axes);
  e.min_limit_margin_deg = INFINITY;
  e.min_abs_a5_deg = INFINITY;
  e.min_wrist_axis_distance = INFINITY;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (progress && k % kBlock == 0 && k > 0) progress(k, samples.size());
    WeldSample& s = samples[k];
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

ScreenedPath screenWeldPath(const WeldRobot& robot, const dynamics::RevoluteRne& rne,
                            const std::vector<WeldSample>& samples, const std::vector<WeldSegment>& segments,
                            const std::vector<WeldPoint>& points, const PathLimits& limits) {
  ScreenedPath out;
  if (!rne.ok() || rne.joints() != 6) return out;
  const CartesianMargins margins(robot.ik.model());
  PathEvaluation lin, at_points;  // the margins along LIN moves (closed-form wrist centres) and at the points
  lin.min_abs_a5_deg = at_points.min_abs_a5_deg = INFINITY;
  lin.min_wrist_axis_distance = at_points.min_wrist_axis_distance = INFINITY;
  double limit_margin = INFINITY;
  for (const WeldSample& s : samples) {
    if (s.qd.rows() != 6 || s.qdd.rows() != 6 || s.q.rows() != 6) return out;
    if (axisFinding(s, robot.axes) == Finding::beyond) return {PathScreen::rejected};
    limit_margin = std::min(limit_margin, robot.axes.limitMarginDeg(s.q));
    if (segments[s.segment].motion == Motion::lin) margins.add(s.q, margins.wristCentre(s.q), lin);
  }
  for (const WeldPoint& p : points) {
    if (!p.q.data.allFinite()) return out;
    margins.add(p.q, p.target, at_points);
  }
  Finding f = worse(marginFinding(at_points, limits, 0), marginFinding(lin, limits, kMarginSlack));
  if (f == Finding::beyond) return {PathScreen::rejected};
  // The torques last: the most work, and a path already rejected needs none.
  for (const WeldSample& s : samples) {
    f = worse(f, torqueFinding(rne, s, robot.axes));
    if (f == Finding::beyond) return {PathScreen::rejected, 0, 0, true};
  }
  if (f == Finding::near) return out;
  // evaluateWeldPath's running minima over the same values: the same numbers.
  return {PathScreen::accepted, limit_margin, std::min(lin.min_abs_a5_deg, at_points.min_abs_a5_deg)};
}

}  // namespace kuka_kdl::task
