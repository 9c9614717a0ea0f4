#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/task/weld_job.hpp>

#include "text.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <algorithm>
#include <cmath>

namespace kuka_kdl::task {

namespace {

constexpr double kDeg = M_PI / 180;
constexpr int kMaxSlowdownRounds = 6;
constexpr double kMaxSlowdown = 100;  // beyond this a LIN move is treated as passing a singularity
constexpr double kMaxSamples = 2e6;   // a whole path (about 1 GB of samples)
constexpr double kLinStep = 0.001;    // LIN: at most 1 mm ...
constexpr double kLinAngleStep = kDeg;  // ... and 1° of TCP motion between two IK samples
constexpr double kMaxStepJump = M_PI / 2;  // an axis moving more between two LIN samples: a singularity
constexpr double kNoMotion = 1e-9;         // m, rad: below this a move is no move

std::string fmt(double v, int decimals = 3) { return detail::fixedText(v, decimals); }

KDL::Frame toKdl(const Eigen::Matrix4d& m) {
  KDL::Frame f;
  for (int i = 0; i < 3; ++i) {
    f.p(i) = m(i, 3);
    for (int j = 0; j < 3; ++j) f.M(i, j) = m(i, j);
  }
  return f;
}

std::string stopName(int index) { return index == 0 ? "HOME" : "point " + std::to_string(index); }

// Everything the job needs about the robot, built once.
struct Robot {
  const KinematicChain& kc;
  KDL::Chain tcp_chain;     // base_link -> flange -> TCP
  KDL::Chain loaded_chain;  // base_link -> flange, plus the payload
  std::vector<double> lower, upper, v_max, a_max, effort;

  Robot(const KinematicChain& chain, const WeldCell& cell) : kc(chain), tcp_chain(chain.chain), loaded_chain(chain.chain) {
    tcp_chain.addSegment(KDL::Segment("tcp", KDL::Joint(KDL::Joint::None), cell.tool));
    if (cell.payload > 0)
      loaded_chain.addSegment(KDL::Segment("payload", KDL::Joint(KDL::Joint::None), KDL::Frame::Identity(),
                                           KDL::RigidBodyInertia(cell.payload, cell.payload_cog)));
    for (const JointInfo& j : chain.joints) {
      const bool limited = j.limits.has_position_limits;
      lower.push_back(limited ? j.limits.lower : -INFINITY);
      upper.push_back(limited ? j.limits.upper : INFINITY);
      v_max.push_back(j.limits.velocity);
      a_max.push_back(j.limits.velocity / cell.ramp_time);
      effort.push_back(j.limits.effort);
    }
  }

