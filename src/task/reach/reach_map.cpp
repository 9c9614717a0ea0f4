// The reachability map (task/reach_map.hpp): the envelope facts of the OPW geometry, the orientation
// sampling, the voxel grid, the batch solve in chunks of voxels, the statistics, and the writers.
#include <kuka_kdl/task/reach_map.hpp>

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>

#include "../../core/parallel_for.hpp"
#include "../json_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <system_error>

namespace kuka_kdl::task {

namespace {

using core::Outcome;
using core::Result;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kTaskTargets = 256;  // targets a worker takes at a time: 130 kB of solution sets (its L2)

// c2·L3·|sin γ|·(|a1| + |upper arm + forearm|): the largest |det J| with the angle γ = θ3 + ψ between
// upper arm and forearm, θ2 turned so that the wrist centre is farthest along the arm from A1, A5 at 90°.
double bestForAngle(const ik::OpwGeometry& g, double l3, double gamma) {
  const double reach = std::sqrt(std::max(0.0, g.c2 * g.c2 + l3 * l3 + 2 * g.c2 * l3 * std::cos(gamma)));
  return g.c2 * l3 * std::abs(std::sin(gamma)) * (std::abs(g.a1) + reach);
}

double maxManipulability(const ik::OpwGeometry& g, double l3) {
  constexpr int kSteps = 4096;
  int best = 0;
  double best_w = -1;
  for (int k = 0; k <= kSteps; ++k) {
    const double w = bestForAngle(g, l3, core::kPi * k / kSteps);
    if (w > best_w) best_w = w, best = k;
  }
  double lo = core::kPi * std::max(0, best - 1) / kSteps, hi = core::kPi * std::min(kSteps, best + 1) / kSteps;
  for (int it = 0; it < 80; ++it) {  // golden section inside the bracket of the best sample
    const double m1 = lo + 0.381966011250105 * (hi - lo), m2 = hi - 0.381966011250105 * (hi - lo);
    if (bestForAngle(g, l3, m1) < bestForAngle(g, l3, m2))
      lo = m1;
    else
      hi = m2;
  }
  return std::max(best_w, bestForAngle(g, l3, 0.5 * (lo + hi)));
}

// The smallest distance from the A2 axis to the wrist centre, |c2·x̂ + L3·Ry(θ3 + ψ)·x̂|, over A3 in
// [lower, upper]: on a fine grid of the range plus the exact fold (θ3 + ψ = π + 2πk) where it is inside.
double innerRadiusWithLimits(const ik::OpwModel& m, double lower, double upper) {
  const double l3 = m.forearmLength(), psi = m.forearmAngle(), c2 = m.g.c2;
  const auto at = [&](double q3) {
    const double gamma = m.sign[2] * q3 + m.offset[2] + psi;
    return std::sqrt(std::max(0.0, c2 * c2 + l3 * l3 + 2 * c2 * l3 * std::cos(gamma)));
  };
  if (!(upper - lower < core::kTwoPi)) return std::abs(c2 - l3);
  double best = std::min(at(lower), at(upper));
  constexpr int kSteps = 20000;
  for (int k = 1; k < kSteps; ++k) best = std::min(best, at(lower + (upper - lower) * k / kSteps));
  for (int k = -2; k <= 2; ++k) {  // the folds: sign·q3 + offset + ψ = π + 2πk
    const double q3 = m.sign[2] * (core::kPi + core::kTwoPi * k - psi - m.offset[2]);
    if (q3 >= lower && q3 <= upper) best = std::min(best, at(q3));
  }
  return best;
}

// A rotation whose z axis is the unit vector d (x from a fixed helper axis, so the result is deterministic).
KDL::Rotation frameWithZ(const KDL::Vector& d) {
  const KDL::Vector helper = std::abs(d.z()) < 0.9 ? KDL::Vector(0, 0, 1) : KDL::Vector(1, 0, 0);
  KDL::Vector x = helper * d;  // KDL: * of two vectors is the cross product
  x.Normalize();
  return KDL::Rotation(x, d * x, d);
}

Result checkOptions(const ReachOptions& o) {
  const auto bad = [](const char* where, const std::string& what) {
    return Result::failure(Outcome::invalid_input, what, where);
  };
  if (!(o.resolution > 0) || !std::isfinite(o.resolution))
    return bad("resolution", "the resolution must be finite and > 0 m");
  if (o.orientation) {
    const ik::RotationCheck c = ik::checkRotation(*o.orientation);
    if (!(c.orthonormality_error <= 1e-6) || !(c.det > 0))
      return bad("orientation", "the orientation is not a proper rotation");
  } else {
    if (o.directions < 1 || o.directions > 100000) return bad("directions", "directions must be in 1..100000");
    if (o.turns < 1 || o.turns > 3600) return bad("turns", "turns must be in 1..3600");
    if (static_cast<std::size_t>(o.directions) * o.turns > kMaxReachOrientations)
      return bad("directions", "directions x turns must be at most " + std::to_string(kMaxReachOrientations) +
                                   " orientations per voxel");
  }
  if (o.region) {
    const ReachBox& b = *o.region;
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(b.min(i)) || !std::isfinite(b.max(i)) || !(b.min(i) <= b.max(i)))
        return bad("region", "the region must be finite with min <= max on every axis");
  }
  return Result::success();
}

// c2·L3·|sin(θ3 + ψ)|·|r|: |det J| without its wrist factor |sin θ5| (opwManipulability).
double armFactor(const ik::OpwModel& m, double l3, double psi, const double* q) noexcept {
  const double t2 = m.sign[1] * q[1] + m.offset[1], t3 = m.sign[2] * q[2] + m.offset[2];
  const double r = m.g.a1 + m.g.c2 * std::cos(t2) + l3 * std::cos(t2 + t3 + psi);
  return m.g.c2 * l3 * std::abs(std::sin(t3 + psi)) * std::abs(r);
}

// Everything the solve of one target needs, fixed for a map.
struct Setup {
  ik::OpwModel model;
  ReachGeometry geometry;
  Eigen::Isometry3d base_inverse;
  std::vector<KDL::Rotation> orientations;
  std::vector<KDL::Vector> offsets;  // per orientation: tip position − wrist centre (chain base frame)
  double bound = 0;                  // largest distance of a reachable point from the A2 circle
  ReachPoint point = ReachPoint::tip;
  double forearm = 0, forearm_angle = 0;  // L3, ψ
  // A wrist centre on the A1 axis leaves A1 free, and the solver then searches it (~1 ms a target):
  // such targets are moved kAxisNudge off the axis, inside the solver's warning band (unique, exact).
  KDL::Vector nudge;
  // With ReachOptions::collision: the model, its matrix, and per chain joint its index in the model's state.
  const collision::CollisionModel* collision = nullptr;
  collision::CheckedPairs pairs;
  std::vector<unsigned> state_index;
};
constexpr double kAxisNudge = 1e-9;  // m

Setup makeSetup(const ik::OpwModel& m, const ReachOptions& o, double q3_lower, double q3_upper) {
  Setup s;
  s.model = m;
  s.geometry = reachGeometry(m, q3_lower, q3_upper);
  s.base_inverse = m.baseInverse();
  s.orientations = reachOrientations(o);
  s.point = o.point;
  s.forearm = m.forearmLength();
  s.forearm_angle = m.forearmAngle();
  const Eigen::Vector3d lever = m.g.c4 * Eigen::Vector3d::UnitX() + m.tool.translation();
  for (const KDL::Rotation& r : s.orientations) {  // T = base·F·tool: R_F = base_Rᵀ·R_T·tool_Rᵀ
    const Eigen::Matrix3d rf = m.base.linear().transpose() * core::toEigen(r) * m.tool.linear().transpose();
    s.offsets.push_back(core::toKdl(Eigen::Vector3d(m.base.linear() * rf * lever)));
  }
  s.nudge = core::toKdl(Eigen::Vector3d(m.base.linear() * Eigen::Vector3d(2 * kAxisNudge, 0, 0)));
  s.bound = s.geometry.envelope_radius + (o.point == ReachPoint::tip ? s.geometry.tip_offset : 0.0) + 1e-9;
  return s;
}

Eigen::Vector3d canonical(const Setup& s, const KDL::Vector& p) {
  return s.base_inverse * core::toEigen(p);
}

double distanceFromShoulderCircle(const Setup& s, const Eigen::Vector3d& pb) {
  return std::hypot(std::hypot(pb.x(), pb.y()) - s.geometry.shoulder_radius, pb.z() - s.geometry.shoulder_height);
}

// The cap on the work (ReachOptions::max_targets), before any IK: the targets of the candidate voxels,
// with what they would take (time at the measured rate, memory of the map and its CSV).
Result checkWork(std::size_t candidates, std::size_t orientations, std::size_t voxels, const ReachOptions& o) {
  constexpr double kTargetsPerSecond =
      4e6;  // measured: the default map's 2.67 million targets in 0.6 s (2 cores, AVX2)
  constexpr double kBytesPerVoxel = 40 + 60;  // ReachVoxel, and its line of the CSV
  const double targets = static_cast<double>(candidates) * static_cast<double>(orientations);
  if (targets <= static_cast<double>(o.max_targets)) return Result::success();
  const double seconds = targets / kTargetsPerSecond;
  const std::string time =
      seconds < 3600 ? core::general(seconds / 60, 2) + " min" : core::general(seconds / 3600, 2) + " h";
  return Result::failure(
      Outcome::invalid_input,
      "the map would solve " + core::general(targets, 3) + " IK targets (" + std::to_string(candidates) + " voxels x " +
          std::to_string(orientations) + " orientations): about " + time + " at ~4e6 targets/s, " +
          core::general(voxels * kBytesPerVoxel / 1e6, 3) + " MB; the cap is " + std::to_string(o.max_targets) +
          " targets: use a coarser resolution, fewer orientations or a region, or raise "
          "max_targets (kuka-kdl reach --max-targets N)",
      "max_targets");
}

// The grid's extent: voxel centres at integer multiples of the resolution inside the envelope's bounding
// box (the canonical cylinder around A1, in the chain base frame) and the region.
struct GridExtent {
  long first[3], count[3];
  double res;
  KDL::Vector centre(long i, long j, long k) const {
    return KDL::Vector((first[0] + i) * res, (first[1] + j) * res, (first[2] + k) * res);
  }
  std::size_t voxels() const { return static_cast<std::size_t>(count[0] * count[1] * count[2]); }
};

Result gridExtent(const Setup& s, const ReachOptions& o, GridExtent& grid) {
  const ReachGeometry& g = s.geometry;
  const double rho = g.shoulder_radius + s.bound, z0 = g.shoulder_height - s.bound, z1 = g.shoulder_height + s.bound;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = -lo;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner(k & 1 ? rho : -rho, k & 2 ? rho : -rho, k & 4 ? z1 : z0);
    const Eigen::Vector3d c = s.model.base * corner;
    lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  }
  if (o.region)
    for (int i = 0; i < 3; ++i) lo(i) = std::max(lo(i), o.region->min(i)), hi(i) = std::min(hi(i), o.region->max(i));
  const double res = o.resolution;
  // The counts in double first: a tiny resolution must meet the cap, not overflow a long.
  double first_d[3], count_d[3], total = 1;
  for (int i = 0; i < 3; ++i) {
    first_d[i] = std::ceil(lo(i) / res - 1e-9);
    count_d[i] = std::max(0.0, std::floor(hi(i) / res + 1e-9) - first_d[i] + 1);
    total *= count_d[i];
  }
  if (!(total <= static_cast<double>(kMaxReachVoxels)))
    return Result::failure(Outcome::invalid_input,
                           "the grid would have " + core::general(total, 3) + " voxels (at most " +
                               std::to_string(kMaxReachVoxels) + "): use a coarser resolution or a region",
                           "grid");
  if (total == 0) return Result::failure(Outcome::invalid_input, "no voxel centre inside the region", "region");
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(first_d[i]) < 1e15))  // a resolution far below the region's coordinates
      return Result::failure(Outcome::invalid_input, "the resolution is too fine for the grid's coordinates",
                             "resolution");
  // each count <= kMaxReachVoxels, each first within the envelope box / res
  for (int i = 0; i < 3; ++i)
    grid.first[i] = static_cast<long>(first_d[i]), grid.count[i] = static_cast<long>(count_d[i]);
  grid.res = res;
  return Result::success();
}

