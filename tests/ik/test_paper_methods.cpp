// The two papers' inverse kinematics: their printed equations evaluated as printed (where and why
// they fail), and their methods done right (ChainIkSolverPos_Paul, ChainIkSolverPos_Quadratic),
// cross-checked branch by branch against the OPW closed form, with which they share no solving code.
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/ik/chainiksolverpos_paul.hpp>
#include <kuka_kdl/ik/chainiksolverpos_quadratic.hpp>
#include <kuka_kdl/kinematics/dh.hpp>
#include <kuka_kdl/model/robot_model.hpp>
// quadraticArm is the private kernel's (src/ik/kernels/quadratic_kernel.hpp): tests/CMakeLists.txt gives the IK
// tests the source root as an include path, for the kernels' own tests only.
#include <kuka_kdl/core/constants.hpp>
#include "src/ik/kernels/quadratic_kernel.hpp"

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <cstdio>
#include <random>

namespace kuka_kdl {
namespace {

using core::kDeg;

KinematicChain chainOf(const std::string& model) {
  return RobotModel::fromFile(test::urdfPath(model + ".urdf")).chain("base_link", "tool0");
}

KDL::Frame fk(const KDL::Chain& c, const double* q) {
  KDL::JntArray j(6);
  for (unsigned i = 0; i < 6; ++i) j(i) = q[i];
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive(c).JntToCart(j, f);
  return f;
}

// ---- the three closed forms agree --------------------------------------------------------------

class ThreeClosedForms : public ::testing::TestWithParam<std::string> {};

TEST_P(ThreeClosedForms, SameBranchesOnRandomTargets) {
  SCOPED_TRACE(test::seedTrace());
  const KinematicChain kc = chainOf(GetParam());
  ChainIkSolverPos_OPW opw(kc.chain, kc.lowerLimits(), kc.upperLimits());
  ChainIkSolverPos_Paul paul(kc.chain, kc.lowerLimits(), kc.upperLimits());
  ChainIkSolverPos_Quadratic quad(kc.chain, kc.lowerLimits(), kc.upperLimits());
  ASSERT_TRUE(paul.extraction().ok) << paul.extraction().message;
  ASSERT_TRUE(quad.extraction().ok) << quad.extraction().message;
  std::mt19937_64 rng(test::testSeed() + 31);
  const int n = test::testSamples(100000);
  double worst = 0, worst_p = 0, worst_r = 0;
  for (int s = 0; s < n; ++s) {
    double q[6];
    for (unsigned i = 0; i < 6; ++i)
      q[i] = std::uniform_real_distribution<double>(kc.joints[i].limits.lower, kc.joints[i].limits.upper)(rng);
    const KDL::Frame target = fk(kc.chain, q);
    KDL::JntArray seed(6);
    for (unsigned i = 0; i < 6; ++i) seed(i) = q[i];
    ik::IkSolutionSet a, b, c;
    const int ca = opw.CartToJntAll(target, a, &seed);
    ASSERT_EQ(paul.CartToJntAll(target, b, &seed), ca) << "sample " << s;
    ASSERT_EQ(quad.CartToJntAll(target, c, &seed), ca) << "sample " << s;
    for (int k = 0; k < 8; ++k) {
      ASSERT_EQ(a.solutions[k].valid, b.solutions[k].valid) << "sample " << s << " branch " << k;
      ASSERT_EQ(a.solutions[k].valid, c.solutions[k].valid) << "sample " << s << " branch " << k;
      if (!a.solutions[k].valid) continue;
      EXPECT_EQ(a.solutions[k].status, b.solutions[k].status);
      EXPECT_EQ(a.solutions[k].status, c.solutions[k].status);
      for (int i = 0; i < 6; ++i) {
        worst = std::max({worst, std::abs(std::remainder(a.solutions[k].q[i] - b.solutions[k].q[i], 2 * M_PI)),
                          std::abs(std::remainder(a.solutions[k].q[i] - c.solutions[k].q[i], 2 * M_PI))});
      }
      for (const ik::IkSolutionSet* set : {&b, &c}) {
        const KDL::Frame f = fk(kc.chain, set->solutions[k].q.data());
        const double ep = test::translationError(f, target);
        if (ep > 1e-10 && ep > 0.5 * worst_p)
          std::printf("%s sample %d branch %d: %.3g m; q = %.6f %.6f %.6f\n", set == &b ? "paul" : "quadratic", s, k,
                      ep, q[0], q[1], q[2]);
        worst_p = std::max(worst_p, ep);
        worst_r = std::max(worst_r, test::rotationError(f, target));
      }
    }
  }
  EXPECT_LT(worst_p, 1e-10);
  EXPECT_LT(worst_r, 1e-10);
  // Branch by branch the same joint values; near the singular set the free joints differ by round-off
  // amplified by 1/sin θ5, hence the looser bound on the angles than on the poses.
  EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Models, ThreeClosedForms, ::testing::Values("kr16ks", "kr6"));

// ---- the welding paper's printed equations (Dahari & Tan, Eq. 6, 27–58) -----------------------

// Its Table I with free lengths; positions by Eq. 1 (shared: the D-H kernel is checked elsewhere).
Eigen::Isometry3d tableI(const double t[6], double a1, double a2, double d3) {
  const kinematics::DhRow rows[6] = {{0, a1, 90 * kDeg, 0, 1}, {0, a2, 0, 0, 1},        {d3, 0, 90 * kDeg, 0, 1},
                                     {0, 0, -90 * kDeg, 0, 1}, {0, 0, 90 * kDeg, 0, 1}, {0, 0, 0, 0, 1}};
  return kinematics::dhForward(rows, t, 6, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
}

TEST(WeldingPaperIk, Eq30IsUndefinedForTheRealArm) {
  // θ2 = sin⁻¹(Pz/a2): the KR 16's flange is 1.32 m up at HOME and a2 (the upper arm) is 0.68 m.
  const KinematicChain kc = chainOf("kr16ks");
  const double home[6] = {0, -90 * kDeg, 90 * kDeg, 0, 0, 0};
  const double pz = fk(kc.chain, home).p.z();
  EXPECT_GT(pz / 0.68, 1.0);
  EXPECT_TRUE(std::isnan(std::asin(pz / 0.68)));
}

TEST(WeldingPaperIk, Eq38DoesNotHoldOnItsOwnModel) {
  // (PxC1 + PyS1 − a1)·C23 + Pz·S23 − a2·C2 = 0 is printed as element (1,4) of A3⁻¹A2⁻¹A1⁻¹·T, but on
  // Table I's own model it equals a2·(C3 − C2), zero only when θ3 = ±θ2.
  const double a1 = 0.26, a2 = 0.68, d3 = 0.67;
  const double t[6] = {0.4, -0.7, 1.1, 0.3, 0.5, -0.2};
  const Eigen::Vector3d p = tableI(t, a1, a2, d3).translation();
  const double c1 = std::cos(t[0]), s1 = std::sin(t[0]), c2 = std::cos(t[1]);
  const double c23 = std::cos(t[1] + t[2]), s23 = std::sin(t[1] + t[2]);
  const double eq38 = (p.x() * c1 + p.y() * s1 - a1) * c23 + p.z() * s23 - a2 * c2;
  EXPECT_NEAR(eq38, a2 * (std::cos(t[2]) - c2), 1e-12);
  EXPECT_GT(std::abs(eq38), 0.1);
}

TEST(WeldingPaperIk, Eq40GivesTheSameC23ForEveryConfiguration) {
  // C23 = √((Pz² − a2² + (PxC1 + PyS1 − a1)²)/(2·Pz²)): on Table I's model the numerator is
  // a2²S2² − a2² + a2²C2² = 0, so Eq. 40 says θ23 = 90° whatever the arm does. (Eq. 54, its "summary",
  // also drops the square root.)
  const double a1 = 0.26, a2 = 0.68, d3 = 0.67;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int s = 0; s < 100; ++s) {
    double t[6];
    for (double& v : t) v = d(rng);
    const Eigen::Vector3d p = tableI(t, a1, a2, d3).translation();
    const double kappa = p.x() * std::cos(t[0]) + p.y() * std::sin(t[0]) - a1;
    EXPECT_NEAR(p.z() * p.z() - a2 * a2 + kappa * kappa, 0.0, 1e-12);
  }
}

TEST(WeldingPaperIk, Eq35LosesTheSignOfTheta1) {
  // θ1 = cos⁻¹((Px(a2C2 + a1) − Py·d3)/(Px² + Py²)) is always in [0, π].
  const double a1 = 0.26, a2 = 0.68, d3 = 0.67;
  const double t[6] = {-0.6, 0.3, 0.2, 0, 0, 0};
  const Eigen::Vector3d p = tableI(t, a1, a2, d3).translation();
  const double eq35 = std::acos((p.x() * (a2 * std::cos(t[1]) + a1) - p.y() * d3) / (p.x() * p.x() + p.y() * p.y()));
  EXPECT_NEAR(eq35, 0.6, 1e-9);  // the right magnitude, the wrong sign
}

// ---- the KR 6 chapter's printed equations (Archila Díaz et al., Eq. 3–6) ------------------------

TEST(Kr6ChapterIk, SinInverseLosesTheQuadrant) {
  // An upper arm leaning back past vertical: the chapter's θ1 = 120°. sin⁻¹ of the root gives 60°.
  const double l3 = 0.68, l4 = 0.670914;
  const double t1 = 120 * kDeg, t12 = 10 * kDeg;
  const double x = l3 * std::cos(t1) + l4 * std::cos(t12), z = l3 * std::sin(t1) + l4 * std::sin(t12);
  const double D = l4 * l4 - l3 * l3 - x * x - z * z;
  const double A = 4 * x * x * l3 * l3 + 4 * z * z * l3 * l3, B = 4 * z * l3 * D, C = D * D - 4 * x * x * l3 * l3;
  bool printed_finds_it = false;
  for (const double sgn : {1.0, -1.0}) {
    const double s = (-B + sgn * std::sqrt(B * B - 4 * A * C)) / (2 * A);
    printed_finds_it = printed_finds_it || std::abs(std::asin(s) - t1) < 1e-9;
  }
  EXPECT_FALSE(printed_finds_it);
  std::array<std::array<double, 2>, 2> sol{};
  ASSERT_EQ(ik::quadraticArm(x, z, l3, l4, sol), 2);
  bool repaired_finds_it = false;
  for (const auto& s : sol)
    repaired_finds_it = repaired_finds_it || (std::abs(s[0] - t1) < 1e-9 && std::abs(s[1] - t12) < 1e-9);
  EXPECT_TRUE(repaired_finds_it);
}

TEST(Kr6ChapterIk, Eq6WithCapitalDIsWrong) {
  // b = 4·Z·L4·D as printed: its roots are not the forearm's sines; with d = L3² − L4² − X² − Z² they are.
  const double l3 = 0.68, l4 = 0.670914;
  const double t1 = 40 * kDeg, t12 = -30 * kDeg;
  const double x = l3 * std::cos(t1) + l4 * std::cos(t12), z = l3 * std::sin(t1) + l4 * std::sin(t12);
  const double D = l4 * l4 - l3 * l3 - x * x - z * z, d = l3 * l3 - l4 * l4 - x * x - z * z;
  const double a = 4 * x * x * l4 * l4 + 4 * z * z * l4 * l4, c = d * d - 4 * x * x * l4 * l4;
  const auto hasRoot = [&](double b) {
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return false;
    for (const double sgn : {1.0, -1.0})
      if (std::abs((-b + sgn * std::sqrt(disc)) / (2 * a) - std::sin(t12)) < 1e-9) return true;
    return false;
  };
  EXPECT_FALSE(hasRoot(4 * z * l4 * D));
  EXPECT_TRUE(hasRoot(4 * z * l4 * d));
}

TEST(PaulSolver, DerivesTheDhTableOfTheArm) {
  // The D-H table the solver derives from the chain is kuka_kdl's table (tests/data/dh_kr16_arm.csv).
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "flange");
  ChainIkSolverPos_Paul paul(kc.chain);
  ASSERT_TRUE(paul.extraction().ok);
  const auto rows = test::readTable(test::dataPath("dh_kr16_arm.csv"));
  ASSERT_EQ(rows.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    const kinematics::DhRow& r = paul.dhArm().rows[i];
    EXPECT_NEAR(r.d, rows[i][1] == "c4" ? 0.158 : std::stod(rows[i][1]), 1e-12) << i;
    EXPECT_NEAR(r.a, std::stod(rows[i][2]), 1e-12) << i;
    EXPECT_NEAR(r.alpha, std::stod(rows[i][3]) * kDeg, 1e-12) << i;
    EXPECT_NEAR(r.offset, std::stod(rows[i][4]) * kDeg, 1e-12) << i;
    EXPECT_EQ(r.sign, std::stod(rows[i][5])) << i;
  }
}

}  // namespace
}  // namespace kuka_kdl
