// The placement search (placement_search.hpp): the grid's placements shared among worker threads, each
// evaluated by the weld job's stages (runWeldJob's composition, weld_job.cpp) on the worker's own robot,
// with early rejection where a stage already proves the placement rejected and stage 5 screened without
// KDL (screenWeldPath, evaluateWeldPath only where the screen is undecided); then the verdicts reduced in
// grid order exactly as one loop over runWeldJob would.
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/dynamics/revolute_rne.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/task/placement_search.hpp>
#include <kuka_kdl/task/weld_stages.hpp>
#include "wrist_geometry.hpp"
#include "../../core/parallel_for.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace kuka_kdl::task {

namespace {

// Early rejection drops a placement only when a margin is exceeded by more than this (m, or the reach
// ratio): everything nearer the limits is decided by the stages' own numbers.
constexpr double kRejectSlack = 1e-9;
constexpr std::size_t kTask = 4;              // placements a worker takes at a time
constexpr std::size_t kMaxReserve = 1 << 17;  // samples reserved for a path at most (a worker's memory)

// What the search keeps of one placement.
// Why a placement is rejected (PlacementSearchResult::rejected, same order).
enum class Reject : std::uint8_t {
  none,
  out_of_reach,
  configuration,
  shoulder,
  reach_ratio,
  path_limits,
  effort,
  collision
};
constexpr const char* kRejectNames[] = {"out of reach", "no configuration", "shoulder margin", "reach ratio",
                                        "path limits",  "effort limit",     "collision"};

struct Verdict {
  bool accepted = false;
  double score = 0;
  bool capped = false;  // the path was refused by the sample cap (WeldCell::max_samples)
  Reject reason = Reject::none;
};

Verdict rejected(Reject why) {
  return {false, 0, false, why};
}

// The grid's placements in the order of the sequential loop: A, X, Y, Z (Z fastest).
struct GridIndex {
  long na = 0, nx = 0, ny = 0, nz = 0;
  long total() const { return na * nx * ny * nz; }
  KDL::Frame placement(const PlacementGrid& g, long i) const {
    const long iz = i % nz, iy = i / nz % ny, ix = i / (nz * ny) % nx, ia = i / (nz * ny * nx);
    return conventions::fromKukaXyzAbc(
        {g.x_min + ix * g.step, g.y_min + iy * g.step, g.z_min + iz * g.step, g.a_min + ia * g.a_step, 0, 0});
  }
};

// The wrist-centre margins of evaluateWeldPath (weld_evaluate.cpp: the wrist centre of the canonical
// flange; its distance to the A1 axis, and to the A2 axis at θ1 over the arm's length), as tests that
// say "certainly beyond the acceptance limit".
class MarginCheck {
 public:
  MarginCheck(const ik::OpwModel& m, const PlacementGrid& g)
      : geometry_(m), max_ratio_(g.max_reach_ratio), min_distance_(g.min_wrist_axis_distance) {}

  bool tooNearAxis(const KDL::Frame& tcp) const {
    return detail::WristGeometry::axisDistance(geometry_.wristCentre(tcp)) < min_distance_ - kRejectSlack;
  }
  bool tooFar(double q1, const KDL::Frame& tcp) const {
    return geometry_.reachRatio(geometry_.wristCentre(tcp), q1) > max_ratio_ + kRejectSlack;
  }