  double limitMarginDeg(const KDL::JntArray& q) const {
    double m = INFINITY;
    for (unsigned i = 0; i < 6; ++i) m = std::min({m, q(i) - lower[i], upper[i] - q(i)});
    return m / kDeg;
  }
};

// The branch of \p set with \p status, each joint the 2π variant inside its limits nearest to \p prev.
bool pickConfiguration(const ik::IkSolutionSet& set, int status, const Robot& robot, const KDL::JntArray& prev,
                       KDL::JntArray& q, const ik::IkSolution** chosen) {
  for (const ik::IkSolution& s : set.solutions) {
    if (!s.valid || !s.in_limits || s.status != status) continue;
    q.resize(6);
    for (unsigned i = 0; i < 6; ++i) {
      q(i) = s.q[i];  // in limits (s.in_limits): a variant is always found
      ik::nearestVariant(s.q[i], prev(i), robot.lower[i], robot.upper[i], &q(i));
    }
    if (chosen) *chosen = &s;
    return true;
  }
  return false;
}

double rotationAngle(const KDL::Rotation& a, const KDL::Rotation& b) {
  // Exact for all angles (KDL's GetRotAngle returns 0 below 1e-6 rad).
  const KDL::Rotation r = a.Inverse() * b;
  const double c = (r(0, 0) + r(1, 1) + r(2, 2) - 1) / 2;
  const double s = 0.5 * std::sqrt(std::pow(r(2, 1) - r(1, 2), 2) + std::pow(r(0, 2) - r(2, 0), 2) +
                                   std::pow(r(1, 0) - r(0, 1), 2));
  return std::atan2(s, c);
}

// Differentiates the q of samples [first, first + n] (uniform step h, at rest at both ends).
void differentiate(std::vector<WeldSample>& samples, std::size_t first, std::size_t n, double h) {
  for (std::size_t j = 0; j <= n; ++j) {
    WeldSample& s = samples[first + j];
    s.qd.resize(6);
    s.qdd.resize(6);
    for (unsigned i = 0; i < 6; ++i) {
      const double q = s.q(i);
      if (j == 0) {
        s.qd(i) = 0;
        s.qdd(i) = n > 0 ? 2 * (samples[first + 1].q(i) - q) / (h * h) : 0;
      } else if (j == n) {
        s.qd(i) = 0;
        s.qdd(i) = 2 * (samples[first + n - 1].q(i) - q) / (h * h);
      } else {
        const double qm = samples[first + j - 1].q(i), qp = samples[first + j + 1].q(i);
        s.qd(i) = (qp - qm) / (2 * h);
        s.qdd(i) = (qp - 2 * q + qm) / (h * h);
      }
    }
  }
}

}  // namespace

WeldCell defaultWeldCell() {
  WeldCell c;
  // Workpiece: chosen for reach with margin (README "Welding task": the search and its criterion).
  c.placement = fromKukaXyzAbc({750, -1750, -850, 45, 0, 0});
  // A 22° bent-neck MIG torch (ASSUMED, typical of KR 16 welding cells): TCP 470 mm out of the flange
  // and 110 mm off its axis, wire direction (TCP x) tilted 22° from the flange axis.
  c.tool = fromKukaXyzAbc({470, 0, -110, 0, 22, 0});
  c.alignment = KDL::Frame(KDL::Rotation::RotY(M_PI / 2));
  c.payload = 4.0;  // torch, neck, collision sensor and cable share (ASSUMED)
  c.payload_cog = KDL::Vector(0.15, 0, -0.03);
  c.home.resize(6);
  const double home_deg[6] = {0, -90, 90, 0, 0, 0};
  for (unsigned i = 0; i < 6; ++i) c.home(i) = home_deg[i] * kDeg;
  return c;
}

WeldResult runWeldJob(const KinematicChain& kc, const WeldProgram& program, const WeldCell& cell) {
  WeldResult r;
  if (kc.dof() != 6) {
    r.message = "the chain " + kc.base + " -> " + kc.tip + " has " + std::to_string(kc.dof()) + " joints, not 6";
    return r;
  }
  if (program.points.empty()) {
    r.message = program.source + ": the program has no points";
    return r;
  }
  if (!(cell.dt > 0) || !(cell.dt <= 1) || !(cell.ptp_override > 0 && cell.ptp_override <= 1) ||
      !(cell.ramp_time > 0) || !std::isfinite(cell.ramp_time) || !(cell.lin_acceleration > 0) ||
      !(cell.ori_speed > 0) || !(cell.ori_acceleration > 0) || !std::isfinite(cell.lin_acceleration) ||
      !std::isfinite(cell.ori_speed) || !std::isfinite(cell.ori_acceleration) || !(cell.payload >= 0) ||
      !std::isfinite(cell.payload) || cell.home.rows() != 6) {
    r.message = "invalid cell: dt in (0, 1] s, ptp_override in (0, 1], positive finite ramp time, LIN accelerations "
                "and orientation speed, payload >= 0 and a 6-axis HOME are required";
    return r;
  }
  const Robot robot(kc, cell);
  for (unsigned i = 0; i < 6; ++i)
    if (!(robot.v_max[i] > 0) || !std::isfinite(robot.v_max[i])) {
      r.message = "joint '" + kc.joints[i].name + "' has no finite positive velocity limit";
      return r;
    }
  ChainIkSolverPos_OPW ik(robot.tcp_chain, kc.lowerLimits(), kc.upperLimits(), kc.velocityLimits());
  if (!ik.extraction().ok) {
    r.message = "the chain is not OPW-class: " + ik.extraction().message;
    return r;
  }
  KDL::ChainFkSolverPos_recursive fk(robot.tcp_chain);

  // 1. Frames and their check against the paper, for every point (whether the robot reaches it or not).
  const std::vector<Eigen::Matrix4d> frames = composeFrames(program);
  const std::vector<PaperCheck> checks = checkAgainstPaper(program);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    WeldPoint p;
    p.index = program.points[k].index;
    p.motion = k == 0 ? Motion::ptp : program.points[k].motion;  // the first point is reached from HOME by PTP
    p.task_frame = frames[k];
    p.paper = checks[k];
    p.target = cell.placement * toKdl(frames[k]) * cell.alignment;
    r.points.push_back(p);
  }

