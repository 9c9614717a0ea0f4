/// \file
/// \brief The weld job's stages (kuka_kdl::task), each a function with its own inputs and outputs, so
///        that each can be run and tested alone. runWeldJob() is their composition:
///
///   validateWeldJob (validateWeldCell)   the chain, the program and every cell field; where names the bad one
///   WeldRobot                            the TCP chain, the loaded chain, the axis limits, IK and FK, built once
///   solveWeldPoints                      targets of every point, all IK branches; the points out of reach named
///   chooseConfiguration                  one KUKA Status for all points (the largest margins, or the asked one)
///   planWeldPath                         HOME -> points -> HOME: planPtpMove, planLinMove (slow-down loop)
///   evaluateWeldPath                     RNE torques with the payload, joint usage, violations, margins
///   (screenWeldPath                      stage 5's verdict for the placement search, where it is clear)
///   weldCollisionModel, checkWeldCollisions  stage 6 (with cell.collision): every sample against the cell
///
/// Outcomes (core::Result): invalid_input for a bad chain, program or cell; no_solution when well-formed
/// but not solvable; the path stages return ok even when a limit is exceeded (the violations are listed,
/// and runWeldJob then gives limits_exceeded).
#pragma once

#include <kuka_kdl/core/result.hpp>
#include <kuka_kdl/dynamics/revolute_rne.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/task/weld_job.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace kuka_kdl::task {

/// \brief Stage 1a: every field of \p cell. ok, or invalid_input with where = "cell.<field>" (payload,
///        payload_cog, dt, ptp_override, ramp_time, lin_acceleration, ori_speed, ori_acceleration, home,
///        status; checked in this order, the first bad one reported) and the message
///        "invalid cell: <field> <requirement>", e.g. "invalid cell: dt must be in (0, 1] s".
///        Requirements: payload finite >= 0 (kg), payload_cog finite, dt in (0, 1] s, ptp_override in
///        [0.01, 1] (KUKA $VEL_AXIS 1 to 100 %), ramp_time, lin_acceleration, ori_speed and ori_acceleration
///        finite > 0, home 6 finite axis values, status -1 (automatic) or 0..7.
core::Result validateWeldCell(const WeldCell& cell);

/// \brief The cell's fields checked as the one above does, with the message
///        naming a field as the caller sets it: a field of \p field_names ("dt" -> "--dt") is written as
///        its name there ("--dt must be in (0, 1] s"), any other as "invalid cell: <field> <requirement>".
///        \c where is "cell.<field>" either way.
core::Result validateWeldCell(const WeldCell& cell, const std::map<std::string, std::string>& field_names);

/// \brief Stage 1: the chain (6 joints, each with a finite positive speed limit; where = "chain" or
///        "joint '<name>'"), the program (at least one point; where = "program") and the cell
///        (validateWeldCell). ok or invalid_input. Whether the chain is OPW-class is WeldRobot's check.
core::Result validateWeldJob(const KinematicChain& flange_chain, const WeldProgram& program, const WeldCell& cell);

/// \brief The axis limits the stages check: per axis, position range (±inf when unlimited), speed,
///        acceleration (speed / cell.ramp_time) and effort.
struct WeldAxes {
  std::vector<std::string> names;
  std::vector<double> lower, upper, v_max, a_max, effort;
  /// The smallest distance of any axis of \p q to its position limits (deg).
  double limitMarginDeg(const KDL::JntArray& q) const;
};

/// \brief The axis limits of \p flange_chain (6 joints) with the acceleration limits of \p cell.
WeldAxes weldAxes(const KinematicChain& flange_chain, const WeldCell& cell);

/// \brief The robot as the stages use it, built once from a validated chain and cell. Not copyable (the
///        solvers refer to its chains). \c check() is invalid_input (where "chain") when the chain is
///        not OPW-class.
struct WeldRobot {
  WeldRobot(const KinematicChain& flange_chain, const WeldCell& cell);
  WeldRobot(const WeldRobot&) = delete;
  WeldRobot& operator=(const WeldRobot&) = delete;

  core::Result check() const;

  KDL::Chain tcp_chain;     ///< base_link -> flange -> TCP (cell.tool)
  KDL::Chain loaded_chain;  ///< base_link -> flange plus the payload (dynamics::withPayload), for RNE
  WeldAxes axes;
  ChainIkSolverPos_OPW ik;             ///< on tcp_chain, with the URDF limits
  KDL::ChainFkSolverPos_recursive fk;  ///< on tcp_chain
};

/// \brief Stage 2's output: the points with their targets and paper checks, and every IK branch of each.
struct SolvedPoints {
  core::Result result;  ///< no_solution (where = the first point out of reach) naming every point out of reach
  std::vector<WeldPoint> points;            ///< index, motion, task frame, paper check, target (always set)
  std::vector<ik::IkSolutionSet> branches;  ///< per point (CartToJntAll)
};