bool isCandidate(const Setup& s, const KDL::Vector& centre) {
  return distanceFromShoulderCircle(s, canonical(s, centre)) <= s.bound;
}

// The grid (gridExtent), once its IK work is within the cap (checkWork): nothing is allocated before.
Result makeGrid(const Setup& s, const ReachOptions& o, ReachMap& map) {
  GridExtent grid{};
  if (Result r = gridExtent(s, o, grid); !r) return r;
  std::size_t candidates = 0;
  for (long k = 0; k < grid.count[2]; ++k)
    for (long j = 0; j < grid.count[1]; ++j)
      for (long i = 0; i < grid.count[0]; ++i) candidates += isCandidate(s, grid.centre(i, j, k));
  if (Result r = checkWork(candidates, s.orientations.size(), grid.voxels(), o); !r) return r;
  map.nx = static_cast<int>(grid.count[0]), map.ny = static_cast<int>(grid.count[1]),
  map.nz = static_cast<int>(grid.count[2]);
  map.voxels.reserve(grid.voxels());
  for (long k = 0; k < grid.count[2]; ++k)
    for (long j = 0; j < grid.count[1]; ++j)
      for (long i = 0; i < grid.count[0]; ++i) map.voxels.push_back({grid.centre(i, j, k), 0, 0});
  return Result::success();
}

