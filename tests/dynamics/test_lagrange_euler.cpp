// The Lagrange–Euler trace model against KDL's recursive Newton–Euler (τ) and ChainDynParam (D), and
// identities that need neither: D symmetric positive definite, c = ∂P/∂q, q̇ᵀ·Ḋ·q̇ = 2·q̇ᵀ·h.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/dynamics/payload.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <random>

namespace kuka_kdl {
namespace {

const KDL::Vector kGravity = core::uprightGravity();

struct Case {
  std::string model;
  double payload;  // kg, 0.1 m in front of the flange
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.model << "_payload_" << c.payload;
}

KDL::RigidBodyInertia payloadBody(double kg) {
  return KDL::RigidBodyInertia(kg, KDL::Vector(0.1, 0, 0), KDL::RotationalInertia(0.02 * kg, 0.03 * kg, 0.03 * kg));
}

class LeVsRne : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    kc_ = RobotModel::fromFile(test::urdfPath(GetParam().model + ".urdf")).chain("base_link", "flange");
    with_payload_ = dynamics::withPayload(kc_.chain, payloadBody(GetParam().payload));
  }
  void randomState(std::mt19937_64& rng, KDL::JntArray& q, KDL::JntArray& qd, KDL::JntArray& qdd) const {
    for (unsigned i = 0; i < 6; ++i) {
      const model::JointLimits& l = kc_.joints[i].limits;
      q(i) = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
      qd(i) = std::uniform_real_distribution<double>(-l.velocity, l.velocity)(rng);
      qdd(i) = std::uniform_real_distribution<double>(-10, 10)(rng);
    }
  }
  KinematicChain kc_;
  KDL::Chain with_payload_;
};

TEST_P(LeVsRne, TorquesAndMassMatrixAgree) {
  SCOPED_TRACE(test::seedTrace());
  dynamics::LagrangeEuler le(kc_.chain, kGravity);
  if (GetParam().payload > 0) le.setPayload(payloadBody(GetParam().payload));
  KDL::ChainIdSolver_RNE rne(with_payload_, kGravity);
  KDL::ChainDynParam dyn(with_payload_, kGravity);
  std::mt19937_64 rng(test::testSeed() + 41);
  KDL::JntArray q(6), qd(6), qdd(6), tau(6);
  KDL::Wrenches none(with_payload_.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntSpaceInertiaMatrix m(6);
  double worst_tau = 0, worst_d = 0;
  const int n = test::testSamples(10000);
  for (int s = 0; s < n; ++s) {
    randomState(rng, q, qd, qdd);
    ASSERT_GE(rne.CartToJnt(q, qd, qdd, none, tau), 0);
    Eigen::VectorXd t;
    ASSERT_EQ(le.inverseDynamics(q, qd, qdd, t), 0);
    worst_tau = std::max(worst_tau, (t - tau.data).cwiseAbs().maxCoeff() / tau.data.cwiseAbs().maxCoeff());
    ASSERT_GE(dyn.JntToMass(q, m), 0);
    Eigen::MatrixXd d;
    le.massMatrix(q, d);
    worst_d = std::max(worst_d, (d - m.data).cwiseAbs().maxCoeff() / m.data.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_tau, 1e-10);
  EXPECT_LT(worst_d, 1e-10);
}

TEST_P(LeVsRne, IdentitiesThatNeedNoOtherSolver) {
  SCOPED_TRACE(test::seedTrace());
  dynamics::LagrangeEuler le(kc_.chain, kGravity);
  if (GetParam().payload > 0) le.setPayload(payloadBody(GetParam().payload));
  std::mt19937_64 rng(test::testSeed() + 43);
  KDL::JntArray q(6), qd(6), qdd(6);
  for (int s = 0; s < test::testSamples(500); ++s) {
    randomState(rng, q, qd, qdd);
    Eigen::MatrixXd d;
    le.massMatrix(q, d);
    // D symmetric positive definite.
    EXPECT_LT((d - d.transpose()).cwiseAbs().maxCoeff(), 1e-12 * d.cwiseAbs().maxCoeff());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d).eigenvalues().minCoeff(), 0);
    // c = ∂P/∂q (central differences).
    Eigen::VectorXd c;
    le.gravity(q, c);
    const double eps = 1e-6;
    for (unsigned i = 0; i < 6; ++i) {
      KDL::JntArray a = q, b = q;
      a(i) += eps;
      b(i) -= eps;
      const double fd = (le.potentialEnergy(a) - le.potentialEnergy(b)) / (2 * eps);
      EXPECT_NEAR(c(i), fd, 1e-6 * (1 + c.cwiseAbs().maxCoeff())) << i;
    }
    // q̇ᵀ·(Ḋ − 2C)·q̇ = 0, i.e. q̇ᵀ·Ḋ·q̇ = 2·q̇ᵀ·h, with Ḋ along q̇ by central differences.
    KDL::JntArray a = q, b = q;
    for (unsigned i = 0; i < 6; ++i) {
      a(i) += eps * qd(i);
      b(i) -= eps * qd(i);
    }
    Eigen::MatrixXd da, db;
    le.massMatrix(a, da);
    le.massMatrix(b, db);
    const Eigen::MatrixXd ddot = (da - db) / (2 * eps);
    Eigen::VectorXd h;
    le.coriolisCentrifugal(q, qd, h);
    const double lhs = qd.data.dot(ddot * qd.data), rhs = 2 * qd.data.dot(h);
    EXPECT_NEAR(lhs, rhs, 1e-5 * (1 + std::abs(rhs)));
  }
}

