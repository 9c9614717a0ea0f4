/// \file
/// \brief A welding program run on a robot: the workpiece placed in the robot's workspace, a torch as
///        the tool, closed-form IK of every point in one configuration, PTP and LIN motion under the
///        axis limits, the torques along the path by KDL's RNE, and every limit checked.
///
/// Frames: the program's frames are task frames on the workpiece (z the surface normal). The torch's tool centre point
/// (TCP) frame follows KUKA's convention (its x axis is the working direction, out of the torch); on each task frame it
/// is turned by \c WeldCell::alignment, Rot(y, 90°) by default, so that the torch points into the work (x_TCP =
/// −z_task). The robot sees base_link (KUKA $ROBROOT) → workpiece (\c placement, KUKA BASE) → task frame → TCP; and
/// flange → TCP (\c tool, KUKA TOOL).
#pragma once

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/result.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/task/motion_profile.hpp>
#include <kuka_kdl/task/weld_program.hpp>

#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kuka_kdl::task {

/// \brief Everything about the cell that the paper does not give. Defaults: see defaultWeldCell().
struct WeldCell {
  KDL::Frame placement;           ///< the workpiece (task) frame in base_link (KUKA BASE data)
  KDL::Frame tool;                ///< the TCP in the flange frame (KUKA TOOL data)
  KDL::Frame alignment;           ///< the TCP frame relative to each task frame
  double payload = 0;             ///< kg: the torch with its cable (RNE load at the flange)
  KDL::Vector payload_cog;        ///< in the flange frame (m)
  KDL::JntArray home;             ///< start and end of the job (rad)
  double ptp_override = 1;        ///< PTP speed as a fraction of the axis speed limits (KUKA $VEL_AXIS)
  double ramp_time = 0.5;         ///< axis acceleration limit = speed limit / ramp_time (ASSUMED; urdf/README.md)
  double lin_acceleration = 1.0;  ///< LIN path acceleration (m/s²)
  double ori_speed = 1.0;         ///< LIN orientation speed (rad/s)
  double ori_acceleration = 2.0;  ///< LIN orientation acceleration (rad/s²)
  double dt = 0.01;               ///< sample period of the path (s)
  int status = -1;                ///< KUKA Status for every point; −1: the one with the largest margins
  /// The most path samples the job may take (its duration / dt, checked before the path is sampled, and
  /// again for each move as it is slowed down): more is refused (invalid_input, where
  /// "cell.max_samples", the message with the estimate of samples, memory and time and how to raise this
  /// cap). The default, 800,000, is about 1.8 GB and 20 s with the CLI's files (~2.2 KB and ~22 µs a
  /// sample); the paper program has 6,236 samples at the default dt, 623,000 at dt = 0.1 ms.
  std::size_t max_samples = 800000;
  /// The robot's collision model (its links' <collision> shapes; collision/collision_model.hpp). Null: the job
  /// checks no collision. The program's tool shapes (on the chain's tip link) and objects are added to it.
  std::shared_ptr<const collision::CollisionModel> collision;
  /// Robot pairs that are not checked besides the adjacent links and the program's allow_collision pairs (an
  /// SRDF's matrix, say).
  collision::AllowedCollisionMatrix acm;
};

/// \brief The documented default cell (docs/welding.md): the placement chosen for reach with
///        margin, a 22° bent MIG torch, HOME = {0, −90, 90, 0, 0, 0}°.
WeldCell defaultWeldCell();

/// \brief defaultWeldCell() with a HOME for \p chain: KUKA's {0, −90, 90, 0, 0, 0}° when the chain's joints are
///        KUKA axes (conventions::kukaAxisProblem) and it is inside their limits; otherwise every axis at 0, or
///        at the middle of its range where 0 is outside it (docs/welding.md#your-own-arm).
WeldCell defaultWeldCell(const KinematicChain& chain);

/// \brief The fields \p robot sets (tool, placement, payload and its centre of mass, HOME from degrees) written
///        into \p cell; the others are left as they are. invalid_input (where "cell.home", \p cell.home left as
///        it was) for a home: line whose number of values is not \p chain's joints: "SOURCE:LINE: home: 5 values
///        for the 6 joints of base_link -> flange".
core::Result applyCellRobot(const CellRobot& robot, const KinematicChain& chain, WeldCell& cell);

/// \brief KUKA's HOME {0, −90, 90, 0, 0, 0}° (rad).
KDL::JntArray kukaHome();

/// \brief One program point, solved.
struct WeldPoint {
  int index = 0;
  Motion motion = Motion::ptp;
  Eigen::Matrix4d task_frame = Eigen::Matrix4d::Identity();  ///< composed, in the task frame
  PaperCheck paper;
  KDL::Frame target;  ///< the TCP in base_link
  KDL::JntArray q;    ///< the joint solution (rad)
  std::uint8_t status = 0, turn = 0;
  unsigned singular = 0;        ///< IK singularity bits
  double fk_error_m = 0;        ///< |FK(q) − target| position
  double fk_error_rad = 0;      ///< orientation
  double limit_margin_deg = 0;  ///< smallest distance of any axis to its limit
};