  // 2. Every branch of every point; all points out of reach are named.
  std::vector<ik::IkSolutionSet> sets(frames.size());
  std::string unreachable;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const int code = ik.CartToJntAll(r.points[k].target, sets[k]);
    if (code == ChainIkSolverPos_Analytic::E_OUT_OF_REACH || code == ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT)
      unreachable += (unreachable.empty() ? "" : ", ") + std::string("point ") + std::to_string(r.points[k].index) +
                     " (line " + std::to_string(program.points[k].line) + "): " + ik.strError(code);
  }
  if (!unreachable.empty()) {
    r.message = unreachable + "; move the workpiece (placement) or change the tool";
    return r;
  }

  // 3. One configuration (KUKA Status) for all points: the one whose worst point is farthest from the
  //    joint limits and the wrist singularity.
  double best_score = -INFINITY;
  for (int s = 0; s < 8; ++s) {
    double score = INFINITY;
    bool all = true;
    KDL::JntArray prev = cell.home, q;
    for (const ik::IkSolutionSet& set : sets) {
      if (!pickConfiguration(set, s, robot, prev, q, nullptr)) {
        all = false;
        break;
      }
      score = std::min({score, robot.limitMarginDeg(q), std::abs(q(4)) / kDeg});
      prev = q;
    }
    if (!all) continue;
    r.feasible_statuses.push_back(s);
    if (cell.status < 0 && score > best_score) best_score = score, r.status = s;
  }
  if (cell.status >= 0) {
    if (std::find(r.feasible_statuses.begin(), r.feasible_statuses.end(), cell.status) == r.feasible_statuses.end()) {
      r.message = "no solution with Status " + std::to_string(cell.status) + " reaches every point inside the limits";
      return r;
    }
    r.status = cell.status;
  }
  if (r.status < 0) {
    r.message = "no single configuration (KUKA Status) reaches every point inside the joint limits";
    return r;
  }

  // 4. The motions HOME -> 1 -> ... -> N -> HOME, sampled. Each point's joint values are the branch of
  //    the job's Status whose 2π variant of every axis continues the motion that arrives there: nearest
  //    the previous point after a PTP, nearest the last sample of a LIN (so a LIN that turns A4 or A6
  //    past ±180° arrives where a controller's LIN would, not one turn away).
  {
    WeldSample s0;
    s0.q = cell.home;
    s0.qd = KDL::JntArray(6);
    s0.qdd = KDL::JntArray(6);
    r.samples.push_back(s0);
  }
  std::vector<double> v_ptp(6);
  for (unsigned i = 0; i < 6; ++i) v_ptp[i] = robot.v_max[i] * cell.ptp_override;
  const auto sampleCount = [&](double duration, double extra) -> double {
    return std::max({1.0, std::ceil(duration / cell.dt - 1e-9), extra});
  };
  const auto tooMany = [&](const WeldSegment& seg, double n) {
    r.message = std::string(toString(seg.motion)) + " " + stopName(seg.from) + " -> " + stopName(seg.to) + " would take " +
                fmt(seg.profile.duration, 1) + " s in " + fmt(n, 0) + " samples (at most " + fmt(kMaxSamples, 0) +
                " in all): raise dt or the speed";
  };
  const int stops = static_cast<int>(r.points.size()) + 2;  // HOME, the points, HOME
  KDL::JntArray qa = cell.home;
  double t0 = 0;
  for (int k = 0; k + 1 < stops; ++k) {
    WeldSegment seg;
    seg.from = k == 0 ? 0 : r.points[k - 1].index;
    seg.to = k + 1 < stops - 1 ? r.points[k].index : 0;
    WeldPoint* point = seg.to > 0 ? &r.points[k] : nullptr;
    seg.motion = point ? point->motion : Motion::ptp;  // HOME moves are PTP
    seg.start_time = t0;
    const std::size_t first = r.samples.size() - 1;  // the segment starts at the last sample
    const int segment_index = static_cast<int>(r.segments.size());
    KDL::Frame fa, fb;
    fk.JntToCart(qa, fa);
    KDL::JntArray qb;
    const ik::IkSolution* chosen = nullptr;
    if (seg.motion == Motion::ptp) {
      if (point)
        pickConfiguration(sets[k], r.status, robot, qa, qb, &chosen);
      else
        qb = cell.home;
      fk.JntToCart(qb, fb);
      seg.length_m = core::norm(fb.p - fa.p);
      seg.rotation_rad = rotationAngle(fa.M, fb.M);
      std::vector<double> dq(6);
      for (unsigned i = 0; i < 6; ++i) dq[i] = std::abs(qb(i) - qa(i)) < kNoMotion ? 0.0 : qb(i) - qa(i);
      seg.profile = synchronizedProfile(dq, v_ptp, robot.a_max);
      const double n = seg.profile.duration > 0 ? sampleCount(seg.profile.duration, 0) : 0;  // none if no motion
      if (r.samples.size() + n > kMaxSamples) {
        tooMany(seg, n);
        return r;
      }
      const double h = n > 0 ? seg.profile.duration / n : 0;
      for (int j = 1; j <= static_cast<int>(n); ++j) {
        const double t = j * h;
        WeldSample s;
        s.segment = segment_index;
        s.t = t0 + t;
        s.q.resize(6);
        s.qd.resize(6);
        s.qdd.resize(6);
        for (unsigned i = 0; i < 6; ++i) {
          s.q(i) = j == static_cast<int>(n) ? qb(i) : qa(i) + seg.profile.position(t) * dq[i];
          s.qd(i) = seg.profile.velocity(t) * dq[i];
          s.qdd(i) = seg.profile.acceleration(t) * dq[i];
        }
        r.samples.push_back(s);
      }
      if (first == 0 && n > 0)  // the very first sample: at rest, accelerating
        for (unsigned i = 0; i < 6; ++i) r.samples[0].qdd(i) = seg.profile.acceleration(0) * dq[i];
    } else {
      // LIN: straight TCP line and a constant-axis rotation, one path parameter, at most 1 mm and 1° per
      // step; IK at every sample in the job's configuration; slowed down until every axis is within its
      // speed and acceleration.
      fb = point->target;
      seg.length_m = core::norm(fb.p - fa.p);
      seg.rotation_rad = rotationAngle(fa.M, fb.M);
      if (seg.length_m < kNoMotion) seg.length_m = 0;  // the same point again (up to FK rounding)
      if (seg.rotation_rad < kNoMotion) seg.rotation_rad = 0;
      const double speed = program.points[k].speed.value_or(program.lin_speed);
      KDL::Vector axis(0, 0, 1);
      if (seg.rotation_rad > 0) {
        const KDL::Rotation rel = fa.M.Inverse() * fb.M;
        axis = KDL::Vector(rel(2, 1) - rel(1, 2), rel(0, 2) - rel(2, 0), rel(1, 0) - rel(0, 1));
        if (core::norm(axis) < 1e-9) {  // 180°: rel = 2·a·aᵀ − I, so a is the largest column of (rel + I)/2
          int c = 0;
          for (int i = 1; i < 3; ++i)
            if (rel(i, i) > rel(c, c)) c = i;
          axis = KDL::Vector(rel(0, c), rel(1, c), rel(2, c));
          axis(c) += 1;
        }
        axis = axis / core::norm(axis);  // not KDL's Normalize(): (1, 0, 0) below 1e-6
      }
      std::vector<double> limits_v, limits_a;
      if (seg.length_m > 0)
        limits_v.push_back(speed / seg.length_m), limits_a.push_back(cell.lin_acceleration / seg.length_m);
      if (seg.rotation_rad > 0)
        limits_v.push_back(cell.ori_speed / seg.rotation_rad),
            limits_a.push_back(cell.ori_acceleration / seg.rotation_rad);
      if (!limits_v.empty()) {
        const double vs = *std::min_element(limits_v.begin(), limits_v.end());
        const double as = *std::min_element(limits_a.begin(), limits_a.end());
        seg.profile = synchronizedProfile({1.0}, {vs}, {as});
      }
      const double geometric_steps = std::ceil(std::max(seg.length_m / kLinStep, seg.rotation_rad / kLinAngleStep));
      bool capped = false;
      double needed = 1;
      ik::IkSolutionSet set;
      for (int round = 0;; ++round) {
        r.samples.resize(first + 1);
        const double n = seg.profile.duration > 0 ? sampleCount(seg.profile.duration, geometric_steps) : 0;
        if (first + n > kMaxSamples) {
          tooMany(seg, n);
          return r;
        }
        const double h = n > 0 ? seg.profile.duration / n : 0;
        KDL::JntArray seed = qa;
        for (int j = 1; j <= static_cast<int>(n); ++j) {
          const double t = j * h;
          const double u = j == static_cast<int>(n) ? 1.0 : seg.profile.position(t);
          WeldSample s;
          s.segment = segment_index;
          s.t = t0 + t;
          const KDL::Frame f = j == static_cast<int>(n) ? fb
                                   : KDL::Frame(fa.M * KDL::Rotation::Rot2(axis, u * seg.rotation_rad),
                                                fa.p + (fb.p - fa.p) * u);
          ik.CartToJntAll(f, set, &seed);
          if (!pickConfiguration(set, r.status, robot, seed, s.q, nullptr)) {
            r.message = "LIN " + stopName(seg.from) + " -> " + stopName(seg.to) + " leaves configuration Status " +
                        std::to_string(r.status) + " at " + fmt(100 * u, 1) +
                        " % of the way (out of reach, a joint limit or a singularity)";
            return r;
          }
          for (unsigned i = 0; i < 6; ++i)
            if (std::abs(s.q(i) - seed(i)) > kMaxStepJump) {
              r.message = "LIN " + stopName(seg.from) + " -> " + stopName(seg.to) + ": axis " + kc.joints[i].name +
                          " jumps " + fmt((s.q(i) - seed(i)) / kDeg, 1) + " deg between two samples at " +
                          fmt(100 * u, 1) + " % of the way (A5 = " + fmt(s.q(4) / kDeg, 2) +
                          " deg): the line passes through a singularity";
              return r;
            }
          seed = s.q;
          r.samples.push_back(s);
        }
        if (n > 0) differentiate(r.samples, first, static_cast<std::size_t>(n), h);
        double ratio = 0;
        for (std::size_t j = first; j < r.samples.size(); ++j)
          for (unsigned i = 0; i < 6; ++i) {
            const WeldSample& s = r.samples[j];
            ratio = std::max({ratio, std::abs(s.qd(i)) / robot.v_max[i], std::sqrt(std::abs(s.qdd(i)) / robot.a_max[i])});
          }
        if (ratio <= 1) break;
        if (round == kMaxSlowdownRounds || seg.slowdown * ratio > kMaxSlowdown) {
          capped = true;
          needed = seg.slowdown * ratio;
          break;
        }
        const double factor = ratio * 1.001;
        seg.slowdown *= factor;
        seg.profile = seg.profile.stretched(factor);
      }
      if (capped)
        r.violations.push_back("LIN " + stopName(seg.from) + " -> " + stopName(seg.to) + " would have to be slowed down " +
                               fmt(needed, 1) + "x to respect the axis limits (at most " + fmt(kMaxSlowdown, 0) +
                               "x): it passes too close to a singularity");
      else if (seg.slowdown > 1)
        r.notes.push_back("LIN " + stopName(seg.from) + " -> " + stopName(seg.to) + " slowed down " +
                          fmt(seg.slowdown, 2) + "x (TCP " + fmt(speed / seg.slowdown * 1000, 1) +
                          " mm/s) to keep every axis within its speed and acceleration limits");
      // The arrival: the branch nearest the last sample (the same values, chosen from the point's own set).
      pickConfiguration(sets[k], r.status, robot, r.samples.back().q, qb, &chosen);
      if (seg.profile.duration > 0) r.samples.back().q = qb;
    }
    if (point) {
      point->q = qb;
      point->status = chosen->status;
      point->turn = kukaTurn(qb.data.data());
      point->singular = chosen->singular;
      KDL::Frame f;
      fk.JntToCart(qb, f);
      point->fk_error_m = core::norm(f.p - point->target.p);
      point->fk_error_rad = rotationAngle(f.M, point->target.M);
      point->limit_margin_deg = robot.limitMarginDeg(qb);
    }
    qa = qb;
    t0 += seg.profile.duration;
    r.segments.push_back(seg);
  }
  r.duration = t0;

  // 4. Torques by RNE with the payload; usage and violations; margins.
  KDL::ChainIdSolver_RNE rne(robot.loaded_chain, KDL::Vector(0, 0, -9.81));
  KDL::Wrenches none(robot.loaded_chain.getNrOfSegments(), KDL::Wrench::Zero());
  r.joints.resize(6);
  for (unsigned i = 0; i < 6; ++i) {
    JointUsage& u = r.joints[i];
    u.name = kc.joints[i].name;
    u.lower = robot.lower[i];
    u.upper = robot.upper[i];
    u.min_q = INFINITY;
    u.max_q = -INFINITY;
    u.velocity_limit = robot.v_max[i];
    u.acceleration_limit = robot.a_max[i];
    u.effort_limit = robot.effort[i];
  }
  const ik::OpwModel& m = ik.model();
  const KDL::Frame base_inv = toKdl(m.base_inv.matrix()), tool_inv = toKdl(m.tool_inv.matrix());
  // Singularity and reach margins where the TCP is commanded: at the points and along LIN moves.
  const auto cartesianMargins = [&](const KDL::JntArray& q, const KDL::Frame& tcp) {
    const KDL::Frame flange = base_inv * tcp * tool_inv;  // canonical flange
    const KDL::Vector wc = flange.p - flange.M.UnitX() * m.g.c4;
    const double th1 = m.sign[0] * q(0) + m.offset[0];
    const KDL::Vector a2(m.g.a1 * std::cos(th1) - m.g.b * std::sin(th1),
                         m.g.a1 * std::sin(th1) + m.g.b * std::cos(th1), m.g.c1);
    r.min_abs_a5_deg = std::min(r.min_abs_a5_deg, std::abs(q(4)) / kDeg);
    r.min_wrist_axis_distance = std::min(r.min_wrist_axis_distance, std::hypot(wc.x(), wc.y()));
    r.max_reach_ratio = std::max(r.max_reach_ratio, core::norm(wc - a2) / (m.g.c2 + m.len3));
  };
  r.min_limit_margin_deg = INFINITY;
  r.min_abs_a5_deg = INFINITY;
  r.min_wrist_axis_distance = INFINITY;
  for (WeldSample& s : r.samples) {
    if (s.qd.rows() != 6) s.qd = KDL::JntArray(6);
    if (s.qdd.rows() != 6) s.qdd = KDL::JntArray(6);
    s.tau.resize(6);
    rne.CartToJnt(s.q, s.qd, s.qdd, none, s.tau);
    fk.JntToCart(s.q, s.tcp);
    for (unsigned i = 0; i < 6; ++i) {
      JointUsage& u = r.joints[i];
      u.min_q = std::min(u.min_q, s.q(i));
      u.max_q = std::max(u.max_q, s.q(i));
      u.max_abs_qd = std::max(u.max_abs_qd, std::abs(s.qd(i)));
      u.max_abs_qdd = std::max(u.max_abs_qdd, std::abs(s.qdd(i)));
      u.max_abs_tau = std::max(u.max_abs_tau, std::abs(s.tau(i)));
    }
    r.min_limit_margin_deg = std::min(r.min_limit_margin_deg, robot.limitMarginDeg(s.q));
    if (r.segments[s.segment].motion == Motion::lin) cartesianMargins(s.q, s.tcp);
  }
  for (const WeldPoint& p : r.points) cartesianMargins(p.q, p.target);
  for (const JointUsage& u : r.joints) {
    if (u.min_q < u.lower - 1e-9 || u.max_q > u.upper + 1e-9)
      r.violations.push_back("axis " + u.name + " leaves its range [" + fmt(u.lower / kDeg, 1) + ", " +
                             fmt(u.upper / kDeg, 1) + "] deg: reaches " + fmt(u.min_q / kDeg, 1) + " .. " +
                             fmt(u.max_q / kDeg, 1));
    if (u.max_abs_qd > u.velocity_limit * (1 + 1e-6))
      r.violations.push_back("axis " + u.name + " speed " + fmt(u.max_abs_qd / kDeg, 1) + " deg/s exceeds " +
                             fmt(u.velocity_limit / kDeg, 1));
    if (u.max_abs_qdd > u.acceleration_limit * (1 + 1e-3))
      r.violations.push_back("axis " + u.name + " acceleration " + fmt(u.max_abs_qdd / kDeg, 1) +
                             " deg/s^2 exceeds " + fmt(u.acceleration_limit / kDeg, 1));
    if (u.effort_limit > 0 && u.max_abs_tau > u.effort_limit)
      r.violations.push_back("axis " + u.name + " torque " + fmt(u.max_abs_tau, 1) + " N·m exceeds its effort limit " +
                             fmt(u.effort_limit, 1));
  }
  for (const WeldSample& smp : r.samples)
    if (!smp.q.data.allFinite() || !smp.qd.data.allFinite() || !smp.qdd.data.allFinite() || !smp.tau.data.allFinite()) {
      r.violations.push_back("non-finite joint values or torques at t = " + fmt(smp.t, 3) + " s");
      break;
    }
  r.ok = r.violations.empty();
  return r;
}

}  // namespace kuka_kdl::task