TEST_P(LeVsRne, TipWrenchIsJacobianTransposeTimesForce) {
  // RNE with f_ext on the last segment against τ − Jᵀ·F of the Lagrange–Euler model (its own Jacobian),
  // and that Jacobian against KDL's.
  SCOPED_TRACE(test::seedTrace());
  dynamics::LagrangeEuler le(with_payload_, kGravity);  // the payload as a fixed segment, the wrench on it
  KDL::ChainIdSolver_RNE rne(with_payload_, kGravity);
  KDL::ChainJntToJacSolver jac(with_payload_);
  std::mt19937_64 rng(test::testSeed() + 47);
  std::uniform_real_distribution<double> w(-200, 200);
  KDL::JntArray q(6), qd(6), qdd(6), tau(6);
  for (int s = 0; s < test::testSamples(2000); ++s) {
    randomState(rng, q, qd, qdd);
    const KDL::Wrench f(KDL::Vector(w(rng), w(rng), w(rng)), KDL::Vector(w(rng), w(rng), w(rng)) / 10);
    KDL::Wrenches ext(with_payload_.getNrOfSegments(), KDL::Wrench::Zero());
    ext.back() = f;
    ASSERT_GE(rne.CartToJnt(q, qd, qdd, ext, tau), 0);
    Eigen::VectorXd t;
    le.inverseDynamics(q, qd, qdd, f, t);
    ASSERT_LT((t - tau.data).cwiseAbs().maxCoeff(), 1e-10 * tau.data.cwiseAbs().maxCoeff()) << s;
    KDL::Jacobian kj(6);
    jac.JntToJac(q, kj);
    Eigen::MatrixXd lj;
    le.tipJacobian(q, lj);
    ASSERT_LT((lj - kj.data).cwiseAbs().maxCoeff(), 1e-12) << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, LeVsRne,
                         ::testing::Values(Case{"kr16ks", 0}, Case{"kr16ks", 16}, Case{"kr6", 0}, Case{"kr6", 6}),
                         [](const auto& info) {
                           return info.param.model + (info.param.payload > 0 ? "_payload" : "");
                         });

TEST(LagrangeEuler, PrismaticAndFixedSegmentsAndTheTensor) {
  // A chain with a prismatic joint, a rotated fixed segment with mass and a non-trivial base offset.
  KDL::Chain c;
  c.addSegment(KDL::Segment("offset", KDL::Joint(KDL::Joint::None),
                            KDL::Frame(KDL::Rotation::RPY(0.2, 0.1, 0.3), KDL::Vector(0.1, 0, 0.3))));
  c.addSegment(KDL::Segment(
      "a", KDL::Joint("j1", KDL::Vector(0, 0, 0), KDL::Vector(0, 0, 1), KDL::Joint::RotAxis),
      KDL::Frame(KDL::Vector(0.3, 0, 0.2)),
      KDL::RigidBodyInertia(3, KDL::Vector(0.1, 0.05, 0), KDL::RotationalInertia(0.1, 0.2, 0.15, 0.01, 0, 0.02))));
  c.addSegment(
      KDL::Segment("b", KDL::Joint("j2", KDL::Vector(0, 0, 0), KDL::Vector(1, 1, 0), KDL::Joint::TransAxis),
                   KDL::Frame(KDL::Vector(0, 0.2, 0)),
                   KDL::RigidBodyInertia(2, KDL::Vector(0, 0.1, 0.05), KDL::RotationalInertia(0.05, 0.06, 0.07))));
  c.addSegment(
      KDL::Segment("fixed", KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Rotation::RotX(0.7), KDL::Vector(0, 0, 0.3)),
                   KDL::RigidBodyInertia(1, KDL::Vector(0.02, 0, 0.1), KDL::RotationalInertia(0.01, 0.02, 0.03))));
  c.addSegment(
      KDL::Segment("d", KDL::Joint("j3", KDL::Vector(0.1, 0, 0), KDL::Vector(0, 1, 0), KDL::Joint::RotAxis),
                   KDL::Frame(KDL::Vector(0.4, 0, 0)),
                   KDL::RigidBodyInertia(1.5, KDL::Vector(0.2, 0, 0), KDL::RotationalInertia(0.02, 0.05, 0.05))));
  dynamics::LagrangeEuler le(c, kGravity);
  KDL::ChainIdSolver_RNE rne(c, kGravity);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> d(-2, 2);
  KDL::JntArray q(3), qd(3), qdd(3), tau(3);
  KDL::Wrenches none(c.getNrOfSegments(), KDL::Wrench::Zero());
  for (int s = 0; s < 1000; ++s) {
    for (unsigned i = 0; i < 3; ++i) {
      q(i) = d(rng);
      qd(i) = d(rng);
      qdd(i) = d(rng);
    }
    rne.CartToJnt(q, qd, qdd, none, tau);
    Eigen::VectorXd t;
    le.inverseDynamics(q, qd, qdd, t);
    ASSERT_LT((t - tau.data).cwiseAbs().maxCoeff(), 1e-10 * (1 + tau.data.cwiseAbs().maxCoeff())) << s;
    // h_i = q̇ᵀ·H_i·q̇ with H_i symmetric (Eq. 18).
    std::vector<Eigen::MatrixXd> h;
    le.coriolisTensor(q, h);
    Eigen::VectorXd hv;
    le.coriolisCentrifugal(q, qd, hv);
    for (unsigned i = 0; i < 3; ++i) {
      EXPECT_LT((h[i] - h[i].transpose()).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_NEAR(qd.data.dot(h[i] * qd.data), hv(i), 1e-12);
    }
  }
  KDL::JntArray wrong(2);
  Eigen::VectorXd out;
  EXPECT_EQ(le.gravity(wrong, out), -1);
}

}  // namespace
}  // namespace kuka_kdl