struct Stats {
  std::size_t reached_targets = 0;
  std::size_t collision_rejected = 0;
  KDL::JntArray state;  // scratch: a solution as the collision model's state
  double max_wrist_radius = 0, min_wrist_radius = kInf, max_a2 = 0, min_a2 = kInf;
};

// One target's solutions inside the limits: the best manipulability (−1 if none) and the wrist statistics.
// Is this in-limit solution's state free of collisions? (Always, without a collision model.)
bool collisionFree(const Setup& s, const ik::IkSolution& sol, Stats& st) {
  if (s.collision == nullptr) return true;
  if (st.state.rows() != s.collision->jointNames().size())
    st.state.resize(static_cast<unsigned>(s.collision->jointNames().size()));
  for (std::size_t i = 0; i < s.state_index.size(); ++i) st.state(s.state_index[i]) = sol.q[i];
  if (!s.collision->check(st.state, s.pairs, collision::Query::collision).in_collision) return true;
  ++st.collision_rejected;
  return false;
}

double evaluateTarget(const Setup& s, const ik::IkSolutionSet& set, const KDL::Vector& wrist, Stats& st) {
  if (set.in_limits_count == 0) return -1;
  bool any = s.collision == nullptr;
  std::array<bool, 16> free{};
  for (std::size_t k = 0; k < set.solutions.size() && k < free.size(); ++k) {
    const ik::IkSolution& sol = set.solutions[k];
    free[k] = sol.valid && sol.in_limits && collisionFree(s, sol, st);
    any = any || free[k];
  }
  if (!any) return -1;
  const Eigen::Vector3d wb = canonical(s, wrist);
  const double rho = std::hypot(wb.x(), wb.y());
  ++st.reached_targets;
  st.max_wrist_radius = std::max(st.max_wrist_radius, rho);
  st.min_wrist_radius = std::min(st.min_wrist_radius, rho);
  const ik::OpwModel& m = s.model;
  double best = -1, arm = 0, q1 = kInf, q2 = kInf, q0 = kInf;
  for (std::size_t k = 0; k < set.solutions.size(); ++k) {
    const ik::IkSolution& sol = set.solutions[k];
    if (!sol.valid || !sol.in_limits || (s.collision != nullptr && (k >= free.size() || !free[k]))) continue;
    if (sol.q[1] != q1 || sol.q[2] != q2) {  // the two wrist branches share the arm (and |sin θ5|)
      q1 = sol.q[1], q2 = sol.q[2];
      arm = armFactor(m, s.forearm, s.forearm_angle, sol.q.data());
    }
    best = std::max(best, arm * std::abs(std::sin(m.sign[4] * sol.q[4] + m.offset[4])));
    if (sol.q[0] == q0) continue;  // the same shoulder: the same A2 axis
    q0 = sol.q[0];
    const double t1 = m.sign[0] * sol.q[0] + m.offset[0], c = std::cos(t1), sn = std::sin(t1);
    const double d = (wb - Eigen::Vector3d(c * m.g.a1 - sn * m.g.b, sn * m.g.a1 + c * m.g.b, m.g.c1)).norm();
    st.max_a2 = std::max(st.max_a2, d);
    st.min_a2 = std::min(st.min_a2, d);
  }
  return best;
}