/// \brief Stage 2: composes the frames of \p program, checks them against the paper, places them
///        (cell.placement · frame · cell.alignment) and solves every branch of every point.
SolvedPoints solveWeldPoints(WeldRobot& robot, const WeldProgram& program, const WeldCell& cell);

/// \brief The branch of \p set with \p status (valid, in limits), each joint the 2π variant inside its
///        limits nearest \p prev; false when \p set has none. \p chosen (may be null) gets that branch.
bool pickConfiguration(const ik::IkSolutionSet& set, int status, const WeldAxes& axes, const KDL::JntArray& prev,
                       KDL::JntArray& q, const ik::IkSolution** chosen = nullptr);

/// \brief Stage 3's output.
struct ConfigurationChoice {
  core::Result result;  ///< no_solution: no Status reaches every point (where "program"), or the asked one does not
                        ///< (where "cell.status")
  int status = -1;      ///< the Status used for every point
  std::vector<int> feasible;  ///< every Status that reaches all points inside the limits
};

/// \brief Stage 3: one configuration (KUKA Status) for all points. \p requested_status < 0: the feasible
///        one whose worst point (walked from \p home, each point nearest the previous) is farthest from
///        the joint limits and the wrist singularity (min of limit margin and |A5|, deg; ties: the lower
///        Status); otherwise \p requested_status if feasible.
ConfigurationChoice chooseConfiguration(const std::vector<ik::IkSolutionSet>& branches, const WeldAxes& axes,
                                        const KDL::JntArray& home, int requested_status);

/// \brief The path as the motion stages build it: the moves, the samples (the first is HOME at rest; each
///        move starts at the last sample), notes (LIN moves slowed down) and violations (a LIN that cannot
///        be slowed enough).
struct WeldPath {
  std::vector<WeldSegment> segments;
  std::vector<WeldSample> samples;
  std::vector<std::string> notes, violations;
  double duration = 0;  ///< s, the end of the last move
};

/// \brief A path with one sample, at rest at \p home.
WeldPath startWeldPath(const KDL::JntArray& home);

/// \brief Stage 4a: a PTP move from the last sample of \p path (joint values \p qa) to \p qb, every axis
///        synchronised (trapezoids at cell.ptp_override of the speed limits), sampled every cell.dt or
///        less. \p move gives from, to and motion; its profile, start time, length and rotation are set
///        here, and it is appended with its samples. invalid_input (where "cell.max_samples") when the path
///        would exceed cell.max_samples. \p tick, if given, is called every few thousand samples (an exception
///        from it propagates: the move is then incomplete).
core::Result planPtpMove(WeldPath& path, WeldSegment move, const KDL::JntArray& qa, const KDL::JntArray& qb,
                         WeldRobot& robot, const WeldCell& cell, const std::function<void()>& tick = {});

/// \brief Stage 4b: a LIN move from the last sample of \p path (joint values \p qa) to the TCP frame \p target:
///        a straight TCP line and a rotation about one axis on one path parameter, IK at every sample
///        (at most 1 mm and 1° apart) in configuration \p status; at \p speed (m/s) and the cell's LIN
///        accelerations, then slowed down (at most 6 rounds, at most 100x) until every axis is within its
///        speed and acceleration limits. A move slowed adds a note; one that cannot be slowed enough a
///        violation (the move is kept). no_solution (where = the move, "LIN point 3 -> point 4") when the
///        line leaves the configuration or an axis jumps (a singularity); invalid_input (where
///        "cell.max_samples") for more samples than cell.max_samples (a move slowed down). The last sample is at \p
///        target; the caller picks the arrival branch. \p tick as planPtpMove's (every 64 samples).
core::Result planLinMove(WeldPath& path, WeldSegment move, const KDL::JntArray& qa, const KDL::Frame& target,
                         double speed, int status, WeldRobot& robot, const WeldCell& cell,
                         const std::function<void()>& tick = {});

/// \brief Stage 4: the moves HOME -> 1 -> ... -> N -> HOME (planPtpMove, planLinMove) in configuration
///        \p status; fills each point's q, status, turn, singularity bits, FK errors and limit margin. Each
///        point's joint values are the branch of \p status whose 2π variant of every axis continues the
///        motion arriving there: nearest the previous point after a PTP, nearest the last sample of a LIN.
///        First, before any sample: invalid_input (where "cell.max_samples", the message with the estimate
///        of samples, memory and time) when the moves at their programmed speeds already need more than
///        cell.max_samples samples. \p progress, if given, is called with the moves planned and their number (points +
///        1), between the moves and within each as its tick; an exception from it propagates (the path incomplete).
core::Result planWeldPath(WeldPath& path, std::vector<WeldPoint>& points,
                          const std::vector<ik::IkSolutionSet>& branches, const WeldProgram& program, int status,
                          WeldRobot& robot, const WeldCell& cell,
                          const std::function<void(std::size_t moves_done, std::size_t moves)>& progress = {});

