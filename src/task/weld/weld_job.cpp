// The weld job: its composition (runWeldJob) and its first stages (validation, the robot, the points,
// the configuration). The path stages are in weld_path.cpp, the evaluation in weld_evaluate.cpp.
#include <kuka_kdl/conventions/kuka_axes.hpp>
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/dynamics/payload.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <algorithm>
#include <cmath>

namespace kuka_kdl::task {

namespace {

using core::kDeg;

// "invalid cell: dt must be ...", or "--dt must be ..." when the caller names the field.
core::Result badCell(const std::string& field, const std::string& requirement,
                     const std::map<std::string, std::string>& names) {
  const auto name = names.find(field);
  const std::string subject = name != names.end() ? name->second : "invalid cell: " + field;
  return core::Result::failure(core::Outcome::invalid_input, subject + " " + requirement, "cell." + field);
}

bool positiveFinite(double v) {
  return v > 0 && std::isfinite(v);
}

KDL::Chain withTool(const KDL::Chain& chain, const KDL::Frame& tool) {
  KDL::Chain c = chain;
  c.addSegment(KDL::Segment("tcp", KDL::Joint(KDL::Joint::None), tool));
  return c;
}

}  // namespace

WeldCell defaultWeldCell() {
  WeldCell c;
  // Workpiece: chosen for reach with margin (docs/welding.md: the search and its criterion).
  c.placement = conventions::fromKukaXyzAbc({750, -1750, -850, 45, 0, 0});
  // A 22° bent-neck MIG torch (ASSUMED, typical of KR 16 welding cells): TCP 470 mm out of the flange
  // and 110 mm off its axis, wire direction (TCP x) tilted 22° from the flange axis.
  c.tool = conventions::fromKukaXyzAbc({470, 0, -110, 0, 22, 0});
  c.alignment = KDL::Frame(KDL::Rotation::RotY(core::kHalfPi));
  c.payload = 4.0;  // torch, neck, collision sensor and cable share (ASSUMED)
  c.payload_cog = KDL::Vector(0.15, 0, -0.03);
  c.home = kukaHome();
  return c;
}

KDL::JntArray kukaHome() {
  KDL::JntArray home(6);
  const double home_deg[6] = {0, -90, 90, 0, 0, 0};
  for (unsigned i = 0; i < 6; ++i) home(i) = home_deg[i] * kDeg;
  return home;
}

namespace {

bool inLimits(const model::JointInfo& j, double q) {
  return !j.limits.has_position_limits || (q >= j.limits.lower && q <= j.limits.upper);
}

}  // namespace

WeldCell defaultWeldCell(const KinematicChain& kc) {
  WeldCell c = defaultWeldCell();
  bool kuka_home = kc.dof() == 6 && conventions::kukaAxisProblem(kc.chain).empty();
  for (unsigned i = 0; kuka_home && i < 6; ++i) kuka_home = inLimits(kc.joints[i], c.home(i));
  if (kuka_home) return c;
  c.home.resize(kc.dof());
  for (unsigned i = 0; i < kc.dof(); ++i) {
    const model::JointInfo& j = kc.joints[i];
    c.home(i) = inLimits(j, 0) ? 0.0 : 0.5 * (j.limits.lower + j.limits.upper);
  }
  return c;
}

core::Result applyCellRobot(const CellRobot& r, const KinematicChain& kc, WeldCell& cell) {
  if (r.tool) cell.tool = *r.tool;
  if (r.placement) cell.placement = *r.placement;
  if (r.payload) cell.payload = *r.payload;
  if (r.payload_cog) cell.payload_cog = *r.payload_cog;
  if (!r.home_deg.empty() && r.home_deg.size() != kc.dof())
    return core::Result::failure(core::Outcome::invalid_input,
                                 r.source + ":" + std::to_string(r.line("home")) +
                                     ": home: " + std::to_string(r.home_deg.size()) + " values for the " +
                                     std::to_string(kc.dof()) + " joints of " + kc.base + " -> " + kc.tip,
                                 "cell.home");
  if (!r.home_deg.empty()) {
    cell.home.resize(static_cast<unsigned>(r.home_deg.size()));
    for (std::size_t i = 0; i < r.home_deg.size(); ++i) cell.home(static_cast<unsigned>(i)) = r.home_deg[i] * kDeg;
  }
  return core::Result::success();
}

core::Result validateWeldCell(const WeldCell& cell) {
  return validateWeldCell(cell, {});
}

core::Result validateWeldCell(const WeldCell& cell, const std::map<std::string, std::string>& field_names) {
  const auto bad = [&](const std::string& field, const std::string& requirement) {
    return badCell(field, requirement, field_names);
  };
  if (!(cell.payload >= 0) || !std::isfinite(cell.payload)) return bad("payload", "must be a finite mass >= 0 (kg)");
  const KDL::Vector& cog = cell.payload_cog;
  if (!std::isfinite(cog.x()) || !std::isfinite(cog.y()) || !std::isfinite(cog.z()))
    return bad("payload_cog", "must be finite (m)");
  if (!(cell.dt > 0 && cell.dt <= 1)) return bad("dt", "must be in (0, 1] s");
  if (!(cell.ptp_override >= 0.01 && cell.ptp_override <= 1))
    return bad("ptp_override", "must be in [0.01, 1] (KUKA $VEL_AXIS 1 to 100 %)");
  if (!positiveFinite(cell.ramp_time)) return bad("ramp_time", "must be finite and > 0 (s)");
  if (!positiveFinite(cell.lin_acceleration)) return bad("lin_acceleration", "must be finite and > 0 (m/s^2)");
  if (!positiveFinite(cell.ori_speed)) return bad("ori_speed", "must be finite and > 0 (rad/s)");
  if (!positiveFinite(cell.ori_acceleration)) return bad("ori_acceleration", "must be finite and > 0 (rad/s^2)");
  if (cell.home.rows() != 6 || !cell.home.data.allFinite()) return bad("home", "must be 6 finite axis values (rad)");
  if (cell.status < -1 || cell.status > 7) return bad("status", "must be -1 (the largest margins) or 0..7");
  return core::Result::success();
}

core::Result validateWeldJob(const KinematicChain& kc, const WeldProgram& program, const WeldCell& cell) {
  using core::Outcome;
  if (kc.dof() != 6)
    return core::Result::failure(
        Outcome::invalid_input,
        "the chain " + kc.base + " -> " + kc.tip + " has " + std::to_string(kc.dof()) + " joints, not 6", "chain");
  if (program.points.empty())
    return core::Result::failure(Outcome::invalid_input, program.source + ": the program has no points", "program");
  if (core::Result r = validateWeldCell(cell); !r) return r;
  for (unsigned i = 0; i < 6; ++i)
    if (const model::JointInfo& j = kc.joints[i]; !inLimits(j, cell.home(i))) {
      const double q = cell.home(i) / kDeg, lo = j.limits.lower / kDeg, hi = j.limits.upper / kDeg;
      const double limit = q < lo ? lo : hi;
      const int d = core::distinctDecimals(q, limit);
      const auto n = [d](double v) { return core::fixedNoNegativeZero(v, d); };
      return core::Result::failure(Outcome::invalid_input,
                                   "HOME puts joint '" + j.name + "' at " + n(q) + " deg, " +
                                       core::general(std::abs(q - limit), 3) + " deg " + (q < lo ? "below" : "above") +
                                       " its range [" + n(lo) + ", " + n(hi) +
                                       "] deg: give a HOME inside the limits (home: in the cell file, --home)",
                                   "cell.home");
    }
  for (const model::JointInfo& j : kc.joints)
    if (!positiveFinite(j.limits.velocity))
      return core::Result::failure(Outcome::invalid_input,
                                   "joint '" + j.name + "' has no finite positive velocity limit",
                                   "joint '" + j.name + "'");
  return core::Result::success();
}

double WeldAxes::limitMarginDeg(const KDL::JntArray& q) const {
  double m = INFINITY;
  for (unsigned i = 0; i < 6; ++i) m = std::min({m, q(i) - lower[i], upper[i] - q(i)});
  return m / kDeg;
}

WeldAxes weldAxes(const KinematicChain& kc, const WeldCell& cell) {
  WeldAxes a;
  for (const model::JointInfo& j : kc.joints) {
    const bool limited = j.limits.has_position_limits;
    a.names.push_back(j.name);
    a.lower.push_back(limited ? j.limits.lower : -INFINITY);
    a.upper.push_back(limited ? j.limits.upper : INFINITY);
    a.v_max.push_back(j.limits.velocity);
    a.a_max.push_back(j.limits.velocity / cell.ramp_time);
    a.effort.push_back(j.limits.effort);
  }
  return a;
}

WeldRobot::WeldRobot(const KinematicChain& kc, const WeldCell& cell)
    : tcp_chain(withTool(kc.chain, cell.tool)),
      loaded_chain(dynamics::withPayload(kc.chain, KDL::RigidBodyInertia(cell.payload, cell.payload_cog))),
      axes(weldAxes(kc, cell)),
      ik(tcp_chain, kc.lowerLimits(), kc.upperLimits(), kc.velocityLimits()),
      fk(tcp_chain) {}

core::Result WeldRobot::check() const {
  if (ik.extraction().ok) return core::Result::success();
  return core::Result::failure(core::Outcome::invalid_input, "the chain is not OPW-class: " + ik.extraction().message,
                               "chain");
}

SolvedPoints solveWeldPoints(WeldRobot& robot, const WeldProgram& program, const WeldCell& cell) {
  SolvedPoints out;
  // Frames and their check against the paper, for every point (whether the robot reaches it or not).
  const std::vector<Eigen::Matrix4d> frames = composeFrames(program);
  const std::vector<PaperCheck> checks = checkAgainstPaper(program);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    WeldPoint p;
    p.index = program.points[k].index;
    p.motion = k == 0 ? Motion::ptp : program.points[k].motion;  // the first point is reached from HOME by PTP
    p.task_frame = frames[k];
    p.paper = checks[k];
    p.target = cell.placement * core::toKdl(frames[k]) * cell.alignment;
    out.points.push_back(p);
  }
  // Every branch of every point; all points out of reach are named.
  out.branches.resize(frames.size());
  std::string unreachable, first;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const int code = robot.ik.CartToJntAll(out.points[k].target, out.branches[k]);
    if (code != ChainIkSolverPos_Analytic::E_OUT_OF_REACH && code != ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT)
      continue;
    const std::string name = "point " + std::to_string(out.points[k].index);
    if (first.empty()) first = name;
    unreachable += (unreachable.empty() ? "" : ", ") + name + " (line " + std::to_string(program.points[k].line) +
                   "): " + robot.ik.strError(code);
  }
  if (!unreachable.empty())
    out.result = core::Result::failure(core::Outcome::no_solution,
                                       unreachable + "; move the workpiece (placement) or change the tool", first);
  return out;
}