// A worker's buffers of one batch call, reused from chunk to chunk: a few voxels' targets, whose solution
// sets (520 bytes each) stay in the worker's cache until they are recorded.
struct Batch {
  std::vector<KDL::Frame> targets;
  std::vector<ik::IkSolutionSet> sets;
  std::vector<int> codes;
  ik::BatchSummary summary;
  bool ran = false;
  Stats stats;
};

// Records voxels [first, last) of \p ids from the batch's solution sets (the first voxel's at index 0).
void recordVoxels(const Setup& s, const std::vector<std::size_t>& ids, std::size_t first, std::size_t last,
                  const Batch& b, ReachMap& map, Stats& st) {
  const std::size_t k = s.orientations.size();
  for (std::size_t v = first; v < last; ++v) {
    ReachVoxel& voxel = map.voxels[ids[v]];
    for (std::size_t r = 0; r < k; ++r) {
      const KDL::Vector wrist = s.point == ReachPoint::tip ? voxel.centre - s.offsets[r] : voxel.centre;
      const double w = evaluateTarget(s, b.sets[(v - first) * k + r], wrist, st);
      if (w < 0) continue;
      ++voxel.reached;
      voxel.manipulability = std::max(voxel.manipulability, w);
    }
  }
}

void merge(Stats& into, const Stats& from) {
  into.reached_targets += from.reached_targets;
  into.collision_rejected += from.collision_rejected;
  into.max_wrist_radius = std::max(into.max_wrist_radius, from.max_wrist_radius);
  into.min_wrist_radius = std::min(into.min_wrist_radius, from.min_wrist_radius);
  into.max_a2 = std::max(into.max_a2, from.max_a2);
  into.min_a2 = std::min(into.min_a2, from.min_a2);
}