/// \brief Stage 5's output.
struct PathEvaluation {
  std::vector<JointUsage> joints;
  std::vector<std::string> violations;  ///< axis ranges, speeds, accelerations, torques, non-finite values
  double min_limit_margin_deg = 0;
  double min_abs_a5_deg = 0;
  double min_wrist_axis_distance = 0;
  double max_reach_ratio = 0;
};

/// \brief Stage 5: torques of every sample by KDL's RNE on robot.loaded_chain with core::uprightGravity()
///        (sets each sample's tau and tcp), the use of every axis against its limits, and the margins:
///        axis limits along the whole path; |A5|, wrist centre to the A1 axis and reach at the points and
///        along LIN moves. \p progress, if given, is called with the samples done and their number every
///        few hundred samples; an exception from it propagates.
PathEvaluation evaluateWeldPath(WeldRobot& robot, std::vector<WeldSample>& samples,
                                const std::vector<WeldSegment>& segments, const std::vector<WeldPoint>& points,
                                const std::function<void(std::size_t done, std::size_t total)>& progress = {});

/// \brief The collision shape a program's `object:` or `tool_shape:` line declares (a mesh read from its file).
/// \throws std::invalid_argument for an unknown shape or the wrong number of sizes, collision::CollisionError
///         for a mesh that cannot be read.
collision::Geometry cellGeometry(const CellShape& shape);

/// \brief The cell's collision model for a job: cell.collision (the robot) with \p program's tool shapes on
///        \p tool_link and its objects (frame=workpiece ones placed by cell.placement), and the matrix: cell.acm,
///        the adjacent pairs, the program's allow_collision pairs. invalid_input (where names the program line
///        or "cell.collision") for a mesh that cannot be read, a name used twice, an allowed pair naming no group.
core::Result weldCollisionModel(const WeldProgram& program, const WeldCell& cell, const std::string& tool_link,
                                collision::CollisionModel& model, collision::AllowedCollisionMatrix& acm);

/// \brief Stage 6: every sample of the path checked against \p model with \p acm (on \p threads, 0: all cores),
///        the first sample in collision and, with Query::distance, the least clearance with where it is.
PathCollisions checkWeldCollisions(const collision::CollisionModel& model, const collision::AllowedCollisionMatrix& acm,
                                   const KinematicChain& chain, const std::vector<WeldSample>& samples,
                                   unsigned threads = 0, collision::Query query = collision::Query::distance);

/// \brief The acceptance limits of a path's wrist margins (PlacementGrid's).
struct PathLimits {
  double max_reach_ratio = 0.85;
  double min_wrist_axis_distance = 0.3;  ///< m
};

/// \brief screenWeldPath's verdict.
enum class PathScreen { undecided, accepted, rejected };

struct ScreenedPath {
  PathScreen verdict = PathScreen::undecided;
  double min_limit_margin_deg = 0;  ///< when accepted: evaluateWeldPath's, bit for bit
  double min_abs_a5_deg = 0;        ///< when accepted: evaluateWeldPath's, bit for bit
  bool by_torque = false;           ///< when rejected: by an effort limit (every other check passed)
};

/// \brief Stage 5 as the placement search asks it, without KDL where the answer is clear: whether
///        evaluateWeldPath would find no violation and margins within \p limits (max_reach_ratio <= the
///        limit, min_wrist_axis_distance >= the limit). The torques come from \p rne (on robot.loaded_chain
///        with core::uprightGravity()) and the wrist centres along LIN moves from the OPW closed form,
///        not from KDL's RNE and FK; so accepted and rejected are given only when every fast number is
///        farther from its limit than a slack (1e-6 of an effort limit; 1e-6 m or of the reach ratio),
///        and undecided otherwise (also for samples without speeds, or an \p rne that is not ok()): the
///        caller then runs evaluateWeldPath. The axis ranges, speeds, accelerations, the margins at the
///        points and the score (min_limit_margin_deg, min_abs_a5_deg) are evaluateWeldPath's own
///        comparisons on the same numbers. Leaves the samples as they are (no tau, no tcp).
ScreenedPath screenWeldPath(const WeldRobot& robot, const dynamics::RevoluteRne& rne,
                            const std::vector<WeldSample>& samples, const std::vector<WeldSegment>& segments,
                            const std::vector<WeldPoint>& points, const PathLimits& limits);

}  // namespace kuka_kdl::task
