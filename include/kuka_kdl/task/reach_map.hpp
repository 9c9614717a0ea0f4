/// \file
/// \brief The reachability map of an arm: a voxel grid over its work envelope, a set of tool
///        orientations at every voxel centre, and per voxel the fraction of them reached inside the joint
///        limits and the best manipulability, solved in bulk (ik::solveAllBatch on all cores). The study a
///        cell designer runs first; docs/reach.md has the sampling, the definitions and the checks.
#pragma once

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/result.hpp>
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/opw_model.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/task/report_header.hpp>

#include <kdl/frames.hpp>

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kuka_kdl::task {

/// \brief What a voxel centre stands for.
enum class ReachPoint {
  tip,           ///< the chain's tip frame origin (the TCP: flange, tool0, ...)
  wrist_centre,  ///< the wrist centre (the point of KUKA's work-envelope drawings); the tip follows from it
};

/// \brief An axis-aligned box in the chain's base frame (m).
struct ReachBox {
  KDL::Vector min, max;
};

/// \brief What the map samples.
struct ReachOptions {
  double resolution = 0.1;  ///< voxel edge (m); voxel centres at integer multiples of it
  /// Tool orientations: the tip frame's z axis on a Fibonacci sphere of \c directions points, each
  /// turned about that axis by \c turns equal steps of 360°/turns (docs/reach.md "Sampling").
  unsigned directions = 32;
  unsigned turns = 4;
  std::optional<KDL::Rotation> orientation;  ///< one fixed tip orientation instead of the sampling
  ReachPoint point = ReachPoint::tip;
  std::optional<ReachBox> region;  ///< only this box (clipped to the envelope); default: the whole envelope
  unsigned threads = 0;            ///< ik::BatchOptions::threads (0 = all cores)
  /// The most IK targets (candidate voxels × orientations) the map may solve, checked before any work
  /// (before the grid is allocated): more is refused (invalid_input, where "max_targets") with the
  /// estimate (targets, time at ~4 million targets/s on two cores, memory) and how to raise this cap.
  /// The default, 10⁹, is about 4 minutes on two cores (the default map solves 2.7 million).
  std::size_t max_targets = 1000000000;
  /// Called on the calling thread with the targets done and the total; may be empty. An exception from
  /// it cancels the map: computeReachMap rethrows it (ik::BatchOptions::progress).
  std::function<void(std::size_t done, std::size_t total)> progress;
  /// With a collision model (the chain's robot, with any cell objects added): a solution counts as reached only
  /// if its state is collision-free (the model's pairs that \c acm leaves checked: self-collision, and the
  /// robot against the objects, e.g. a floor). Null: collisions are not checked (the default).
  std::shared_ptr<const collision::CollisionModel> collision;
  collision::AllowedCollisionMatrix acm;
};

/// \brief What the OPW geometry alone says (m, m³), measured on the chain (ik::extractOpwModel).
struct ReachGeometry {
  double envelope_radius = 0;      ///< c2 + √(c3² + a2²): the wrist centre's largest distance from the A2 axis
  double inner_radius = 0;         ///< |c2 − √(c3² + a2²)|: its smallest (the folded arm)
  double inner_radius_limits = 0;  ///< its smallest with A3 inside its limits (the arm folds only so far)
  double wrist_reach = 0;      ///< √((|a1| + envelope_radius)² + b²): the wrist centre's largest distance from A1
  double hole_radius = 0;      ///< |b|: no wrist centre is nearer the A1 axis
  double shoulder_radius = 0;  ///< √(a1² + b²): the foot of the A2 axis on the arm's plane turns on this circle...
  double shoulder_height = 0;  ///< ...at this height c1 above the canonical base frame (whose z is the A1 axis)
  KDL::Vector a1_point, a1_direction;  ///< the A1 axis (canonical z) in the chain base frame
  KDL::Vector wrist_at_zero;           ///< the wrist centre at all joints 0, chain base frame
  double tip_offset = 0;               ///< the tip's constant distance from the wrist centre
  double max_manipulability = 0;       ///< the largest |det J| without joint limits (the normalisation)
};

/// \brief One voxel.
struct ReachVoxel {
  KDL::Vector centre;         ///< chain base frame (m)
  unsigned reached = 0;       ///< orientations with a solution inside the joint limits
  double manipulability = 0;  ///< the best |det J| (m³) over those solutions; 0 if none
};

/// \brief Counts and extremes of a map. Distances in the canonical base frame of the OPW model, whose
///        z axis is the A1 axis; "radius" = distance from the A1 axis.
struct ReachSummary {
  std::size_t voxels = 0;      ///< in the grid
  std::size_t candidates = 0;  ///< inside the geometric bound (solved); the others cannot be reached
  std::size_t reachable = 0;   ///< voxels with at least one orientation reached
  std::size_t dexterous = 0;   ///< voxels with every orientation reached
  std::size_t targets = 0, reached_targets = 0;
  double voxel_volume = 0, reachable_volume = 0, dexterous_volume = 0;  ///< m³
  double max_wrist_radius = 0;                                          ///< over the reached targets' wrist centres
  double min_wrist_radius = 0;   ///< the hole around A1 as observed (0 if nothing reached)
  double max_wrist_from_a2 = 0;  ///< over the in-limit solutions: wrist centre to the A2 axis
  double min_wrist_from_a2 = 0;
  double max_point_radius = 0;  ///< over the reachable voxel centres (the tip's, or the wrist centre's, reach)
  double min_point_radius = 0;
  double max_manipulability = 0;  ///< the best voxel's value (m³)
  KDL::Vector best_voxel;         ///< its centre
  ik::SimdLevel simd = ik::SimdLevel::scalar;
  unsigned threads = 1;
  bool collisions_checked = false;             ///< ReachOptions::collision was set
  std::size_t collision_rejected = 0;          ///< in-limit solutions left out because their state collides
  std::vector<std::string> collision_objects;  ///< the cell objects checked (e.g. "floor")
};

/// \brief A computed map. result: ok, or invalid_input (where: "resolution", "directions", "turns",
///        "orientation", "region", "chain" for a chain that is not OPW-class, "grid" for too many voxels,
///        "max_targets" for more IK work than ReachOptions::max_targets).
struct ReachMap {
  core::Result result;
  double resolution = 0;
  ReachPoint point = ReachPoint::tip;
  std::vector<KDL::Rotation> orientations;  ///< the sampled tip orientations (chain base frame)
  std::vector<ReachVoxel> voxels;           ///< x fastest, then y, then z
  int nx = 0, ny = 0, nz = 0;
  ReachGeometry geometry;
  ReachSummary summary;
  double fraction(const ReachVoxel& v) const noexcept {
    return orientations.empty() ? 0.0 : static_cast<double>(v.reached) / static_cast<double>(orientations.size());
  }
};

/// Most voxels a map may have (memory: about 40 bytes each).
inline constexpr std::size_t kMaxReachVoxels = 5'000'000;
/// Most orientations per voxel (directions × turns): one voxel's solutions stay within a batch chunk.
inline constexpr std::size_t kMaxReachOrientations = 32'768;

/// \brief The envelope facts of \p m (see ReachGeometry), with A3 (chain value, rad) in [\p q3_lower,
///        \p q3_upper] for inner_radius_limits (±infinity: no limit).
ReachGeometry reachGeometry(const ik::OpwModel& m, double q3_lower = -std::numeric_limits<double>::infinity(),
                            double q3_upper = std::numeric_limits<double>::infinity());

/// \brief The tip orientations of \p o: the one fixed orientation, or the Fibonacci-sphere directions
///        × turns (direction i: z_i = 1 − (2i+1)/N, azimuth i·π(3 − √5); empty if either count is 0).
std::vector<KDL::Rotation> reachOrientations(const ReachOptions& o);

/// \brief Yoshikawa's manipulability |det J| (m³) of the 6×6 geometric Jacobian of an OPW arm at chain
///        joint values \p q (6), by its closed form: c2·√(c3²+a2²)·|sin(θ3 + ψ)|·|r|·|sin θ5|, with
///        ψ = atan2(a2, c3) and r = a1 + c2·cos θ2 + √(c3²+a2²)·cos(θ2 + θ3 + ψ) the wrist centre's
///        distance from the A1 axis along the arm (docs/reach.md). Neither the base, the tool nor the
///        reference point of J change it.
double opwManipulability(const ik::OpwModel& m, const double* q) noexcept;

/// \brief Computes the map of \p chain (its URDF limits) as \p o says. Never throws for bad options:
///        the result says what is wrong. \throws std::bad_alloc, and what \c o.progress throws.
ReachMap computeReachMap(const KinematicChain& chain, const ReachOptions& o = {});

/// \brief CSV: x,y,z,reached,fraction,manipulability (one row per voxel, all voxels, header first).
std::string reachCsv(const ReachMap& map);
/// \brief The summary as text (several lines) and as JSON (the CLI's header fields first).
std::string reachSummaryText(const ReportHeader& header, const ReachMap& map);
std::string reachJson(const ReportHeader& header, const ReachMap& map, double xy_slice_z);

}  // namespace kuka_kdl::task