// Solves voxels [first, last) of \p ids (all orientations each) in one batch on this thread, and records them.
void solveVoxels(const Setup& s, const ik::ChainIkSolverPos_Analytic& solver, const std::vector<std::size_t>& ids,
                 std::size_t first, std::size_t last, ReachMap& map, Batch& b) {
  const std::size_t k = s.orientations.size();
  b.targets.clear();
  for (std::size_t v = first; v < last; ++v)
    for (std::size_t r = 0; r < k; ++r) {
      const KDL::Vector& p = map.voxels[ids[v]].centre;
      const bool tip = s.point == ReachPoint::tip;
      const Eigen::Vector3d wb = canonical(s, tip ? p - s.offsets[r] : p);
      const KDL::Vector nudge = std::hypot(wb.x(), wb.y()) < kAxisNudge ? s.nudge : KDL::Vector::Zero();
      b.targets.emplace_back(s.orientations[r], (tip ? p : p + s.offsets[r]) + nudge);
    }
  b.sets.resize(b.targets.size());
  b.codes.resize(b.targets.size());
  ik::BatchOptions one;  // this thread alone: the map's workers are the pool's
  b.summary = ik::solveAllBatch(solver, b.targets.data(), b.targets.size(), b.sets.data(), b.codes.data(), {}, one);
  b.ran = true;
  recordVoxels(s, ids, first, last, b, map, b.stats);
}

void summarise(const Setup& s, const Stats& st, std::size_t candidates, ReachMap& map) {
  ReachSummary& sum = map.summary;
  sum.voxels = map.voxels.size();
  sum.candidates = candidates;
  sum.targets = candidates * s.orientations.size();
  sum.reached_targets = st.reached_targets;
  sum.collision_rejected = st.collision_rejected;
  sum.max_wrist_radius = st.max_wrist_radius;
  sum.min_wrist_radius = st.reached_targets ? st.min_wrist_radius : 0;
  sum.max_wrist_from_a2 = st.max_a2;
  sum.min_wrist_from_a2 = st.reached_targets ? st.min_a2 : 0;
  double min_radius = kInf;
  for (const ReachVoxel& v : map.voxels) {
    if (v.reached == 0) continue;
    ++sum.reachable;
    if (v.reached == s.orientations.size()) ++sum.dexterous;
    const Eigen::Vector3d pb = canonical(s, v.centre);
    const double rho = std::hypot(pb.x(), pb.y());
    sum.max_point_radius = std::max(sum.max_point_radius, rho);
    min_radius = std::min(min_radius, rho);
    if (v.manipulability > sum.max_manipulability) sum.max_manipulability = v.manipulability, sum.best_voxel = v.centre;
  }
  sum.min_point_radius = sum.reachable ? min_radius : 0;
  sum.voxel_volume = map.resolution * map.resolution * map.resolution;
  sum.reachable_volume = static_cast<double>(sum.reachable) * sum.voxel_volume;
  sum.dexterous_volume = static_cast<double>(sum.dexterous) * sum.voxel_volume;
}

