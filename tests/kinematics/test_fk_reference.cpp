// Forward kinematics of the shipped models against the published sanity values.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames_io.hpp>

#include <cmath>

namespace kuka_kdl {
namespace {

using core::kDeg;

KDL::Frame fk(const RobotModel& m, const std::string& tip, const std::vector<double>& deg) {
  const KinematicChain kc = m.chain("base_link", tip);
  KDL::JntArray q(kc.dof());
  for (unsigned i = 0; i < kc.dof(); ++i) q(i) = deg[i] * kDeg;
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive solver(kc.chain);
  EXPECT_GE(solver.JntToCart(q, f), 0);
  return f;
}

struct Row {
  std::string name, point;
  std::vector<double> q;
  KDL::Vector p;
};

std::vector<Row> sanityRows() {
  std::vector<Row> rows;
  for (const auto& r : test::readTable(test::dataPath("fk_sanity_kr16.csv"))) {
    Row row;
    row.name = r[0];
    for (int i = 1; i <= 6; ++i) row.q.push_back(std::stod(r[static_cast<std::size_t>(i)]));
    row.point = r[7];
    row.p = KDL::Vector(std::stod(r[8]), std::stod(r[9]), std::stod(r[10]));
    rows.push_back(row);
  }
  return rows;
}

TEST(FkReference, Kr16SanityValues) {
  const RobotModel m = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  const auto rows = sanityRows();
  ASSERT_EQ(rows.size(), 6u);
  for (const Row& r : rows) {
    const KDL::Frame f = fk(m, r.point == "wrist" ? "link_4" : "flange", r.q);
    EXPECT_LT(core::norm(f.p - r.p), 0.5e-3) << r.name << " " << r.point << ": " << f.p;
  }
}

TEST(FkReference, Kr6SharesTheArmAndHasItsOwnFlange) {
  const RobotModel m = RobotModel::fromFile(test::urdfPath("kr6.urdf"));
  for (const Row& r : sanityRows())
    if (r.point == "wrist") EXPECT_LT(core::norm(fk(m, "link_4", r.q).p - r.p), 0.5e-3) << r.name;
  // c4 = 0.115 (docs/kuka_data.md §1, inferred): flange 0.115 m beyond the wrist centre along the forearm.
  EXPECT_LT(core::norm(fk(m, "flange", {0, 0, 0, 0, 0, 0}).p - KDL::Vector(1.725, 0, 0.640)), 1e-12);
  EXPECT_LT(core::norm(fk(m, "flange", {0, -90, 90, 0, 0, 0}).p - KDL::Vector(1.045, 0, 1.320)), 1e-12);
}

TEST(FkReference, OrientationAtHome) {
  const RobotModel m = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  // Flange frame: x out of the flange; at HOME it is the base frame's orientation.
  const KDL::Frame flange = fk(m, "flange", {0, -90, 90, 0, 0, 0});
  EXPECT_LT(test::rotationError(flange, KDL::Frame(flange.p)), 1e-12);
  // tool0 (REP-199): z out of the flange.
  const KDL::Frame tool0 = fk(m, "tool0", {0, -90, 90, 0, 0, 0});
  EXPECT_LT(core::norm(tool0.M.UnitZ() - KDL::Vector(1, 0, 0)), 1e-12);
  // A5 = +90 points the tool down.
  EXPECT_LT(core::norm(fk(m, "tool0", {0, -90, 90, 0, 90, 0}).M.UnitZ() - KDL::Vector(0, 0, -1)), 1e-12);
}

TEST(FkReference, AxisSignsFollowKuka) {
  const RobotModel m = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  // A1 = +30 deg turns clockwise seen from above: the wrist goes to negative y.
  const KDL::Frame w = fk(m, "link_4", {30, -90, 90, 0, 0, 0});
  EXPECT_LT(w.p.y(), -0.4);
  EXPECT_NEAR(std::atan2(w.p.y(), w.p.x()), -30 * kDeg, 1e-12);
  // A2 negative lifts the arm, A3 positive lowers the forearm.
  EXPECT_GT(fk(m, "link_4", {0, -10, 0, 0, 0, 0}).p.z(), 0.64);
  EXPECT_LT(fk(m, "link_4", {0, 0, 10, 0, 0, 0}).p.z(), 0.64);
}

}  // namespace
}  // namespace kuka_kdl