 private:
  detail::WristGeometry geometry_;
  double max_ratio_, min_distance_;
};

// The axis checks of evaluateWeldPath that need no torques (weld_evaluate.cpp limitViolations: the same
// comparisons on the same values): true when one of them certainly fails.
bool axisViolation(const std::vector<WeldSample>& samples, const WeldAxes& a) {
  for (const WeldSample& s : samples)
    for (unsigned i = 0; i < 6; ++i) {
      if (s.q(i) < a.lower[i] - 1e-9 || s.q(i) > a.upper[i] + 1e-9) return true;
      if (s.qd.rows() == 6 && std::abs(s.qd(i)) > a.v_max[i] * (1 + 1e-6)) return true;
      if (s.qdd.rows() == 6 && std::abs(s.qdd(i)) > a.a_max[i] * (1 + 1e-3)) return true;
    }
  return false;
}

// What one search shares among its workers.
struct SearchContext {
  const KinematicChain& kc;
  const WeldProgram& program;
  const PlacementGrid& g;
  WeldCell cell;  // with the grid's dt
  GridIndex grid;
  std::vector<KDL::Frame> frames;  // the program's task frames
};

// One worker's robot and cell, built once.
struct Worker {
  explicit Worker(const SearchContext& ctx)
      : robot(ctx.kc, ctx.cell),
        margins(robot.ik.model(), ctx.g),
        rne(robot.loaded_chain, core::uprightGravity()),
        c(ctx.cell) {}
  WeldRobot robot;
  MarginCheck margins;
  dynamics::RevoluteRne rne;  // the screen's torques (screenWeldPath)
  WeldCell c;
  std::size_t samples = 0;  // the longest path so far: room reserved for the next one
};

// runWeldJob's stages at placement i, stopped at the first that proves the placement rejected.
Verdict evaluatePlacement(const SearchContext& ctx, Worker& w, long i) {
  WeldRobot& robot = w.robot;
  const MarginCheck& margins = w.margins;
  WeldCell& c = w.c;
  c.placement = ctx.grid.placement(ctx.g, i);
  for (const KDL::Frame& f : ctx.frames)
    if (margins.tooNearAxis(c.placement * f * c.alignment)) return rejected(Reject::shoulder);
  SolvedPoints solved = solveWeldPoints(robot, ctx.program, c);
  if (!solved.result) return rejected(Reject::out_of_reach);
  const ConfigurationChoice choice = chooseConfiguration(solved.branches, robot.axes, c.home, c.status);
  if (!choice.result) return rejected(Reject::configuration);
  KDL::JntArray q;
  for (std::size_t k = 0; k < solved.points.size(); ++k)
    if (pickConfiguration(solved.branches[k], choice.status, robot.axes, c.home, q) &&
        margins.tooFar(q(0), solved.points[k].target))
      return rejected(Reject::reach_ratio);
  WeldPath path = startWeldPath(c.home);
  path.samples.reserve(w.samples);
  const core::Result planned = planWeldPath(path, solved.points, solved.branches, ctx.program, choice.status, robot, c);
  w.samples = std::min(kMaxReserve, std::max(w.samples, path.samples.size()));
  if (!planned) return {false, 0, planned.where == "cell.max_samples", Reject::path_limits};
  if (!path.violations.empty()) return rejected(Reject::path_limits);
  // Stage 5 without KDL where the verdict is clear (the score then bit for bit evaluateWeldPath's); only a
  // path with a number within the screen's slack of a limit is evaluated in full.
  const ScreenedPath screened = screenWeldPath(robot, w.rne, path.samples, path.segments, solved.points,
                                               {ctx.g.max_reach_ratio, ctx.g.min_wrist_axis_distance});
  if (screened.verdict == PathScreen::rejected)
    return rejected(screened.by_torque ? Reject::effort : Reject::path_limits);
  Verdict v{true, std::min(screened.min_limit_margin_deg, screened.min_abs_a5_deg)};
  if (screened.verdict != PathScreen::accepted) {
    if (axisViolation(path.samples, robot.axes)) return rejected(Reject::path_limits);
    const PathEvaluation e = evaluateWeldPath(robot, path.samples, path.segments, solved.points);
    if (!e.violations.empty()) return rejected(Reject::effort);  // the axis checks passed above: a torque
    if (e.max_reach_ratio > ctx.g.max_reach_ratio || e.min_wrist_axis_distance < ctx.g.min_wrist_axis_distance)
      return rejected(Reject::path_limits);
    v.score = std::min(e.min_limit_margin_deg, e.min_abs_a5_deg);
  }
  return v;
}

// The workers asked for, at most kMaxWorkers (each has its own robot and path); 0 = all cores.
unsigned workerCount(unsigned requested) {
  constexpr unsigned kMaxWorkers = 256;
  return std::min(kMaxWorkers, requested == 0 ? std::max(1u, std::thread::hardware_concurrency()) : requested);
}

// Every placement's verdict (grid order) on the library's pool, kTask placements at a time; each worker makes
// its Worker when it takes its first task. Progress on the calling thread; the first exception is rethrown here.
void evaluateAll(const SearchContext& ctx, std::vector<Verdict>& verdicts) {
  const auto total = static_cast<std::size_t>(ctx.grid.total());
  const unsigned threads = workerCount(ctx.g.threads);
  std::vector<std::optional<Worker>> workers(core::detail::parallelWorkers(total, threads, kTask));
  const auto body = [&](std::size_t begin, std::size_t end, unsigned worker) {
    std::optional<Worker>& w = workers[worker];
    if (!w) w.emplace(ctx);
    for (std::size_t i = begin; i < end; ++i) verdicts[i] = evaluatePlacement(ctx, *w, static_cast<long>(i));
  };
  core::detail::ChunkProgress progress;
  if (ctx.g.progress)
    progress = [&ctx](std::size_t done, std::size_t all) {
      ctx.g.progress(static_cast<long>(done), static_cast<long>(all));
    };
  core::detail::parallelFor(total, threads, kTask, body, progress);
}

// A placement's first collision, as the job's summary names it.
std::string collisionDetail(const WeldResult& job) {
  if (!job.collisions.first) return job.result.message;
  const PathContact& c = *job.collisions.first;
  return c.group_a + " and " + c.group_b + " collide at t = " + core::fixed(c.t, 2) + " s (depth " +
         core::general(1000 * -c.distance, 3) + " mm) on move " + std::to_string(c.segment + 1);
}

// The rejected placement that came nearest (PlacementSearchResult::best_rejected) and its numbers, from
// runWeldJob there. \p collided: the first placement found in collision, with its detail.
std::optional<PlacementSearchResult::Rejection> bestRejection(
    const SearchContext& ctx, const std::vector<Verdict>& verdicts,
    const std::optional<std::pair<long, std::string>>& collided) {
  const KinematicChain& kc = ctx.kc;
  if (collided)
    return PlacementSearchResult::Rejection{ctx.grid.placement(ctx.g, collided->first), "collision", collided->second};
  static const Reject kNearestFirst[] = {Reject::effort,        Reject::path_limits, Reject::reach_ratio,
                                         Reject::configuration, Reject::shoulder,    Reject::out_of_reach};
  for (const Reject why : kNearestFirst)
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      if (verdicts[i].accepted || verdicts[i].reason != why) continue;
      WeldCell c = ctx.cell;
      c.placement = ctx.grid.placement(ctx.g, static_cast<long>(i));
      c.collision.reset();
      const WeldResult job = runWeldJob(kc, ctx.program, c);
      std::string detail = !job.violations.empty() ? job.violations.front() : job.result.message;
      if (why == Reject::shoulder)  // the early check: a point's wrist centre (the job does not reject on it)
        detail = "a point's wrist centre is nearer the A1 axis than the grid's " +
                 core::fixed(ctx.g.min_wrist_axis_distance, 3) + " m" +
                 (job.solved() ? " (the path comes within " + core::fixed(job.min_wrist_axis_distance, 3) + " m)"
                               : "; the job there: " + job.result.message);
      else if (why == Reject::reach_ratio)
        detail = "the arm reaches " + core::fixed(100 * job.max_reach_ratio, 1) + " % of its length; the grid allows " +
                 core::fixed(100 * ctx.g.max_reach_ratio, 1) + " %";
      else if (why == Reject::path_limits && job.violations.empty() && job.solved())
        detail = "a margin along the path: the wrist centre " + core::fixed(job.min_wrist_axis_distance, 3) +
                 " m from the A1 axis (at least " + core::fixed(ctx.g.min_wrist_axis_distance, 3) + "), reach " +
                 core::fixed(100 * job.max_reach_ratio, 1) + " % (at most " +
                 core::fixed(100 * ctx.g.max_reach_ratio, 1) + ")";
      return PlacementSearchResult::Rejection{c.placement, kRejectNames[static_cast<std::size_t>(why) - 1], detail};
    }
  return std::nullopt;
}

