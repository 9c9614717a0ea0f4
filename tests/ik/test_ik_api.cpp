// The 0.3 surface of the IK area: the deprecated 0.2 names still name the same types, the top-level
// names are the kuka_kdl::ik ones, and every solver is complete when its constructor returns (no
// second init step), with both constructor forms, copies included.
#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <type_traits>

namespace kuka_kdl {
namespace {

// The deprecated aliases (a warning for users, by design; silenced for this check only).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
static_assert(std::is_same_v<ik::OpwSolverOptions, ik::SolverOptions>);
static_assert(std::is_same_v<ik::OpwTolerances, ik::Tolerances>);
TEST(IkApi, DeprecatedToIsometryIsCoreToEigen) {
  const KDL::Frame f(KDL::Rotation::RPY(0.1, -0.2, 0.3), KDL::Vector(1, 2, 3));
  EXPECT_TRUE(ik::toIsometry(f).isApprox(core::toEigen(f), 0.0));
}
#pragma GCC diagnostic pop

// Top-level names (README "Namespaces") are the kuka_kdl::ik ones.
static_assert(std::is_same_v<kuka_kdl::ChainIkSolverPos_Analytic, ik::ChainIkSolverPos_Analytic>);
static_assert(std::is_same_v<kuka_kdl::ChainIkSolverPos_OPW, ik::ChainIkSolverPos_OPW>);
static_assert(std::is_same_v<kuka_kdl::ChainIkSolverPos_Paul, ik::ChainIkSolverPos_Paul>);
static_assert(std::is_same_v<kuka_kdl::ChainIkSolverPos_Quadratic, ik::ChainIkSolverPos_Quadratic>);
static_assert(std::is_same_v<kuka_kdl::IkSolverHandle, ik::IkSolverHandle>);
static_assert(std::is_same_v<kuka_kdl::IkLimits, ik::IkLimits>);
static_assert(std::is_same_v<ik::ChainIkSolverPos_Analytic::Options, ik::SolverOptions>);
static_assert(std::is_base_of_v<ik::ChainIkSolverPos_Analytic, ik::ChainIkSolverPos_OPW>);
static_assert(std::is_base_of_v<KDL::ChainIkSolverPos, ik::ChainIkSolverPos_Analytic>);

// The KDL-style constructor signatures of 0.2, for each method.
template <class S>
constexpr bool hasTheConstructors() {
  using J = const KDL::JntArray&;
  using O = const ik::SolverOptions&;
  return std::is_constructible_v<S, const KDL::Chain&, J, J> &&
         std::is_constructible_v<S, const KDL::Chain&, J, J, J> &&
         std::is_constructible_v<S, const KDL::Chain&, J, J, J, O> && std::is_constructible_v<S, const KDL::Chain&> &&
         std::is_constructible_v<S, const KDL::Chain&, O> && !std::is_convertible_v<const KDL::Chain&, S> &&
         !std::is_default_constructible_v<S> && std::is_copy_constructible_v<S>;
}
static_assert(hasTheConstructors<ik::ChainIkSolverPos_OPW>());
static_assert(hasTheConstructors<ik::ChainIkSolverPos_Paul>());
static_assert(hasTheConstructors<ik::ChainIkSolverPos_Quadratic>());

// Solves one target right after construction (no updateInternalDataStructures() call) and checks it by FK.
template <class S>
void usableRightAway(const S& built, const KinematicChain& kc, const char* name) {
  S solver = built;  // a copy is as complete as the original
  EXPECT_STREQ(solver.name(), name);
  EXPECT_TRUE(solver.extraction().ok) << solver.extraction().message;
  EXPECT_TRUE(solver.rebuildError().empty());
  const double qv[6] = {0.3, -1.2, 1.4, 0.5, 0.8, -0.4};
  KDL::JntArray q(6), out(6), seed(6);
  for (unsigned i = 0; i < 6; ++i) q(i) = qv[i];
  KDL::Frame target, reached;
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  fk.JntToCart(q, target);
  ASSERT_EQ(solver.CartToJnt(seed, target, out), KDL::SolverI::E_NOERROR) << name;
  fk.JntToCart(out, reached);
  EXPECT_LT(test::translationError(target, reached), 1e-9) << name;
  EXPECT_LT(test::rotationError(target, reached), 1e-9) << name;
}

TEST(IkApi, EverySolverIsCompleteWhenConstructed) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "tool0");
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits(), v = kc.velocityLimits();
  usableRightAway(ik::ChainIkSolverPos_OPW(kc.chain, lo, hi), kc, "opw");
  usableRightAway(ik::ChainIkSolverPos_OPW(kc.chain, lo, hi, v, ik::SolverOptions{}), kc, "opw");
  usableRightAway(ik::ChainIkSolverPos_OPW(kc.chain), kc, "opw");
  usableRightAway(ik::ChainIkSolverPos_Paul(kc.chain, lo, hi), kc, "paul");
  usableRightAway(ik::ChainIkSolverPos_Paul(kc.chain), kc, "paul");
  usableRightAway(ik::ChainIkSolverPos_Quadratic(kc.chain, lo, hi, v), kc, "quadratic");
  usableRightAway(ik::ChainIkSolverPos_Quadratic(kc.chain, ik::SolverOptions{}), kc, "quadratic");
  // Paul's D-H table is there as well.
  const ik::ChainIkSolverPos_Paul paul(kc.chain);
  EXPECT_DOUBLE_EQ(paul.dhArm().rows[1].a, paul.model().g.c2);
}

TEST(IkApi, TheModelHoldsOnlyParametersAndDerivesTheRest) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "tool0");
  const ik::OpwExtraction e = ik::extractOpwModel(kc.chain);
  ASSERT_TRUE(e.ok);
  const ik::OpwModel& m = e.model;
  EXPECT_DOUBLE_EQ(m.forearmLength(), std::hypot(m.g.c3, m.g.a2));
  EXPECT_DOUBLE_EQ(m.forearmAngle(), std::atan2(m.g.a2, m.g.c3));
  EXPECT_TRUE((m.baseInverse() * m.base).isApprox(Eigen::Isometry3d::Identity(), 1e-15));
  EXPECT_TRUE((m.tool * m.toolInverse()).isApprox(Eigen::Isometry3d::Identity(), 1e-15));
}

}  // namespace
}  // namespace kuka_kdl

// The base class is not copyable by users (a sliced copy could outlive a makeIkSolver handle's chain);
// the solver classes are.
static_assert(!std::is_copy_constructible_v<kuka_kdl::ik::ChainIkSolverPos_Analytic>);
static_assert(std::is_copy_constructible_v<kuka_kdl::ik::ChainIkSolverPos_OPW>);
