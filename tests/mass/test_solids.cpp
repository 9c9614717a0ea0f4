// Mass properties of primitives and compositions, against closed forms and against a point
// quadrature that shares no code with the library's inertia formulas.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/mass/solid_model.hpp>
#include <kuka_kdl/model/inertia.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace kuka_kdl::mass {
namespace {

Solid box(Eigen::Vector3d size, Eigen::Vector3d xyz = Eigen::Vector3d::Zero(),
          Eigen::Vector3d rpy = Eigen::Vector3d::Zero(), int sign = 1) {
  Solid s;
  s.shape = Solid::Shape::box;
  s.size = size;
  s.xyz = xyz;
  s.rpy = rpy;
  s.sign = sign;
  return s;
}

Solid cylinder(double r, double l, Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), int sign = 1) {
  Solid s;
  s.shape = Solid::Shape::cylinder;
  s.radius = r;
  s.length = l;
  s.xyz = xyz;
  s.sign = sign;
  return s;
}

TEST(Solids, ClosedForms) {
  const MassProperties b = compose({box({0.2, 0.4, 0.6})}, 12);
  EXPECT_NEAR(b.inertia(0, 0), 12.0 / 12 * (0.16 + 0.36), 1e-14);
  EXPECT_NEAR(b.inertia(2, 2), 12.0 / 12 * (0.04 + 0.16), 1e-14);
  const MassProperties c = compose({cylinder(0.1, 0.5)}, 4);
  EXPECT_NEAR(c.inertia(2, 2), 4 * 0.01 / 2, 1e-15);
  EXPECT_NEAR(c.inertia(0, 0), 4 * (3 * 0.01 + 0.25) / 12, 1e-15);
  Solid sphere;
  sphere.shape = Solid::Shape::sphere;
  sphere.radius = 0.3;
  EXPECT_NEAR(compose({sphere}, 5).inertia(1, 1), 0.4 * 5 * 0.09, 1e-15);
}

TEST(Solids, TubeEqualsCylinderMinusCore) {
  Solid tube;
  tube.shape = Solid::Shape::tube;
  tube.radius = 0.1;
  tube.inner_radius = 0.06;
  tube.length = 0.7;
  const MassProperties a = compose({tube}, 9);
  const MassProperties b = compose({cylinder(0.1, 0.7), cylinder(0.06, 0.7, Eigen::Vector3d::Zero(), -1)}, 9);
  EXPECT_LT((a.inertia - b.inertia).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT(b.com.norm(), 1e-15);
}

TEST(Solids, ParallelAxisAndRotation) {
  // Two equal boxes side by side = one box twice as long.
  const MassProperties two = compose({box({0.1, 0.2, 0.3}, {0.05, 0, 0}), box({0.1, 0.2, 0.3}, {-0.05, 0, 0})}, 2);
  const MassProperties one = compose({box({0.2, 0.2, 0.3})}, 2);
  EXPECT_LT((two.inertia - one.inertia).cwiseAbs().maxCoeff(), 1e-15);
  // A box rotated 90 deg about z swaps its x and y moments.
  const MassProperties rot = compose({box({0.1, 0.2, 0.3}, {0, 0, 0}, {0, 0, core::kPi / 2})}, 1);
  const MassProperties ref = compose({box({0.2, 0.1, 0.3})}, 1);
  EXPECT_LT((rot.inertia - ref.inertia).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Solids, DefectsAreRefused) {
  EXPECT_THROW(compose({box({0.1, -0.2, 0.3})}, 1), std::invalid_argument);
  EXPECT_THROW(compose({box({0.1, 0.1, 0.1}, {0, 0, 0}, {0, 0, 0}, -1)}, 1), std::invalid_argument);
  EXPECT_THROW(compose({box({0.1, 0.1, 0.1})}, 0), std::invalid_argument);
  EXPECT_THROW(compose({}, 1), std::invalid_argument);
}

// ---- independent quadrature of a whole link ------------------------------------------------------
// Each primitive is sampled by the midpoint rule in volume-preserving coordinates (u ∈ [0,1]³ mapped
// by the inverse of its cumulative volume), the points are posed in the link frame and their
// moments summed. No closed-form inertia formula is used.

Eigen::Vector3d samplePoint(const Solid& s, double u1, double u2, double u3) {
  using core::kTwoPi;
  switch (s.shape) {
    case Solid::Shape::box:
      return Eigen::Vector3d(u1 - 0.5, u2 - 0.5, u3 - 0.5).cwiseProduct(s.size);
    case Solid::Shape::cylinder:
    case Solid::Shape::tube: {
      const double ri2 = s.shape == Solid::Shape::tube ? s.inner_radius * s.inner_radius : 0.0;
      const double r = std::sqrt(ri2 + u1 * (s.radius * s.radius - ri2));
      return {r * std::cos(kTwoPi * u2), r * std::sin(kTwoPi * u2), (u3 - 0.5) * s.length};
    }
    case Solid::Shape::sphere: {
      const double r = s.radius * std::cbrt(u1), cz = 1 - 2 * u2, sz = std::sqrt(1 - cz * cz);
      return {r * sz * std::cos(kTwoPi * u3), r * sz * std::sin(kTwoPi * u3), r * cz};
    }
  }
  return Eigen::Vector3d::Zero();
}

MassProperties quadrature(const LinkSolids& link, int n) {
  double w_sum = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // ∫ r rᵀ (per unit density)
  for (const Solid& s : link.solids) {
    const Eigen::Matrix3d r = rpyMatrix(s.rpy);
    const double w = s.sign * s.relative_density * s.volume() / (double(n) * n * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const Eigen::Vector3d p = r * samplePoint(s, (i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n) + s.xyz;
          w_sum += w;
          first += w * p;
          second += w * p * p.transpose();
        }
  }
  const double rho = link.mass / w_sum;  // the same rule: the declared link mass fixes the density
  MassProperties mp;
  mp.mass = link.mass;
  mp.com = first / w_sum;
  const Eigen::Matrix3d sigma_c = rho * second - link.mass * mp.com * mp.com.transpose();
  mp.inertia = sigma_c.trace() * Eigen::Matrix3d::Identity() - sigma_c;
  return mp;
}

class SolidModelQuadrature : public ::testing::TestWithParam<std::string> {};

TEST_P(SolidModelQuadrature, CompositionAgreesWithPointQuadrature) {
  const SolidModel model = SolidModel::fromFile(test::urdfPath("solids/" + GetParam() + ".json"));
  for (const LinkSolids& link : model.links) {
    if (link.cad) continue;  // its inertial is not made of the solids
    const MassProperties exact = compose(link.solids, link.mass);
    const int n = 40;
    const MassProperties q = quadrature(link, n);
    SCOPED_TRACE(link.name);
    // The midpoint rule is exact for the first moments (linear in u) and errs by at most 1/n² of a
    // second moment (∫(u − ½)² du = 1/12 becomes (1 − 1/n²)/12).
    EXPECT_LT((exact.com - q.com).norm(), 1e-10);
    const double scale = exact.inertia.cwiseAbs().maxCoeff();
    EXPECT_LT((exact.inertia - q.inertia).cwiseAbs().maxCoeff(), 2.0 / (n * n) * scale);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, SolidModelQuadrature, ::testing::Values("kr16ks", "kr6"));

}  // namespace
}  // namespace kuka_kdl::mass