// invalid_input for a step that is not finite and > 0 (where "grid.step" or "grid.a_step").
core::Result stepsProblem(const PlacementGrid& g) {
  for (const auto& [step, name] : {std::pair{g.step, "step"}, std::pair{g.a_step, "a_step"}})
    if (!(step > 0) || !std::isfinite(step))
      return core::Result::failure(core::Outcome::invalid_input,
                                   std::string("the grid's ") + name + " must be finite and > 0",
                                   std::string("grid.") + name);
  return core::Result::success();
}

}  // namespace

PlacementSearchResult searchPlacement(const KinematicChain& kc, const WeldProgram& program, const WeldCell& cell,
                                      const PlacementGrid& g) {
  PlacementSearchResult best;
  if (core::Result r = stepsProblem(g); !r) {
    best.result = r;
    return best;
  }
  // Counts instead of accumulated floating-point steps, so that the end points are on the grid; in double
  // first, so that a grid too fine meets the cap instead of overflowing.
  const auto count = [](double lo, double hi, double step) {
    return hi < lo ? 0.0 : std::floor((hi - lo) / step + 1e-9) + 1;
  };
  const double counts[4] = {count(g.a_min, g.a_max, g.a_step), count(g.x_min, g.x_max, g.step),
                            count(g.y_min, g.y_max, g.step), count(g.z_min, g.z_max, g.step)};
  const double placements = counts[0] * counts[1] * counts[2] * counts[3];
  if (!(placements <= static_cast<double>(kMaxPlacements))) {
    // Measured: the default grid's 80,325 placements in ~10 s on 2 cores (most rejected early).
    best.result = core::Result::failure(
        core::Outcome::invalid_input,
        "the grid would have " + core::general(placements, 3) + " placements" +
            (std::isfinite(placements) ? " (about " + core::general(placements * 125e-6 / 60, 2) + " min on 2 cores)"
                                       : std::string(" (its bounds are not finite)")) +
            "; at most " + std::to_string(kMaxPlacements) + ": use larger steps or a smaller box",
        "grid");
    return best;
  }
  SearchContext ctx{kc, program, g, cell, {}, {}};
  ctx.cell.dt = g.dt;
  ctx.grid = {static_cast<long>(counts[0]), static_cast<long>(counts[1]), static_cast<long>(counts[2]),
              static_cast<long>(counts[3])};
  best.evaluated = ctx.grid.total();
  // A chain, program or cell that fails runWeldJob's first checks fails it at every placement.
  if (!validateWeldJob(kc, program, ctx.cell) || !WeldRobot(kc, ctx.cell).check()) return best;
  for (const Eigen::Matrix4d& f : composeFrames(program)) ctx.frames.push_back(core::toKdl(f));
  std::vector<Verdict> verdicts(static_cast<std::size_t>(best.evaluated));
  evaluateAll(ctx, verdicts);
  for (long i = 0; i < best.evaluated; ++i)  // a path too long for the cap at some placement: say so
    if (verdicts[static_cast<std::size_t>(i)].capped) {
      best.result = core::Result::failure(core::Outcome::invalid_input,
                                          "the job's path at placement " + std::to_string(i) +
                                              " has more samples "
                                              "than the cap (WeldCell::max_samples = " +
                                              std::to_string(cell.max_samples) + ") at the grid's dt of " +
                                              core::general(g.dt, 3) + " s: raise dt or the cap",
                                          "cell.max_samples");
      return best;
    }
  // The sequential loop's choice: the largest score, the first in grid order among equal ones. With a collision
  // model, the candidates are run in that order with stage 6 until one is collision-free.
  std::vector<long> counts_by_reason(std::size(kRejectNames), 0), candidates;
  for (long i = 0; i < best.evaluated; ++i) {
    const Verdict& v = verdicts[static_cast<std::size_t>(i)];
    if (v.accepted) candidates.push_back(i);
    if (!v.accepted && v.reason != Reject::none) ++counts_by_reason[static_cast<std::size_t>(v.reason) - 1];
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](long a, long b) {
    return verdicts[static_cast<std::size_t>(a)].score > verdicts[static_cast<std::size_t>(b)].score;
  });
  best.accepted = static_cast<long>(candidates.size());
  std::optional<std::pair<long, std::string>> collided;  // the first placement found in collision, and why
  for (const long i : candidates) {
    WeldCell c = ctx.cell;
    c.placement = ctx.grid.placement(g, i);
    WeldResult job = runWeldJob(kc, program, c);
    if (job.collisions.first || (c.collision && !job.result && job.result.outcome == core::Outcome::invalid_input)) {
      ++counts_by_reason[static_cast<std::size_t>(Reject::collision) - 1];
      --best.accepted;
      if (!collided) collided.emplace(i, collisionDetail(job));
      continue;
    }
    best.placement = c.placement;
    best.score = verdicts[static_cast<std::size_t>(i)].score;
    best.job = std::move(job);
    best.result = core::Result::success();
    break;
  }
  for (std::size_t r = 0; r < counts_by_reason.size(); ++r)
    best.rejected.emplace_back(kRejectNames[r], counts_by_reason[r]);
  if (!best.found()) best.best_rejected = bestRejection(ctx, verdicts, collided);
  return best;
}

}  // namespace kuka_kdl::task