bool pickConfiguration(const ik::IkSolutionSet& set, int status, const WeldAxes& axes, const KDL::JntArray& prev,
                       KDL::JntArray& q, const ik::IkSolution** chosen) {
  for (const ik::IkSolution& s : set.solutions) {
    if (!s.valid || !s.in_limits || s.status != status) continue;
    q.resize(6);
    for (unsigned i = 0; i < 6; ++i) {
      q(i) = s.q[i];  // in limits (s.in_limits): a variant is always found
      ik::nearestVariant(s.q[i], prev(i), axes.lower[i], axes.upper[i], &q(i));
    }
    if (chosen) *chosen = &s;
    return true;
  }
  return false;
}

ConfigurationChoice chooseConfiguration(const std::vector<ik::IkSolutionSet>& branches, const WeldAxes& axes,
                                        const KDL::JntArray& home, int requested_status) {
  ConfigurationChoice c;
  double best_score = -INFINITY;
  for (int s = 0; s < 8; ++s) {
    double score = INFINITY;
    bool all = true;
    KDL::JntArray prev = home, q;
    for (const ik::IkSolutionSet& set : branches) {
      if (!pickConfiguration(set, s, axes, prev, q)) {
        all = false;
        break;
      }
      score = std::min({score, axes.limitMarginDeg(q), std::abs(q(4)) / kDeg});
      prev = q;
    }
    if (!all) continue;
    c.feasible.push_back(s);
    if (requested_status < 0 && score > best_score) best_score = score, c.status = s;
  }
  if (requested_status >= 0) {
    if (std::find(c.feasible.begin(), c.feasible.end(), requested_status) == c.feasible.end()) {
      c.result = core::Result::failure(
          core::Outcome::no_solution,
          "no solution with Status " + std::to_string(requested_status) + " reaches every point inside the limits",
          "cell.status");
      return c;
    }
    c.status = requested_status;
  }
  if (c.status < 0)
    c.result = core::Result::failure(
        core::Outcome::no_solution, "no single configuration (KUKA Status) reaches every point inside the joint limits",
        "program");
  return c;
}

