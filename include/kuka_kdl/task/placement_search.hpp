/// \file
/// \brief Where to put the workpiece: a grid search over KUKA BASE placements (X, Y, Z and a turn A
///        about the vertical) for the one that gives a weld job the largest margins — how the default
///        placement of defaultWeldCell() was chosen, so that the choice can be rerun and questioned.
#pragma once

#include <kuka_kdl/task/weld_job.hpp>

#include <functional>
#include <optional>
#include <string>

namespace kuka_kdl::task {

/// \brief The grid (mm, deg, inclusive) and the acceptance limits. Defaults: the search of docs/welding.md.
struct PlacementGrid {
  double x_min = 700, x_max = 1700, y_min = -2100, y_max = -900, z_min = -1300, z_max = -500, step = 50;
  double a_min = 0, a_max = 120, a_step = 15;
  double max_reach_ratio = 0.85;         ///< reject placements that stretch the arm further
  double min_wrist_axis_distance = 0.3;  ///< m; reject placements nearer the shoulder singularity
  double dt = 0.05;                      ///< sample period of the evaluated jobs (s)
  unsigned threads = 0;  ///< worker threads (at most 256); 0 = all cores; the result does not depend on it
  /// Called on the calling thread now and then (about every 1 % of the placements, and once at the end)
  /// with the number of placements done; may be empty.
  std::function<void(long done, long total)> progress;
};

/// Most placements a grid may have (each a weld job, ~125 µs on average on 2 cores: about 20 minutes;
/// a verdict of 24 bytes each is kept): a finer grid is invalid_input with the estimate (where "grid").
inline constexpr long kMaxPlacements = 10'000'000;

struct PlacementSearchResult {
  /// ok: a placement was accepted (placement, score, job); no_solution: none of the grid's (where
  /// "grid"); invalid_input: a step that is not finite and > 0 (where "grid.step" or "grid.a_step"), more
  /// than kMaxPlacements (where "grid"), a job whose path at the grid's dt exceeds the cell's sample cap
  /// at some placement (where "cell.max_samples").
  core::Result result =
      core::Result::failure(core::Outcome::no_solution, "no placement of the grid is accepted", "grid");
  bool found() const noexcept { return result.ok(); }
  KDL::Frame placement;
  double score = 0;  ///< min(limit margin along the path, |A5| at the points and LIN moves), deg
  WeldResult job;    ///< the job at the best placement (with the grid's dt)
  long evaluated = 0;
  long accepted = 0;  ///< the placements within every limit and margin (less those found in collision)
  /// The placements rejected, per reason, in this order (every placement is accepted or in one of them):
  /// "out of reach" (a point has no IK solution), "no configuration" (no single Status reaches every point in
  /// the limits), "shoulder margin" (a wrist centre nearer the A1 axis than the grid's limit), "reach ratio"
  /// (the arm stretched beyond the grid's limit), "path limits" (an axis range, speed or acceleration
  /// exceeded along the path, or a margin there), "effort limit" (a torque beyond its joint's effort limit, every
  /// other check passed), "collision" (with cell.collision: the placements that pass
  /// every limit are run with stage 6 in score order until one is collision-free; the ones found in collision
  /// are counted here and not in \c accepted, the ones after the chosen one are not checked).
  std::vector<std::pair<std::string, long>> rejected;
  /// \brief A rejected placement and why, with the numbers that decide.
  struct Rejection {
    KDL::Frame placement;
    std::string reason;  ///< one of \c rejected's reasons
    std::string detail;  ///< e.g. "axis joint_2 leaves its range [...]: reaches ..., 0.0286 deg below its lower limit"
  };
  /// When none is accepted (and the grid was searched): the rejected placement that came nearest, by the latest
  /// of these that it passed — collision (every limit respected), effort limit, path limits, reach ratio, no
  /// configuration, shoulder margin, out of reach — the first in grid order among those, its detail from runWeldJob
  /// there.
  std::optional<Rejection> best_rejected;
};

/// \brief Evaluates runWeldJob at every grid placement (B = C = 0) with \p cell otherwise, and returns
///        the accepted one with the largest score; ties keep the first in the order A, X, Y, Z.
/// \note The placements are shared among grid.threads workers, each with its own robot; a placement that
///       is certainly rejected is dropped at the first stage that proves it (a point nearer the A1 axis
///       than the limit, a reach ratio beyond it, an axis range, speed or acceleration exceeded before
///       the torques are computed); a planned path is judged by screenWeldPath (torques and wrist centres
///       without KDL, clear verdicts only) and by evaluateWeldPath where the screen leaves it undecided.
///       The result (placement, score, job, counts) is that of runWeldJob at every placement in grid
///       order, whatever the number of threads.
PlacementSearchResult searchPlacement(const KinematicChain& flange_chain, const WeldProgram& program,
                                      const WeldCell& cell, const PlacementGrid& grid = {});

}  // namespace kuka_kdl::task
