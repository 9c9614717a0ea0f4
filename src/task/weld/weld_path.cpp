// The weld job's path stages: PTP and LIN moves sampled (the LIN slow-down loop), and the whole path
// HOME -> points -> HOME with each point's arrival (weld_stages.hpp).
#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include "weld_detail.hpp"

#include <algorithm>
#include <cmath>

namespace kuka_kdl::task {

namespace {

using core::kDeg;
using detail::kNoMotion;
using detail::stopName;

constexpr int kMaxSlowdownRounds = 6;
constexpr double kMaxSlowdown = 100;            // beyond this a LIN move is treated as passing a singularity
constexpr double kLinStep = 0.001;              // LIN: at most 1 mm ...
constexpr double kLinAngleStep = kDeg;          // ... and 1° of TCP motion between two IK samples
constexpr double kMaxStepJump = core::kHalfPi;  // an axis moving more between two LIN samples: a singularity

std::string fmt(double v, int decimals) {
  return core::fixed(v, decimals);
}

// "LIN point 3 -> point 4" (messages, notes and where of LIN moves).
std::string linName(const WeldSegment& seg) {
  return "LIN " + stopName(seg.from) + " -> " + stopName(seg.to);
}

double sampleCount(double duration, double dt, double extra) {
  return std::max({1.0, std::ceil(duration / dt - 1e-9), extra});
}

// Measured (kuka-kdl weld --dt 0.0001: 623,000 samples, 1.35 GB, 13.7 s): ~2.2 KB and ~22 µs a sample,
// the CSV, the page and the KRL of the CLI included.
std::string weldEstimate(double samples) {
  return "about " + core::general(samples * 2.2e3 / 1e9, 2) + " GB and " + core::general(samples * 22e-6, 2) + " s";
}

std::string raiseCap(const WeldCell& cell) {
  return "the cap is " + std::to_string(cell.max_samples) +
         " samples: raise dt or the speed, or raise max_samples (kuka-kdl weld --max-samples N)";
}

// A move that would take the path past the cap (a LIN slowed down more than the estimate foresaw).
core::Result tooManySamples(const WeldSegment& seg, double n, double total, const WeldCell& cell) {
  return core::Result::failure(core::Outcome::invalid_input,
                               std::string(toString(seg.motion)) + " " + stopName(seg.from) + " -> " +
                                   stopName(seg.to) + " would take " + fmt(seg.profile.duration, 1) + " s in " +
                                   fmt(n, 0) + " samples, the path " + fmt(total, 0) + " (" + weldEstimate(total) +
                                   "); " + raiseCap(cell),
                               "cell.max_samples");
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

// The unit axis of the rotation from a to b (rotation > 0).
KDL::Vector rotationAxis(const KDL::Rotation& a, const KDL::Rotation& b) {
  const KDL::Rotation rel = a.Inverse() * b;
  KDL::Vector axis(rel(2, 1) - rel(1, 2), rel(0, 2) - rel(2, 0), rel(1, 0) - rel(0, 1));
  if (core::norm(axis) < 1e-9) {  // 180°: rel = 2·a·aᵀ − I, so a is the largest column of (rel + I)/2
    int c = 0;
    for (int i = 1; i < 3; ++i)
      if (rel(i, i) > rel(c, c)) c = i;
    axis = KDL::Vector(rel(0, c), rel(1, c), rel(2, c));
    axis(c) += 1;
  }
  return axis / core::norm(axis);  // not KDL's Normalize(): (1, 0, 0) below 1e-6
}

// The LIN move's path-parameter profile at the programmed speed and the cell's LIN accelerations.
TrapezoidProfile linProfile(const WeldSegment& seg, double speed, const WeldCell& cell) {
  std::vector<double> limits_v, limits_a;
  if (seg.length_m > 0)
    limits_v.push_back(speed / seg.length_m), limits_a.push_back(cell.lin_acceleration / seg.length_m);
  if (seg.rotation_rad > 0)
    limits_v.push_back(cell.ori_speed / seg.rotation_rad), limits_a.push_back(cell.ori_acceleration / seg.rotation_rad);
  if (limits_v.empty()) return TrapezoidProfile();
  const double vs = *std::min_element(limits_v.begin(), limits_v.end());
  const double as = *std::min_element(limits_a.begin(), limits_a.end());
  return synchronizedProfile({1.0}, {vs}, {as});
}

// The PTP move's profile from qa to qb (every axis synchronised at cell.ptp_override of its speed limit)
// and the joint distances \p dq.
TrapezoidProfile ptpProfile(const KDL::JntArray& qa, const KDL::JntArray& qb, const WeldAxes& axes,
                            const WeldCell& cell, std::vector<double>& dq) {
  std::vector<double> v_ptp(6);
  dq.assign(6, 0.0);
  for (unsigned i = 0; i < 6; ++i) {
    dq[i] = std::abs(qb(i) - qa(i)) < kNoMotion ? 0.0 : qb(i) - qa(i);
    v_ptp[i] = axes.v_max[i] * cell.ptp_override;
  }
  return synchronizedProfile(dq, v_ptp, axes.a_max);
}

// A LIN move's length and rotation from fa to fb (below kNoMotion: none), its profile at \p speed, and
// its geometric sample count (1 mm, 1°).
double linGeometry(WeldSegment& seg, const KDL::Frame& fa, const KDL::Frame& fb, double speed, const WeldCell& cell) {
  seg.length_m = core::norm(fb.p - fa.p);
  seg.rotation_rad = detail::rotationAngle(fa.M, fb.M);
  if (seg.length_m < kNoMotion) seg.length_m = 0;  // the same point again (up to FK rounding)
  if (seg.rotation_rad < kNoMotion) seg.rotation_rad = 0;
  seg.profile = linProfile(seg, speed, cell);
  return std::ceil(std::max(seg.length_m / kLinStep, seg.rotation_rad / kLinAngleStep));
}

// One LIN line as the stage samples it.
struct Line {
  KDL::Frame fa, fb;
  KDL::Vector axis{0, 0, 1};
  KDL::JntArray qa;
  int status = 0, segment = 0;
  double t0 = 0;
};

// Room for \p extra more samples, growing geometrically (a reserve of the exact size at every move would
// copy the whole path each time).
void reserveFor(std::vector<WeldSample>& samples, std::size_t extra) {
  const std::size_t need = samples.size() + extra;
  if (need > samples.capacity()) samples.reserve(std::max(need, 2 * samples.capacity()));
}

// The TCP frame of the line at sample j of n (parameter u of the profile).
KDL::Frame lineFrame(const Line& line, const WeldSegment& seg, int j, int n, double u) {
  return j == n ? line.fb
                : KDL::Frame(line.fa.M * KDL::Rotation::Rot2(line.axis, u * seg.rotation_rad),
                             line.fa.p + (line.fb.p - line.fa.p) * u);
}

// Every branch of the frames of samples [first, first + count) of a line, as CartToJntAll seeded with the
// previous sample gives them: all through ik::solveAllBatch without a seed (the seed only matters for
// the joints a singularity frees), then the ones with a singular or free branch again with their seed.
// The solver's singularity tolerance (default 1e-6) is above the kernel's 1e-12 for a free A4, so a
// branch whose A4 came from the seed is always marked singular.
struct LineBlock {
  static constexpr int kSize = 64;
  KDL::Frame frames[kSize];
  ik::IkSolutionSet sets[kSize];
  int codes[kSize];
  double u[kSize];
};

bool needsSeed(const ik::IkSolutionSet& set) {
  for (const ik::IkSolution& s : set.solutions)
    if (s.valid && (s.singular != 0 || s.free != 0)) return true;
  return false;
}

// Samples the line in n steps of h by IK (appended to samples); no_solution when it leaves the configuration
// or an axis jumps (the samples before that one kept).
core::Result sampleLine(const Line& line, const WeldSegment& seg, double n, double h, WeldRobot& robot,
                        std::vector<WeldSample>& samples, const std::function<void()>& tick) {
  const int last = static_cast<int>(n);
  KDL::JntArray seed = line.qa;
  reserveFor(samples, static_cast<std::size_t>(last));  // no reallocation in the loop: `s` below stays valid
  LineBlock block;
  for (int j = 1, b = 1; j <= last; ++j) {
    const int k = (j - 1) % LineBlock::kSize;
    if (k == 0) {  // the next block's frames, solved together
      if (tick && j > 1) tick();
      b = std::min(LineBlock::kSize, last - j + 1);
      for (int m = 0; m < b; ++m) {
        block.u[m] = j + m == last ? 1.0 : seg.profile.position((j + m) * h);
        block.frames[m] = lineFrame(line, seg, j + m, last, block.u[m]);
      }
      ik::solveAllBatch(robot.ik, block.frames, static_cast<std::size_t>(b), block.sets, block.codes);
    }
    const double u = block.u[k];
    if (needsSeed(block.sets[k])) robot.ik.CartToJntAll(block.frames[k], block.sets[k], &seed);
    WeldSample& s = samples.emplace_back();  // filled in place; removed again if the line fails here
    s.segment = line.segment;
    s.t = line.t0 + j * h;
    if (!pickConfiguration(block.sets[k], line.status, robot.axes, seed, s.q)) {
      samples.pop_back();
      return core::Result::failure(core::Outcome::no_solution,
                                   linName(seg) + " leaves configuration Status " + std::to_string(line.status) +
                                       " at " + fmt(100 * u, 1) +
                                       " % of the way (out of reach, a joint limit or a singularity)",
                                   linName(seg));
    }
    for (unsigned i = 0; i < 6; ++i)
      if (std::abs(s.q(i) - seed(i)) > kMaxStepJump) {
        const KDL::JntArray q = s.q;
        samples.pop_back();
        return core::Result::failure(core::Outcome::no_solution,
                                     linName(seg) + ": axis " + robot.axes.names[i] + " jumps " +
                                         fmt((q(i) - seed(i)) / kDeg, 1) + " deg between two samples at " +
                                         fmt(100 * u, 1) + " % of the way (A5 = " + fmt(q(4) / kDeg, 2) +
                                         " deg): the line passes through a singularity",
                                     linName(seg));
      }
    seed = s.q;
  }
  return core::Result::success();
}

// The largest ratio of any axis' speed to its limit and √(acceleration / its limit) over samples [first, end).
double limitRatio(const std::vector<WeldSample>& samples, std::size_t first, const WeldAxes& axes) {
  double ratio = 0;
  for (std::size_t j = first; j < samples.size(); ++j)
    for (unsigned i = 0; i < 6; ++i) {
      const WeldSample& s = samples[j];
      ratio = std::max({ratio, std::abs(s.qd(i)) / axes.v_max[i], std::sqrt(std::abs(s.qdd(i)) / axes.a_max[i])});
    }
  return ratio;
}

}  // namespace

WeldPath startWeldPath(const KDL::JntArray& home) {
  WeldPath p;
  WeldSample s0;
  s0.q = home;
  s0.qd = KDL::JntArray(6);
  s0.qdd = KDL::JntArray(6);
  p.samples.push_back(s0);
  return p;
}

core::Result planPtpMove(WeldPath& path, WeldSegment seg, const KDL::JntArray& qa, const KDL::JntArray& qb,
                         WeldRobot& robot, const WeldCell& cell, const std::function<void()>& tick) {
  const std::size_t first = path.samples.size() - 1;  // the move starts at the last sample
  const int segment_index = static_cast<int>(path.segments.size());
  seg.start_time = path.duration;
  KDL::Frame fa, fb;
  robot.fk.JntToCart(qa, fa);
  robot.fk.JntToCart(qb, fb);
  seg.length_m = core::norm(fb.p - fa.p);
  seg.rotation_rad = detail::rotationAngle(fa.M, fb.M);
  std::vector<double> dq;
  seg.profile = ptpProfile(qa, qb, robot.axes, cell, dq);
  const double n = seg.profile.duration > 0 ? sampleCount(seg.profile.duration, cell.dt, 0) : 0;  // none if no motion
  if (path.samples.size() + n > static_cast<double>(cell.max_samples))
    return tooManySamples(seg, n, static_cast<double>(path.samples.size()) + n, cell);
  const double h = n > 0 ? seg.profile.duration / n : 0;
  reserveFor(path.samples, static_cast<std::size_t>(n));
  for (int j = 1; j <= static_cast<int>(n); ++j) {
    if (tick && j % 4096 == 0) tick();
    const double t = j * h;
    WeldSample s;
    s.segment = segment_index;
    s.t = path.duration + t;
    s.q.resize(6);
    s.qd.resize(6);
    s.qdd.resize(6);
    for (unsigned i = 0; i < 6; ++i) {
      s.q(i) = j == static_cast<int>(n) ? qb(i) : qa(i) + seg.profile.position(t) * dq[i];
      s.qd(i) = seg.profile.velocity(t) * dq[i];
      s.qdd(i) = seg.profile.acceleration(t) * dq[i];
    }
    path.samples.push_back(s);
  }
  if (first == 0 && n > 0)  // the very first sample: at rest, accelerating
    for (unsigned i = 0; i < 6; ++i) path.samples[0].qdd(i) = seg.profile.acceleration(0) * dq[i];
  path.duration += seg.profile.duration;
  path.segments.push_back(seg);
  return core::Result::success();
}

core::Result planLinMove(WeldPath& path, WeldSegment seg, const KDL::JntArray& qa, const KDL::Frame& target,
                         double speed, int status, WeldRobot& robot, const WeldCell& cell,
                         const std::function<void()>& tick) {
  const std::size_t first = path.samples.size() - 1;  // the move starts at the last sample
  Line line;
  line.qa = qa;
  line.fb = target;
  line.status = status;
  line.segment = static_cast<int>(path.segments.size());
  line.t0 = seg.start_time = path.duration;
  robot.fk.JntToCart(qa, line.fa);
  const double geometric_steps = linGeometry(seg, line.fa, line.fb, speed, cell);
  if (seg.rotation_rad > 0) line.axis = rotationAxis(line.fa.M, line.fb.M);
  // Slowed down until every axis is within its speed and acceleration limits.
  bool capped = false;
  for (int round = 0;; ++round) {
    path.samples.resize(first + 1);
    const double n = seg.profile.duration > 0 ? sampleCount(seg.profile.duration, cell.dt, geometric_steps) : 0;
    if (first + n > static_cast<double>(cell.max_samples)) return tooManySamples(seg, n, first + n, cell);
    const double h = n > 0 ? seg.profile.duration / n : 0;
    if (core::Result r = sampleLine(line, seg, n, h, robot, path.samples, tick); !r) return r;
    if (n > 0) differentiate(path.samples, first, static_cast<std::size_t>(n), h);
    const double ratio = limitRatio(path.samples, first, robot.axes);
    if (ratio <= 1) break;
    if (round == kMaxSlowdownRounds || seg.slowdown * ratio > kMaxSlowdown) {
      path.violations.push_back(linName(seg) + " would have to be slowed down " + fmt(seg.slowdown * ratio, 1) +
                                "x to respect the axis limits (at most " + fmt(kMaxSlowdown, 0) +
                                "x): it passes too close to a singularity");
      capped = true;
      break;
    }
    const double factor = ratio * 1.001;
    seg.slowdown *= factor;
    seg.profile = seg.profile.stretched(factor);
  }
  if (!capped && seg.slowdown > 1)
    path.notes.push_back(linName(seg) + " slowed down " + fmt(seg.slowdown, 2) + "x (TCP " +
                         fmt(speed / seg.slowdown * 1000, 1) +
                         " mm/s) to keep every axis within its speed and acceleration limits");
  path.duration += seg.profile.duration;
  path.segments.push_back(seg);
  return core::Result::success();
}

namespace {

// A point reached at qb from the branch \p chosen: its configuration, Turn, singularity bits and errors.
void arrive(WeldPoint& point, const KDL::JntArray& qb, const ik::IkSolution& chosen, WeldRobot& robot) {
  point.q = qb;
  point.status = chosen.status;
  point.turn = conventions::kukaTurn(qb.data.data());
  point.singular = chosen.singular;
  KDL::Frame f;
  robot.fk.JntToCart(qb, f);
  point.fk_error_m = core::norm(f.p - point.target.p);
  point.fk_error_rad = detail::rotationAngle(f.M, point.target.M);
  point.limit_margin_deg = robot.axes.limitMarginDeg(qb);
}

// The samples the path takes at least, before any is made: each move's profile every dt (a LIN move at
// its programmed speed, before any slow-down), the arrivals picked as planWeldPath picks them (a LIN's
// nearest the move's start rather than its last sample: the same branch).
double estimateSamples(const std::vector<WeldPoint>& points, const std::vector<ik::IkSolutionSet>& branches,
                       const WeldProgram& program, int status, WeldRobot& robot, const WeldCell& cell) {
  double total = 1;  // HOME
  KDL::JntArray qa = cell.home;
  for (std::size_t k = 0; k <= points.size(); ++k) {
    const WeldPoint* point = k < points.size() ? &points[k] : nullptr;
    KDL::JntArray qb = cell.home;
    if (point) pickConfiguration(branches[k], status, robot.axes, qa, qb);
    WeldSegment seg;
    double steps = 0;
    if (!point || point->motion == Motion::ptp) {
      std::vector<double> dq;
      seg.profile = ptpProfile(qa, qb, robot.axes, cell, dq);
    } else {
      KDL::Frame fa;
      robot.fk.JntToCart(qa, fa);
      steps = linGeometry(seg, fa, point->target, program.points[k].speed.value_or(program.lin_speed), cell);
    }
    total += seg.profile.duration > 0 ? sampleCount(seg.profile.duration, cell.dt, steps) : 0;
    qa = qb;
  }
  return total;
}

}  // namespace

core::Result planWeldPath(WeldPath& path, std::vector<WeldPoint>& points,
                          const std::vector<ik::IkSolutionSet>& branches, const WeldProgram& program, int status,
                          WeldRobot& robot, const WeldCell& cell,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  const int stops = static_cast<int>(points.size()) + 2;  // HOME, the points, HOME
  const std::size_t moves = points.size() + 1;
  const double estimate = estimateSamples(points, branches, program, status, robot, cell);
  if (estimate > static_cast<double>(cell.max_samples))  // before any sample is made
    return core::Result::failure(core::Outcome::invalid_input,
                                 "the path would have at least " + core::general(estimate, 3) + " samples every " +
                                     core::general(cell.dt, 3) + " s (" + weldEstimate(estimate) + "); " +
                                     raiseCap(cell),
                                 "cell.max_samples");
  KDL::JntArray qa = cell.home;
  std::size_t done = 0;
  std::function<void()> within;  // within a move: the moves done so far again
  if (progress) within = [&progress, &done, moves] { progress(done, moves); };
  for (int k = 0; k + 1 < stops; ++k) {
    if (k > 0 && progress) progress(done = static_cast<std::size_t>(k), moves);
    WeldSegment seg;
    seg.from = k == 0 ? 0 : points[k - 1].index;
    seg.to = k + 1 < stops - 1 ? points[k].index : 0;
    WeldPoint* point = seg.to > 0 ? &points[k] : nullptr;
    seg.motion = point ? point->motion : Motion::ptp;  // HOME moves are PTP
    KDL::JntArray qb = cell.home;
    const ik::IkSolution* chosen = nullptr;
    core::Result r;
    if (seg.motion == Motion::ptp) {
      if (point) pickConfiguration(branches[k], status, robot.axes, qa, qb, &chosen);
      r = planPtpMove(path, seg, qa, qb, robot, cell, within);
    } else {
      const double speed = program.points[k].speed.value_or(program.lin_speed);
      r = planLinMove(path, seg, qa, point->target, speed, status, robot, cell, within);
      if (!r) return r;
      // The arrival: the branch nearest the last sample (the same values, chosen from the point's own set).
      pickConfiguration(branches[k], status, robot.axes, path.samples.back().q, qb, &chosen);
      if (path.segments.back().profile.duration > 0) path.samples.back().q = qb;
    }
    if (!r) return r;
    if (point) arrive(*point, qb, *chosen, robot);
    qa = qb;
  }
  if (progress) progress(moves, moves);
  return core::Result::success();
}

}  // namespace kuka_kdl::task