namespace {

// The violation a collision is: the pair, the sample, its time and move, the depth.
std::string collisionViolation(const PathContact& c, const WeldResult& r) {
  const WeldSegment& m = r.segments[static_cast<std::size_t>(c.segment)];
  return "collision: " + c.group_a + " - " + c.group_b + " at sample " + std::to_string(c.sample) +
         " (t = " + core::fixed(c.t, 2) + " s, move " + std::to_string(c.segment + 1) + ": " +
         (m.from == 0 ? std::string("HOME") : "P" + std::to_string(m.from)) + " -> " +
         (m.to == 0 ? std::string("HOME") : "P" + std::to_string(m.to)) + " " +
         (m.motion == Motion::ptp ? "PTP" : "LIN") + "), depth " + core::fixed(-c.distance * 1000, 1) + " mm; " +
         std::to_string(r.collisions.colliding) + " of " + std::to_string(r.collisions.samples) +
         " samples in collision";
}

// runWeldJob's stages; \p progress in moves (points + 1): each planned (the first half), then each move's
// share of the samples evaluated.
WeldResult runStages(const KinematicChain& kc, const WeldProgram& program, const WeldCell& cell,
                     const std::function<void(std::size_t, std::size_t)>& progress) {
  WeldResult r;
  if ((r.result = validateWeldJob(kc, program, cell)), !r.result) return r;
  WeldRobot robot(kc, cell);
  if ((r.result = robot.check()), !r.result) return r;
  collision::CollisionModel cell_model;
  collision::AllowedCollisionMatrix cell_acm;
  if (cell.collision && (r.result = weldCollisionModel(program, cell, kc.tip, cell_model, cell_acm), !r.result))
    return r;
  SolvedPoints solved = solveWeldPoints(robot, program, cell);
  r.points = std::move(solved.points);
  if ((r.result = solved.result), !r.result) return r;
  const ConfigurationChoice choice = chooseConfiguration(solved.branches, robot.axes, cell.home, cell.status);
  r.status = choice.status;
  r.feasible_statuses = choice.feasible;
  if ((r.result = choice.result), !r.result) return r;
  const std::size_t moves = r.points.size() + 1;
  std::function<void(std::size_t, std::size_t)> planned, evaluated;
  if (progress) {
    planned = [&progress, moves](std::size_t done, std::size_t) { progress(done, 2 * moves); };
    evaluated = [&progress, moves](std::size_t done, std::size_t n) { progress(moves + moves * done / n, 2 * moves); };
  }
  WeldPath path = startWeldPath(cell.home);
  r.result = planWeldPath(path, r.points, solved.branches, program, r.status, robot, cell, planned);
  r.segments = std::move(path.segments);
  r.samples = std::move(path.samples);
  r.notes = std::move(path.notes);
  r.violations = std::move(path.violations);
  if (!r.result) return r;
  r.duration = path.duration;
  PathEvaluation e = evaluateWeldPath(robot, r.samples, r.segments, r.points, evaluated);
  r.joints = std::move(e.joints);
  r.violations.insert(r.violations.end(), e.violations.begin(), e.violations.end());
  r.min_limit_margin_deg = e.min_limit_margin_deg;
  r.min_abs_a5_deg = e.min_abs_a5_deg;
  r.min_wrist_axis_distance = e.min_wrist_axis_distance;
  r.max_reach_ratio = e.max_reach_ratio;
  if (cell.collision) {
    r.collisions = checkWeldCollisions(cell_model, cell_acm, kc, r.samples);
    if (const std::optional<PathContact>& c = r.collisions.first) r.violations.push_back(collisionViolation(*c, r));
  }
  if (!r.violations.empty())
    r.result =
        core::Result::failure(core::Outcome::limits_exceeded, std::to_string(r.violations.size()) +
                                                                  (r.violations.size() == 1 ? " limit" : " limits") +
                                                                  " exceeded along the path (see violations)");
  return r;
}

}  // namespace

WeldResult runWeldJob(const KinematicChain& kc, const WeldProgram& program, const WeldCell& cell,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  WeldResult r = runStages(kc, program, cell, progress);
  const std::size_t total = 2 * (program.points.size() + 1);
  if (progress) progress(total, total);  // also when a stage failed: the job is over
  return r;
}

}  // namespace kuka_kdl::task