/// \brief One motion between two consecutive stops (HOME, the points, HOME).
struct WeldSegment {
  int from = 0, to = 0;  ///< point indices; 0 is HOME
  Motion motion = Motion::ptp;
  TrapezoidProfile profile;
  double start_time = 0;
  double slowdown = 1;      ///< LIN: how much the programmed speed was reduced to respect the axis limits
  double length_m = 0;      ///< TCP path length (LIN: the straight line)
  double rotation_rad = 0;  ///< TCP orientation change
};

struct WeldSample {
  double t = 0;
  int segment = 0;
  KDL::JntArray q, qd, qdd, tau;
  KDL::Frame tcp;  ///< FK of q, in base_link
};

/// \brief One pair at one path sample.
struct PathContact {
  std::size_t sample = 0;  ///< index into WeldResult::samples
  double t = 0;            ///< s
  int segment = 0;         ///< index into WeldResult::segments
  std::string group_a, group_b;
  double distance = 0;  ///< m; < 0: the penetration depth
  KDL::Vector point;    ///< a closest (or contact) point, base_link
};

/// \brief The collision check of the whole path (every sample: self-collision with the matrix, robot and torch
///        against the cell objects).
struct PathCollisions {
  bool checked = false;                  ///< WeldCell::collision was set
  std::size_t pairs = 0;                 ///< group pairs checked per sample
  std::size_t samples = 0;               ///< samples checked
  std::size_t colliding = 0;             ///< samples in collision
  std::optional<PathContact> first;      ///< the first sample in collision, with its first pair
  std::optional<PathContact> clearance;  ///< the least signed distance of the path, where it is
  std::vector<std::string> objects;      ///< the cell objects checked
  std::vector<std::string> tool;         ///< the tool shapes checked
  /// Per sample (when checked): its least signed distance (m; +inf if no pair is checked) and the first pair
  /// in collision as an index into \c pair_names (−1: none).
  std::vector<double> sample_clearance;
  std::vector<int> sample_collision;
  std::vector<std::pair<std::string, std::string>> pair_names;  ///< the pairs sample_collision names
};

struct JointUsage {
  std::string name;
  double lower = 0, upper = 0, min_q = 0, max_q = 0;  ///< rad
  double velocity_limit = 0, max_abs_qd = 0;          ///< rad/s
  double acceleration_limit = 0, max_abs_qdd = 0;     ///< rad/s²
  double effort_limit = 0, max_abs_tau = 0;           ///< N·m
};

/// \brief The job's outcome and everything it computed. \c result.outcome is
///   - ok: solved, and no limit violated along the path;
///   - limits_exceeded: solved (every point reached, the whole path sampled, torques computed), but
///     \c violations lists limits exceeded along it; \c result.message says how many, \c where is empty;
///   - no_solution: well-formed, but a point is out of reach, no single Status reaches every point in the
///     limits, or a LIN move leaves the configuration or passes a singularity (\c where names the point
///     or the move); the fields after the failing stage are incomplete;
///   - invalid_input: the chain (not 6 axes, not OPW-class, a joint without a speed limit), the program
///     (no points) or a cell field (validateWeldCell(), \c where = "cell.<field>"), or a path of more
///     samples than cell.max_samples (\c where = "cell.max_samples").
struct WeldResult {
  core::Result result;  ///< outcome, message (empty when ok) and where (weld_stages.hpp)
  /// Every point solved and the whole path sampled: ok or limits_exceeded (the CLI writes the files).
  bool solved() const noexcept {
    return result.outcome == core::Outcome::ok || result.outcome == core::Outcome::limits_exceeded;
  }
  std::vector<std::string> violations;  ///< limits exceeded along the path (the job still ran)
                                        ///< (a LIN move that cannot be slowed enough is one)
  std::vector<std::string> notes;       ///< e.g. LIN moves slowed to respect the axis limits
  std::vector<WeldPoint> points;
  std::vector<WeldSegment> segments;
  std::vector<WeldSample> samples;
  std::vector<JointUsage> joints;
  int status = -1;                     ///< the configuration used for every point
  std::vector<int> feasible_statuses;  ///< every Status that reaches all points in limits
  double min_limit_margin_deg = 0;     ///< along the whole path
  double min_abs_a5_deg = 0;           ///< at the points and along LIN moves (wrist singularity)
  double min_wrist_axis_distance = 0;  ///< wrist centre to the A1 axis (m), along the path
  double max_reach_ratio = 0;          ///< A2-to-wrist distance / its maximum, along the path
  double duration = 0;                 ///< s
  PathCollisions collisions;           ///< with WeldCell::collision: every sample checked
};

/// \brief Runs \p program on \p flange_chain (base_link → flange, OPW-class, with the URDF limits).
///        Never throws for a bad program or cell: \c result says why (see WeldResult). The composition
///        of the stages of weld_stages.hpp: validateWeldJob, solveWeldPoints, chooseConfiguration,
///        planWeldPath (planPtpMove, planLinMove), evaluateWeldPath.
/// \p progress, if given, is called on the calling thread with the work done and its total at least every
///        ~50 ms of work; an exception from it stops the job and is rethrown (Python's Ctrl-C).
WeldResult runWeldJob(const KinematicChain& flange_chain, const WeldProgram& program, const WeldCell& cell,
                      const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace kuka_kdl::task