// The candidate voxels (inside the geometric bound), in grid order.
std::vector<std::size_t> candidateVoxels(const Setup& s, const ReachMap& map) {
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < map.voxels.size(); ++i)
    if (isCandidate(s, map.voxels[i].centre)) ids.push_back(i);
  return ids;
}

// The candidate voxels on the library's pool, a few voxels per task: each worker builds their targets, solves
// them and records them while they are in its cache (one batch for the whole map on the calling thread's
// targets left the second core idle half of the time). Every voxel is solved and recorded by one worker,
// and the statistics are maxima, minima and counts merged at the end: the map does not depend on the split.
void solveAll(const Setup& s, const ik::ChainIkSolverPos_Analytic& solver, const ReachOptions& o,
              const std::vector<std::size_t>& ids, ReachMap& map) {
  const std::size_t k = s.orientations.size(), per_task = std::max<std::size_t>(1, kTaskTargets / k);
  const std::size_t total = ids.size() * k;
  std::vector<Batch> batches(core::detail::parallelWorkers(ids.size(), o.threads, per_task));
  core::detail::ChunkProgress progress;
  if (o.progress) progress = [&](std::size_t d, std::size_t) { o.progress(d * k, total); };
  const unsigned threads = core::detail::parallelFor(
      ids.size(), o.threads, per_task,
      [&](std::size_t first, std::size_t last, unsigned worker) {
        solveVoxels(s, solver, ids, first, last, map, batches[worker]);
      },
      progress);  // (also the final (total, total), and (0, 0) for an empty map)
  Stats st;
  for (const Batch& b : batches) {
    if (!b.ran) continue;
    merge(st, b.stats);
    map.summary.simd = b.summary.simd;
    map.summary.threads = threads;
  }
  summarise(s, st, ids.size(), map);
}

}  // namespace

ReachGeometry reachGeometry(const ik::OpwModel& m, double q3_lower, double q3_upper) {
  const ik::OpwGeometry& g = m.g;
  const double l3 = m.forearmLength();
  ReachGeometry r;
  r.envelope_radius = g.c2 + l3;
  r.inner_radius = std::abs(g.c2 - l3);
  r.inner_radius_limits = innerRadiusWithLimits(m, q3_lower, q3_upper);
  r.wrist_reach = std::hypot(std::abs(g.a1) + r.envelope_radius, g.b);
  r.hole_radius = std::abs(g.b);
  r.shoulder_radius = std::hypot(g.a1, g.b);
  r.shoulder_height = g.c1;
  r.tip_offset = (g.c4 * Eigen::Vector3d::UnitX() + m.tool.translation()).norm();
  r.max_manipulability = maxManipulability(g, l3);
  r.a1_point = core::toKdl(Eigen::Vector3d(m.base.translation()));
  r.a1_direction = core::toKdl(Eigen::Vector3d(m.base.linear().col(2)));
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  const Eigen::Isometry3d f = m.baseInverse() * ik::opwForward(m, zero) * m.toolInverse();  // canonical flange
  r.wrist_at_zero = core::toKdl(Eigen::Vector3d(m.base * (f.translation() - g.c4 * f.linear().col(0))));
  return r;
}

std::vector<KDL::Rotation> reachOrientations(const ReachOptions& o) {
  if (o.orientation) return {*o.orientation};
  std::vector<KDL::Rotation> out;
  const double golden = core::kPi * (3 - std::sqrt(5.0));
  const unsigned n = o.directions;
  out.reserve(static_cast<std::size_t>(n) * o.turns);
  for (unsigned i = 0; i < n; ++i) {
    const double z = 1 - (2.0 * i + 1) / n, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = golden * i;
    const KDL::Rotation base = frameWithZ(KDL::Vector(r * std::cos(phi), r * std::sin(phi), z));
    for (unsigned t = 0; t < o.turns; ++t) out.push_back(base * KDL::Rotation::RotZ(core::kTwoPi * t / o.turns));
  }
  return out;
}

double opwManipulability(const ik::OpwModel& m, const double* q) noexcept {
  return armFactor(m, m.forearmLength(), m.forearmAngle(), q) * std::abs(std::sin(m.sign[4] * q[4] + m.offset[4]));
}

