// The reachability map (task/reach_map.hpp) against what is known without it: the envelope radius and
// the hole around A1 from the OPW geometry, the KUKA data-sheet reach of the KR 16 (1611 mm at the wrist
// centre), the manipulability's closed form against KDL's Jacobian, and the map's own consistency
// (threads, progress, CSV, option errors). Coarse grids and small regions keep it fast.
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/task/reach_map.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace kuka_kdl {
namespace {

KinematicChain kr16(const std::string& tip = "tool0") {
  return RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", tip);
}
KinematicChain thirdParty(const std::string& file) {
  return RobotModel::fromFile(test::dataPath("third_party/" + file)).chain("base_link", "tool0");
}
ik::OpwModel modelOf(const KinematicChain& kc) {
  const ik::OpwExtraction e = ik::extractOpwModel(kc.chain);
  EXPECT_TRUE(e.ok) << e.message;
  return e.model;
}
// Distance of a chain-frame point from the A1 axis, and the canonical height, by the geometry's axis.
double radiusFromA1(const task::ReachGeometry& g, const KDL::Vector& p) {
  const KDL::Vector d = p - g.a1_point;
  return (d - g.a1_direction * KDL::dot(d, g.a1_direction)).Norm();
}

TEST(ReachGeometry, Kr16WristReachIsTheDataSheetFigure) {
  const ik::OpwModel m = modelOf(kr16());
  const task::ReachGeometry g = task::reachGeometry(m);
  const double l3 = std::sqrt(m.g.c3 * m.g.c3 + m.g.a2 * m.g.a2);
  EXPECT_NEAR(g.envelope_radius, m.g.c2 + l3, 1e-12);
  EXPECT_NEAR(g.inner_radius, std::abs(m.g.c2 - l3), 1e-12);
  EXPECT_NEAR(g.wrist_reach, std::abs(m.g.a1) + m.g.c2 + l3, 1e-12);  // b = 0
  EXPECT_EQ(g.hole_radius, 0.0);
  // KUKA's data sheet of the KR 16(-2): maximum reach 1611 mm, measured at the wrist centre.
  EXPECT_NEAR(g.wrist_reach, 1.611, 0.0005);
  // The wrist centre at all axes 0 is the stretched arm, (a1 + c2 + c3, 0, c1 − a2), docs/kuka_data.md §1.
  EXPECT_NEAR(g.wrist_at_zero.x(), m.g.a1 + m.g.c2 + m.g.c3, 1e-9);
  EXPECT_NEAR(g.wrist_at_zero.z(), m.g.c1 - m.g.a2, 1e-9);
  EXPECT_NEAR(g.tip_offset, m.g.c4, 1e-9);  // tool0 sits on the flange
}

TEST(ReachGeometry, InnerRadiusWithTheA3LimitsByKdlFk) {
  // The wrist centre (link_4's origin) nearest the A2 axis (link_2's origin) over the A3 range, by KDL.
  const RobotModel robot = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = robot.chain("base_link", "tool0");
  const KinematicChain wrist = robot.chain("base_link", "link_4"), shoulder = robot.chain("base_link", "link_2");
  KDL::ChainFkSolverPos_recursive to_wrist(wrist.chain), to_shoulder(shoulder.chain);
  const double lo = kc.lowerLimits()(2), hi = kc.upperLimits()(2);
  const task::ReachGeometry g = task::reachGeometry(modelOf(kc), lo, hi);
  KDL::JntArray q4(wrist.dof()), q2(shoulder.dof());
  KDL::Frame w, p;
  ASSERT_EQ(to_shoulder.JntToCart(q2, p), 0);
  double best = 1e9;
  for (int k = 0; k <= 100000; ++k) {
    q4(2) = lo + (hi - lo) * k / 100000;
    ASSERT_EQ(to_wrist.JntToCart(q4, w), 0);
    best = std::min(best, (w.p - p.p).Norm());
  }
  EXPECT_NEAR(g.inner_radius_limits, best, 1e-7);
  EXPECT_GT(g.inner_radius_limits, g.inner_radius);  // A3 cannot fold the KR 16's arm completely
  EXPECT_EQ(task::reachGeometry(modelOf(kc)).inner_radius_limits, g.inner_radius);  // no limits: the fold
}

// |det J| of KDL's geometric Jacobian (reference point: the tip) against the closed form.
void expectManipulabilityMatchesKdl(const KinematicChain& kc, int samples) {
  const ik::OpwModel m = modelOf(kc);
  KDL::ChainJntToJacSolver jac(kc.chain);
  std::mt19937_64 rng(test::testSeed());
  std::uniform_real_distribution<double> u(-3.2, 3.2);
  KDL::JntArray q(6);
  KDL::Jacobian j(6);
  for (int n = 0; n < samples; ++n) {
    for (int i = 0; i < 6; ++i) q(i) = u(rng);
    if (n == 0) q(4) = 0;                // wrist singular
    if (n == 1) q(2) = m.q3Stretched();  // elbow stretched
    ASSERT_EQ(jac.JntToJac(q, j), 0);
    const double kdl = std::abs(j.data.determinant());
    const double closed = task::opwManipulability(m, q.data.data());
    EXPECT_NEAR(closed, kdl, 1e-9 * std::max(1.0, kdl)) << "sample " << n << ", " << test::seedTrace();
    if (n < 2) {
      EXPECT_LT(closed, 1e-12);
    }
  }
}

TEST(ReachManipulability, ClosedFormEqualsKdlJacobianDeterminant) {
  expectManipulabilityMatchesKdl(kr16(), 2000);
  expectManipulabilityMatchesKdl(kr16("flange"), 200);
  expectManipulabilityMatchesKdl(thirdParty("staubli_tx2_90.urdf"), 1000);  // b = 0.05
  expectManipulabilityMatchesKdl(thirdParty("kuka_kr10r1420.urdf"), 1000);  // a2 < 0, joints with sign −1
}

TEST(ReachManipulability, GeometryMaximumBoundsEverySample) {
  const ik::OpwModel m = modelOf(kr16());
  const double wmax = task::reachGeometry(m).max_manipulability;
  std::mt19937_64 rng(test::testSeed());
  std::uniform_real_distribution<double> u(-3.2, 3.2);
  double best = 0;
  double q[6];
  for (int n = 0; n < 200000; ++n) {
    for (double& v : q) v = u(rng);
    best = std::max(best, task::opwManipulability(m, q));
  }
  EXPECT_LE(best, wmax * (1 + 1e-12)) << test::seedTrace();
  EXPECT_GT(best, 0.97 * wmax) << test::seedTrace();
}

TEST(ReachOrientations, FibonacciSphereTimesTurns) {
  task::ReachOptions o;
  o.directions = 40;
  o.turns = 3;
  const std::vector<KDL::Rotation> rs = task::reachOrientations(o);
  ASSERT_EQ(rs.size(), 120u);
  KDL::Vector mean;
  for (std::size_t k = 0; k < rs.size(); ++k) {
    const ik::RotationCheck c = ik::checkRotation(rs[k]);
    EXPECT_LT(c.orthonormality_error, 1e-12);
    EXPECT_NEAR(c.det, 1, 1e-12);
    const KDL::Vector z = rs[k].UnitZ();
    EXPECT_NEAR(z.z(), 1 - (2.0 * static_cast<double>(k / 3) + 1) / 40, 1e-12);  // the Fibonacci heights
    EXPECT_NEAR(KDL::dot(z, rs[k - k % 3].UnitZ()), 1, 1e-12);                   // turns share the axis
    if (k % 3) {
      EXPECT_NEAR(KDL::dot(rs[k].UnitX(), rs[k - 1].UnitX()), std::cos(2 * M_PI / 3), 1e-12);
    }
    mean += z / 120.0;
  }
  EXPECT_LT(mean.Norm(), 0.05);  // spread over the sphere
  o.orientation = KDL::Rotation::RPY(0.1, 0.2, 0.3);
  ASSERT_EQ(task::reachOrientations(o).size(), 1u);
}

task::ReachOptions wristSlab(double res, const KDL::Vector& lo, const KDL::Vector& hi) {
  task::ReachOptions o;
  o.resolution = res;
  o.point = task::ReachPoint::wrist_centre;
  o.directions = 8;
  o.turns = 1;
  o.threads = 2;
  o.region = task::ReachBox{lo, hi};
  return o;
}

TEST(ReachMap, Kr16WristCentreReachesTheDataSheetFigureAndNoFurther) {
  const KinematicChain kc = kr16();
  // A fine slab around the stretched arm in the XZ plane.
  const task::ReachMap map = task::computeReachMap(kc, wristSlab(0.005, {1.50, 0, 0.55}, {1.70, 0, 0.75}));
  ASSERT_TRUE(map.result) << map.result.message;
  const task::ReachGeometry& g = map.geometry;
  const task::ReachSummary& s = map.summary;
  ASSERT_GT(s.reachable, 0u);
  EXPECT_LE(s.max_wrist_radius, g.wrist_reach + 1e-9);
  EXPECT_LE(s.max_wrist_from_a2, g.envelope_radius + 1e-9);
  EXPECT_GT(s.max_point_radius, g.wrist_reach - 0.005 * std::sqrt(2.0));
  EXPECT_NEAR(s.max_point_radius, 1.611, 0.008);  // the data sheet, to the grid's resolution
  for (const task::ReachVoxel& v : map.voxels) {
    const double d = std::hypot(radiusFromA1(g, v.centre) - g.shoulder_radius, v.centre.z() - g.shoulder_height);
    if (d > g.envelope_radius + 1e-9) {
      EXPECT_EQ(v.reached, 0u);
    }
    if (d < g.envelope_radius - 0.02 && v.centre.x() > 0) {
      EXPECT_GT(v.reached, 0u) << v.centre.x() << " " << v.centre.z();
    }
  }
}

TEST(ReachMap, VoxelsOutsideTheBoundAreUnreachableBySolving) {
  // The map skips voxels beyond the geometric bound; the solver agrees on a ring of them.
  const KinematicChain kc = kr16();
  const ik::OpwModel m = modelOf(kc);
  const task::ReachGeometry g = task::reachGeometry(m);
  ik::ChainIkSolverPos_OPW ik(kc.chain, kc.lowerLimits(), kc.upperLimits(), kc.velocityLimits());
  task::ReachOptions o;
  o.directions = 16;
  o.turns = 2;
  const std::vector<KDL::Rotation> rs = task::reachOrientations(o);
  const double r = g.shoulder_radius + g.envelope_radius + g.tip_offset + 1e-6;
  for (int k = 0; k < 36; ++k) {
    const double a = 2 * M_PI * k / 36;
    const KDL::Vector p(r * std::cos(a), r * std::sin(a), g.shoulder_height);
    for (const KDL::Rotation& rot : rs) {
      ik::IkSolutionSet set;
      ik.CartToJntAll(KDL::Frame(rot, p), set);
      EXPECT_EQ(set.valid_count, 0);
    }
  }
}

TEST(ReachMap, NoWristCentreInsideTheHoleAroundA1) {
  const KinematicChain kc = thirdParty("staubli_tx2_90.urdf");  // b = 0.05 m
  const task::ReachGeometry g = task::reachGeometry(modelOf(kc));
  ASSERT_NEAR(g.hole_radius, 0.05, 1e-9);
  ASSERT_NEAR(std::abs(g.a1_direction.z()), 1, 1e-12);
  const double z = 0.01 * std::round(100 * (g.a1_point.z() + g.a1_direction.z() * (g.shoulder_height + 0.5)));
  SCOPED_TRACE("slab at z = " + std::to_string(z) + ", A1 axis through z = " + std::to_string(g.a1_point.z()));
  const task::ReachMap map = task::computeReachMap(kc, wristSlab(0.01, {-0.12, -0.12, z}, {0.12, 0.12, z}));
  ASSERT_TRUE(map.result) << map.result.message;
  const task::ReachSummary& s = map.summary;
  ASSERT_GT(s.reachable, 0u);
  EXPECT_GE(s.min_wrist_radius, g.hole_radius - 1e-9);
  EXPECT_LT(s.min_point_radius, g.hole_radius + 0.02);  // the hole is no wider than |b|
  std::size_t inside = 0;
  for (const task::ReachVoxel& v : map.voxels)
    if (radiusFromA1(g, v.centre) < g.hole_radius - 1e-9) {
      ++inside;
      EXPECT_EQ(v.reached, 0u);
    }
  EXPECT_GT(inside, 10u);
}

task::ReachOptions coarse() {
  task::ReachOptions o;
  o.resolution = 0.2;
  o.directions = 8;
  o.turns = 2;
  return o;
}

TEST(ReachMap, WholeKr16MapIsConsistentAndThreadIndependent) {
  const KinematicChain kc = kr16();
  task::ReachOptions o = coarse();
  o.threads = 1;
  std::size_t last = 0, total = 0, calls = 0;
  bool monotone = true;
  o.progress = [&](std::size_t done, std::size_t t) {
    monotone = monotone && done >= last;
    last = done, total = t, ++calls;
  };
  const task::ReachMap a = task::computeReachMap(kc, o);
  ASSERT_TRUE(a.result) << a.result.message;
  const task::ReachSummary& s = a.summary;
  EXPECT_TRUE(monotone);
  EXPECT_GT(calls, 1u);
  EXPECT_EQ(last, s.targets);
  EXPECT_EQ(total, s.targets);
  EXPECT_EQ(s.voxels, static_cast<std::size_t>(a.nx) * a.ny * a.nz);
  EXPECT_EQ(s.targets, s.candidates * 16);
  EXPECT_GT(s.reachable, 100u);
  EXPECT_LE(s.dexterous, s.reachable);
  EXPECT_NEAR(s.reachable_volume, static_cast<double>(s.reachable) * 0.008, 1e-12);
  const task::ReachGeometry& g = a.geometry;
  EXPECT_LE(s.max_point_radius, g.wrist_reach + g.tip_offset + 1e-9);
  EXPECT_LE(s.max_wrist_from_a2, g.envelope_radius + 1e-9);
  EXPECT_GE(s.min_wrist_from_a2, g.inner_radius_limits - 1e-9);  // the hole the A3 limits leave
  EXPECT_LE(s.max_manipulability, g.max_manipulability * (1 + 1e-12));
  EXPECT_GT(s.max_manipulability, 0.5 * g.max_manipulability);
  std::size_t reachable = 0;
  for (const task::ReachVoxel& v : a.voxels) {
    EXPECT_LE(v.reached, 16u);
    EXPECT_EQ(v.reached == 0, v.manipulability == 0);
    reachable += v.reached > 0;
  }
  EXPECT_EQ(reachable, s.reachable);
  o.threads = 2;
  o.progress = nullptr;
  const task::ReachMap b = task::computeReachMap(kc, o);
  EXPECT_EQ(task::reachCsv(a), task::reachCsv(b));
}

// The map is solved a few voxels per task on the pool: its CSV, summary text and JSON (but for the thread
// count they name) are the same at 1, 2 and 3 threads, for the tip and for the wrist centre.
TEST(ReachMap, TheMapAndItsSummaryDoNotDependOnTheThreads) {
  const KinematicChain kc = kr16();
  const task::ReportHeader header{"kr16ks.urdf", "kr16ks", "base_link", "tool0"};
  for (const task::ReachPoint point : {task::ReachPoint::tip, task::ReachPoint::wrist_centre}) {
    task::ReachOptions o = coarse();
    o.directions = 16, o.turns = 3;  // 48 orientations: 5 voxels per task, tasks across voxel rows
    o.point = point;
    std::string first[3];
    for (const unsigned threads : {1u, 2u, 3u}) {
      o.threads = threads;
      task::ReachMap map = task::computeReachMap(kc, o);
      ASSERT_TRUE(map.result) << map.result.message;
      EXPECT_EQ(map.summary.threads, threads);
      map.summary.threads = 1;
      const std::string text[3] = {task::reachCsv(map), task::reachSummaryText(header, map),
                                   task::reachJson(header, map, 0.5)};
      for (int k = 0; k < 3; ++k) {
        if (threads == 1) first[k] = text[k];
        EXPECT_EQ(text[k], first[k]) << threads << " threads, text " << k;
      }
    }
  }
}

TEST(ReachMap, CsvHasOneRowPerVoxel) {
  task::ReachOptions o = coarse();
  o.orientation = KDL::Rotation::RotY(M_PI);  // tool0's z axis pointing down
  const task::ReachMap map = task::computeReachMap(kr16(), o);
  ASSERT_TRUE(map.result) << map.result.message;
  ASSERT_EQ(map.orientations.size(), 1u);
  const std::string csv = task::reachCsv(map);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,z,reached,fraction,manipulability");
  std::size_t rows = 0, reached = 0;
  while (std::getline(in, line)) {
    double x, y, z, f, w;
    unsigned n;
    char c;
    std::istringstream row(line);
    ASSERT_TRUE(row >> x >> c >> y >> c >> z >> c >> n >> c >> f >> c >> w) << line;
    EXPECT_EQ(f, n);  // one orientation: the fraction is 0 or 1
    reached += n;
    ++rows;
  }
  EXPECT_EQ(rows, map.voxels.size());
  EXPECT_EQ(reached, map.summary.reachable);
}

TEST(ReachMap, TooMuchWorkIsRefusedAtOnceWithTheEstimate) {
  // Issue 23: 0.022 m x 32768 orientations (6.4e10 IK targets, hours) was accepted. The cap is checked
  // before the grid is allocated; the message gives the targets, time and memory and how to raise it.
  const KinematicChain kc = kr16();
  task::ReachOptions o;
  o.resolution = 0.022, o.directions = 32768, o.turns = 1;
  // "At once" without a clock: the first report of any target solved would throw out of computeReachMap.
  o.progress = [](std::size_t done, std::size_t) {
    if (done > 0) throw std::logic_error("work began");
  };
  const task::ReachMap refused = task::computeReachMap(kc, o);
  EXPECT_EQ(refused.result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(refused.result.where, "max_targets");
  for (const char* part :
       {"6.42e+10 IK targets", "x 32768 orientations", " h at ", " MB", "1000000000", "max_targets", "--max-targets"})
    EXPECT_NE(refused.result.message.find(part), std::string::npos) << part << " in: " << refused.result.message;
  EXPECT_TRUE(refused.voxels.empty());
  // The cap counts the targets solved: a cap of exactly those of a coarse map lets it run, one less not.
  o = coarse();
  const task::ReachMap ran = task::computeReachMap(kc, o);
  ASSERT_TRUE(ran.result.ok()) << ran.result.message;
  o.max_targets = ran.summary.targets;
  EXPECT_TRUE(task::computeReachMap(kc, o).result.ok());
  o.max_targets = ran.summary.targets - 1;
  EXPECT_EQ(task::computeReachMap(kc, o).result.where, "max_targets");
  // The default cap allows the default map (2.7 million targets).
  EXPECT_GT(task::ReachOptions().max_targets, 100 * ran.summary.targets);
}

TEST(ReachMap, BadOptionsSayWhich) {
  const KinematicChain kc = kr16();
  const auto where = [&](const task::ReachOptions& o) { return task::computeReachMap(kc, o).result.where; };
  task::ReachOptions o = coarse();
  o.resolution = 0;
  EXPECT_EQ(where(o), "resolution");
  o.resolution = std::nan("");
  EXPECT_EQ(where(o), "resolution");
  o.resolution = 0.001;
  EXPECT_EQ(where(o), "grid");
  o.resolution = 1e-300;  // the voxel counts would overflow a long: refused on the cap, not wrapped round
  EXPECT_EQ(where(o), "grid");
  o.resolution = 1e-300;
  o.region = task::ReachBox{{1, 0, 0.5}, {1, 0, 0.5}};  // one voxel, at a coordinate of 1e300 steps
  EXPECT_EQ(where(o), "resolution");
  o = coarse();
  o.directions = 100000, o.turns = 4;  // 400,000 orientations per voxel
  EXPECT_EQ(where(o), "directions");
  o = coarse();
  o.directions = 0;
  EXPECT_EQ(where(o), "directions");
  o = coarse();
  o.turns = 0;
  EXPECT_EQ(where(o), "turns");
  o = coarse();
  o.orientation = KDL::Rotation(1, 0, 0, 0, 1, 0, 0, 0, -1);  // a mirror
  EXPECT_EQ(where(o), "orientation");
  o = coarse();
  o.region = task::ReachBox{{1, 0, 0}, {0, 1, 1}};
  EXPECT_EQ(where(o), "region");
  o.region = task::ReachBox{{5, 5, 5}, {6, 6, 6}};  // outside the envelope's box
  EXPECT_EQ(where(o), "region");
  const KinematicChain four = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "link_4");
  const task::ReachMap m = task::computeReachMap(four, coarse());
  EXPECT_EQ(m.result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(m.result.where, "chain");
}

// --collisions: a solution counts only if its state is collision-free. A floor 0.3 m below the base: no
// voxel below it is reached, no voxel is reached more often than without collisions, solutions are left out,
// and the map does not depend on the threads.
TEST(ReachMap, WithCollisionsASolutionCountsOnlyIfItsStateIsFree) {
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const KinematicChain kc = kr16();
  task::ReachOptions plain = coarse();
  task::ReachOptions o = coarse();
  auto cm = std::make_shared<collision::CollisionModel>(collision::CollisionModel::fromModel(model));
  cm->addObject("floor", collision::Geometry::halfSpace(), KDL::Frame(KDL::Vector(0, 0, -0.3)));
  o.acm = collision::adjacentPairs(*cm);
  o.acm.disable("base", "floor", collision::AcmReason::user);
  o.collision = cm;
  const task::ReachMap a = task::computeReachMap(kc, plain);
  task::ReachMap b = task::computeReachMap(kc, o);
  ASSERT_TRUE(b.result) << b.result.message;
  EXPECT_TRUE(b.summary.collisions_checked);
  EXPECT_FALSE(a.summary.collisions_checked);
  EXPECT_EQ(b.summary.collision_objects, std::vector<std::string>{"floor"});
  EXPECT_GT(b.summary.collision_rejected, 0u);
  EXPECT_LT(b.summary.reachable, a.summary.reachable);
  EXPECT_LT(b.summary.reached_targets, a.summary.reached_targets);
  for (std::size_t i = 0; i < a.voxels.size(); ++i) {
    EXPECT_LE(b.voxels[i].reached, a.voxels[i].reached);
    if (b.voxels[i].centre.z() < -0.3) EXPECT_EQ(b.voxels[i].reached, 0u) << "a voxel below the floor";
  }
  const task::ReportHeader header{"kr16ks.urdf", "kr16ks", "base_link", "tool0"};
  EXPECT_NE(task::reachSummaryText(header, b).find("collisions: checked: self-collision"), std::string::npos);
  EXPECT_NE(task::reachSummaryText(header, a).find("collisions: not checked"), std::string::npos);
  o.threads = 1;
  task::ReachMap one = task::computeReachMap(kc, o);
  EXPECT_EQ(task::reachCsv(one), task::reachCsv(b));
  EXPECT_EQ(one.summary.collision_rejected, b.summary.collision_rejected);
}

}  // namespace
}  // namespace kuka_kdl