ReachMap computeReachMap(const KinematicChain& chain, const ReachOptions& o) {
  ReachMap map;
  map.resolution = o.resolution;
  map.point = o.point;
  map.result = checkOptions(o);
  if (!map.result) return map;
  const ik::ChainIkSolverPos_OPW solver(chain.chain, chain.lowerLimits(), chain.upperLimits(), chain.velocityLimits());
  if (!solver.extraction().ok || !solver.rebuildError().empty()) {
    map.result =
        Result::failure(Outcome::invalid_input, "the chain is not OPW-class: " + solver.extraction().message, "chain");
    return map;
  }
  Setup s = makeSetup(solver.model(), o, chain.lowerLimits()(2), chain.upperLimits()(2));
  if (o.collision) {
    s.collision = o.collision.get();
    s.pairs = o.collision->pairsFor(o.acm);
    const std::vector<std::string>& names = o.collision->jointNames();
    for (const model::JointInfo& j : chain.joints) {
      const auto at = std::find(names.begin(), names.end(), j.name);
      if (at == names.end()) {
        map.result = Result::failure(Outcome::invalid_input,
                                     "joint '" + j.name + "' of the chain is not a moving joint of the collision model",
                                     "collision");
        return map;
      }
      s.state_index.push_back(static_cast<unsigned>(at - names.begin()));
    }
    map.summary.collisions_checked = true;
    for (const std::string& g : o.collision->groups())
      if (o.collision->isObject(g)) map.summary.collision_objects.push_back(g);
  }
  map.geometry = s.geometry;
  map.orientations = s.orientations;
  map.result = makeGrid(s, o, map);
  if (!map.result) return map;
  solveAll(s, solver, o, candidateVoxels(s, map), map);
  return map;
}

std::string reachCsv(const ReachMap& map) {
  std::string out = "x,y,z,reached,fraction,manipulability\n";
  out.reserve(out.size() + 48 * map.voxels.size());
  for (const ReachVoxel& v : map.voxels) {
    out += detail::csvNumber(v.centre.x() + 0.0, 10) + ',' + detail::csvNumber(v.centre.y() + 0.0, 10) + ',' +
           detail::csvNumber(v.centre.z() + 0.0, 10) + ',' + std::to_string(v.reached) + ',' +
           detail::csvNumber(map.fraction(v), 6) + ',' + detail::csvNumber(v.manipulability, 6) + '\n';
  }
  return out;
}

namespace {

std::string pointName(ReachPoint p) {
  return p == ReachPoint::tip ? "tip" : "wrist_centre";
}

std::string metres(double v) {
  return core::fixedNoNegativeZero(v, 3) + " m";
}

std::string percent(double part, double whole) {
  return core::fixedNoNegativeZero(whole > 0 ? 100 * part / whole : 0, 1) + " %";
}

}  // namespace

// What the map checked besides the joint limits (the summary's and the plots' line).
std::string collisionNote(const ReachSummary& s) {
  if (!s.collisions_checked)
    return "not checked (joint limits only: self-collision, a floor and cell objects are ignored)";
  std::string objects;
  for (const std::string& o : s.collision_objects) objects += (objects.empty() ? "" : ", ") + core::printableText(o);
  return "checked: self-collision (adjacent links not checked), objects: " +
         (objects.empty() ? std::string("none") : objects) + "; " + std::to_string(s.collision_rejected) +
         " in-limit solutions left out as colliding";
}

std::string reachSummaryText(const ReportHeader& header, const ReachMap& map) {
  const ReachSummary& s = map.summary;
  const ReachGeometry& g = map.geometry;
  std::ostringstream t;
  using core::printableText;  // names and paths from the user's files: one line each, no control characters
  t << "Reachability map of " << printableText(header.robot) << " (" << printableText(header.model) << "), chain "
    << printableText(header.base) << " -> " << printableText(header.tip) << "\n"
    << "  grid: " << map.nx << " x " << map.ny << " x " << map.nz << " voxels of " << metres(map.resolution) << " ("
    << s.voxels << ", " << s.candidates << " inside the geometric bound); voxel centre = "
    << (map.point == ReachPoint::tip ? "tip frame origin" : "wrist centre") << "\n"
    << "  orientations per voxel: " << map.orientations.size() << "; targets solved: " << s.targets << ", "
    << s.reached_targets << " reached inside the joint limits (batch " << ik::simdLevelName(s.simd) << ", " << s.threads
    << (s.threads == 1 ? " thread)\n" : " threads)\n") << "  reachable: " << s.reachable
    << " voxels = " << core::fixedNoNegativeZero(s.reachable_volume, 3) << " m^3; every orientation: " << s.dexterous
    << " voxels = " << core::fixedNoNegativeZero(s.dexterous_volume, 3) << " m^3\n"
    << "  wrist centre from the A1 axis: " << metres(s.min_wrist_radius) << " .. " << metres(s.max_wrist_radius)
    << " (geometry: >= " << metres(g.hole_radius) << " = |b|, <= " << metres(g.wrist_reach) << ")\n"
    << "  wrist centre from the A2 axis: " << metres(s.min_wrist_from_a2) << " .. " << metres(s.max_wrist_from_a2)
    << " (geometry: >= " << metres(g.inner_radius) << ", with the A3 limits >= " << metres(g.inner_radius_limits)
    << ", <= " << metres(g.envelope_radius) << ")\n"
    << "  reachable voxel centres from the A1 axis: " << metres(s.min_point_radius) << " .. "
    << metres(s.max_point_radius) << "\n"
    << "  best manipulability |det J|: " << core::fixedNoNegativeZero(s.max_manipulability, 4) << " m^3 ("
    << percent(s.max_manipulability, g.max_manipulability) << " of the geometry's "
    << core::fixedNoNegativeZero(g.max_manipulability, 4) << " m^3) at ("
    << core::fixedNoNegativeZero(s.best_voxel.x(), 3) << ", " << core::fixedNoNegativeZero(s.best_voxel.y(), 3) << ", "
    << core::fixedNoNegativeZero(s.best_voxel.z(), 3) << ") m\n"
    << "  collisions: " << collisionNote(s) << "\n";
  return t.str();
}

std::string reachJson(const ReportHeader& header, const ReachMap& map, double xy_slice_z) {
  const ReachSummary& s = map.summary;
  const ReachGeometry& g = map.geometry;
  nlohmann::ordered_json j = detail::headerJson(header);
  j["point"] = pointName(map.point);
  j["resolution_m"] = map.resolution;
  j["grid"] = {{"nx", map.nx}, {"ny", map.ny}, {"nz", map.nz}};
  j["orientations"] = map.orientations.size();
  j["xy_slice_z_m"] = xy_slice_z;
  j["geometry"] = {{"envelope_radius_m", g.envelope_radius},
                   {"inner_radius_m", g.inner_radius},
                   {"inner_radius_limits_m", g.inner_radius_limits},
                   {"wrist_reach_m", g.wrist_reach},
                   {"hole_radius_m", g.hole_radius},
                   {"shoulder_radius_m", g.shoulder_radius},
                   {"shoulder_height_m", g.shoulder_height},
                   {"tip_offset_m", g.tip_offset},
                   {"max_manipulability_m3", g.max_manipulability},
                   {"a1_point", {g.a1_point.x(), g.a1_point.y(), g.a1_point.z()}},
                   {"a1_direction", {g.a1_direction.x(), g.a1_direction.y(), g.a1_direction.z()}},
                   {"wrist_at_zero", {g.wrist_at_zero.x(), g.wrist_at_zero.y(), g.wrist_at_zero.z()}}};
  j["voxels"] = s.voxels;
  j["candidates"] = s.candidates;
  j["reachable"] = s.reachable;
  j["dexterous"] = s.dexterous;
  j["targets"] = s.targets;
  j["reached_targets"] = s.reached_targets;
  j["reachable_volume_m3"] = s.reachable_volume;
  j["dexterous_volume_m3"] = s.dexterous_volume;
  j["wrist_radius_m"] = {s.min_wrist_radius, s.max_wrist_radius};
  j["wrist_from_a2_m"] = {s.min_wrist_from_a2, s.max_wrist_from_a2};
  j["point_radius_m"] = {s.min_point_radius, s.max_point_radius};
  j["max_manipulability_m3"] = s.max_manipulability;
  j["best_voxel"] = {s.best_voxel.x(), s.best_voxel.y(), s.best_voxel.z()};
  j["simd"] = ik::simdLevelName(s.simd);
  j["threads"] = s.threads;
  j["collisions"] = {{"checked", s.collisions_checked},
                     {"objects", s.collision_objects},
                     {"rejected_solutions", s.collision_rejected},
                     {"note", collisionNote(s)}};
  return detail::jsonText(j);
}

}  // namespace kuka_kdl::task
