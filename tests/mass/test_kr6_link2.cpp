// KR 6 link 2 from the chapter's Solid Edge data (Table 1, Table 2): the product-of-inertia sign
// convention, the parallel-axis transfer, the rotation into the URDF link frame, and why the
// chapter's Table 3 cannot be the pseudo-inertia of any real body.
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/mass/solid_model.hpp>
#include <kuka_kdl/model/inertia.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <map>

namespace kuka_kdl::mass {
namespace {

std::map<std::string, std::vector<double>> chapterData() {
  return test::readKeyedNumbers(test::dataPath("kr6_chapter_link2.txt"));
}

Eigen::Vector3d v3(const std::vector<double>& v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

CadMassReport table1(CadMassReport::ProductConvention convention) {
  const auto d = chapterData();
  CadMassReport c;
  c.mass = d.at("table1_mass")[0];
  c.moments = v3(d.at("table1_moments"));
  c.products = v3(d.at("table1_products"));
  c.convention = convention;
  c.centroid = v3(d.at("table1_centroid"));
  c.link_origin = v3(d.at("table2_joint"));
  c.link_from_cad << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // link x = CAD z (arm), y = CAD x (A2 axis), z = CAD y
  return c;
}

TEST(Kr6Link2, SolidEdgePrintsProductsAsPositiveIntegrals) {
  // Read as +∫xy dm, the products shrink to almost nothing at the centroid (a nearly symmetric arm)...
  const MassProperties integral = table1(CadMassReport::ProductConvention::integral).centroidalInCad();
  EXPECT_NEAR(integral.inertia(0, 1), -0.00293766, 1e-7);
  EXPECT_NEAR(integral.inertia(0, 2), 0.716572, 1e-6);
  EXPECT_NEAR(integral.inertia(1, 2), 0.146231, 1e-6);
  EXPECT_TRUE(model::checkInertia(integral.mass, integral.com, integral.inertia).physical());
  // ...read as tensor entries, the centroidal tensor is indefinite: no body has it.
  const MassProperties tensor = table1(CadMassReport::ProductConvention::tensor).centroidalInCad();
  const model::InertiaCheck bad = model::checkInertia(tensor.mass, tensor.com, tensor.inertia);
  EXPECT_FALSE(bad.positive_definite);
  EXPECT_NEAR(bad.principal_moments(0), -64.6272, 1e-3);
}

TEST(Kr6Link2, SteinerTransferElementByElement) {
  // Independent of the library's matrix form: Ixx_c = Ixx − m(yc² + zc²), P_xy,c = P_xy − m·xc·yc.
  const auto d = chapterData();
  const double m = d.at("table1_mass")[0];
  const Eigen::Vector3d I = v3(d.at("table1_moments")), P = v3(d.at("table1_products")),
                        c = v3(d.at("table1_centroid"));
  const double ixx = I(0) - m * (c(1) * c(1) + c(2) * c(2));
  const double iyy = I(1) - m * (c(0) * c(0) + c(2) * c(2));
  const double izz = I(2) - m * (c(0) * c(0) + c(1) * c(1));
  const double pxy = P(0) - m * c(0) * c(1), pxz = P(1) - m * c(0) * c(2), pyz = P(2) - m * c(1) * c(2);
  const MassProperties lib = table1(CadMassReport::ProductConvention::integral).centroidalInCad();
  EXPECT_NEAR(lib.inertia(0, 0), ixx, 1e-12);
  EXPECT_NEAR(lib.inertia(1, 1), iyy, 1e-12);
  EXPECT_NEAR(lib.inertia(2, 2), izz, 1e-12);
  EXPECT_NEAR(lib.inertia(0, 1), -pxy, 1e-12);
  EXPECT_NEAR(lib.inertia(0, 2), -pxz, 1e-12);
  EXPECT_NEAR(lib.inertia(1, 2), -pyz, 1e-12);
  // The body is slender along CAD z: that is the arm's length direction, so A2 is along CAD x.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(lib.inertia);
  EXPECT_NEAR(eig.eigenvalues()(0), 0.851779, 1e-6);
  EXPECT_NEAR(eig.eigenvalues()(1), 8.95518, 1e-5);
  EXPECT_NEAR(eig.eigenvalues()(2), 9.05248, 1e-5);
  EXPECT_GT(std::abs(eig.eigenvectors()(2, 0)), std::cos(6 * core::kPi / 180));  // long axis within 6 deg of CAD z
}

TEST(Kr6Link2, InTheUrdfLinkFrame) {
  const MassProperties link = table1(CadMassReport::ProductConvention::integral).inLinkFrame();
  // Taken literally, Table 2's point puts the centroid 0.2 m along the arm from A2 and 0.3661 m along
  // the A2 axis, outside the arm: its CAD x is only a point on the axis (urdf/README.md).
  EXPECT_NEAR(link.com.x(), 0.2, 1e-12);
  EXPECT_NEAR(link.com.y(), -0.3661, 1e-12);
  EXPECT_NEAR(link.com.z(), 0.0, 1e-12);
  // The shipped model puts the link origin on the axis in the centroid's plane: same tensor, com (0.2, 0, 0).
  const SolidModel shipped = SolidModel::fromFile(test::urdfPath("solids/kr6.json"));
  const LinkSolids* l2 = shipped.findLink("link_2");
  ASSERT_TRUE(l2 && l2->cad);
  const MassProperties used = l2->massProperties();
  EXPECT_NEAR(used.com.x(), 0.2, 1e-12);
  EXPECT_NEAR(used.com.y(), 0.0, 1e-12);
  EXPECT_NEAR(used.com.z(), 0.0, 1e-12);
  EXPECT_LT((used.inertia - link.inertia).cwiseAbs().maxCoeff(), 1e-12);
  // Permuted axes: link (x, y, z) = CAD (z, x, y).
  const MassProperties cad = table1(CadMassReport::ProductConvention::integral).centroidalInCad();
  EXPECT_NEAR(link.inertia(0, 0), cad.inertia(2, 2), 1e-12);
  EXPECT_NEAR(link.inertia(1, 1), cad.inertia(0, 0), 1e-12);
  EXPECT_NEAR(link.inertia(0, 1), cad.inertia(2, 0), 1e-12);
  EXPECT_NEAR(link.inertia(1, 2), cad.inertia(0, 1), 1e-12);
  // The chapter's own 2r2 = (0, 0.2, 0.366) is the same offset in its link-2 axes
  // (x_ch = −y_cad, y_ch = z_cad, z_ch = −x_cad), to its 3 printed decimals.
  const auto d = chapterData();
  Eigen::Matrix3d ch_from_cad;
  ch_from_cad << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  const Eigen::Vector3d offset = ch_from_cad * (v3(d.at("table1_centroid")) - v3(d.at("table2_joint")));
  EXPECT_LT((offset - v3(d.at("r2"))).cwiseAbs().maxCoeff(), 0.0005);
}

TEST(Kr6Link2, Table3IsNotThePseudoInertiaOfAnyBody) {
  const auto d = chapterData();
  Eigen::Matrix4d t3;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) t3(r, k) = d.at("table3_row" + std::to_string(r + 1))[static_cast<std::size_t>(k)];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(t3);
  EXPECT_NEAR(eig.eigenvalues()(0), -11.8859, 1e-3);  // a real body's pseudo-inertia is positive definite
  EXPECT_NEAR(t3(0, 0) * t3(2, 2) - t3(0, 2) * t3(0, 2), -48.8592, 1e-3);  // violates (∫xz)² <= ∫x² ∫z²
  // How it was made: the products were not transferred from the CAD origin to the joint.
  // Table 3 (1,3) = P_xy as printed, (2,3) = −P_xz as printed, (1,2) = −(P_yz − m·jy·jz).
  const double m = d.at("table1_mass")[0];
  const Eigen::Vector3d P = v3(d.at("table1_products")), j = v3(d.at("table2_joint"));
  EXPECT_NEAR(t3(0, 2), P(0), 0.0005);
  EXPECT_NEAR(t3(1, 2), -P(1), 0.0005);
  EXPECT_NEAR(t3(0, 1), -(P(2) - m * j(1) * j(2)), 0.001);
}

TEST(Kr6Link2, TheRightPseudoInertiaInTheChaptersFrame) {
  // Chapter link-2 axes, origin at A2 (where its 2r2 is given), Eq. 15 with +∫ products.
  Eigen::Matrix3d ch_from_cad;
  ch_from_cad << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  CadMassReport c = table1(CadMassReport::ProductConvention::integral);
  c.link_from_cad = ch_from_cad;
  const MassProperties ch = c.inLinkFrame();
  const Eigen::Matrix4d j = model::pseudoInertia(ch.mass, ch.com, ch.inertia);
  Eigen::Matrix4d expected;
  expected << 0.476146, 0.146231, 0.00293766, 0,  //
      0.146231, 10.0629, 3.55509, 7.7534,         //
      0.00293766, 3.55509, 5.6373, 14.1926,       //
      0, 7.7534, 14.1926, 38.767;
  EXPECT_LT((j - expected).cwiseAbs().maxCoeff(), 1e-4) << j;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(j);
  EXPECT_NEAR(eig.eigenvalues()(0), 0.336606, 1e-5);
  // Table 3's m·z = 14.195 is m·0.366 rounded early; the unrounded offset gives 14.1926.
  EXPECT_NEAR(j(2, 3), 38.767 * 0.3661, 1e-9);
}

TEST(Kr6Link2, TheRoundedIzzKeepsTheBodyPhysical) {
  // Izz is printed as "16": anywhere in [15.5, 16.5) the body stays physical.
  for (const double izz : {15.5, 16.0, 16.4999}) {
    CadMassReport c = table1(CadMassReport::ProductConvention::integral);
    c.moments.z() = izz;
    const MassProperties mp = c.inLinkFrame();
    EXPECT_TRUE(model::checkInertia(mp.mass, mp.com, mp.inertia).physical()) << izz;
  }
}

TEST(Kr6Link2, TheChaptersOtherCentroidsAgainstTheSolidModel) {
  // Where the chapter's centroid vectors fit our 6-link model, they are used as checks; where they do
  // not, this test pins down by how much and urdf/README.md says why.
  const auto d = chapterData();
  const RobotModel model = RobotModel::fromFile(test::urdfPath("kr6.urdf"));
  // 1r1: the column's centroid, 0.369 m above the floor on the A1 axis. link_1's frame is at c1 = 0.675.
  const model::InertialInfo& l1 = *model.findLink("link_1")->inertial;
  const Eigen::Vector3d r1 = v3(d.at("r1"));
  EXPECT_LT(std::abs(l1.origin.p.z() + 0.675 - r1.z()), 0.05);  // within 5 cm: the model keeps its drives low
  EXPECT_LT(std::hypot(l1.origin.p.x() - r1.x(), l1.origin.p.y() - r1.y()), 0.05);
  // 3r3: links 3..6 lumped, 0.454 m from A3 along the forearm. Our links 3..6 carry the A4..A6 motors
  // behind A3 as a counterweight, so their lumped centroid is much nearer A3: the chapter's CAD left
  // the motors out (docs/errata.md). Pinned so that a change of the solid model shows up here.
  double m = 0;
  KDL::Vector first = KDL::Vector::Zero();
  KDL::Frame t = KDL::Frame::Identity();  // link_3 frame, all joints at zero
  for (const char* name : {"link_3", "link_4", "link_5", "link_6"}) {
    const model::LinkInfo* link = model.findLink(name);
    if (std::string(name) != "link_3") t = t * model.findJoint(link->parent_joint)->origin;
    m += link->inertial->mass;
    first = first + link->inertial->mass * (t * link->inertial->origin.p);
  }
  const double along = first.x() / m;
  EXPECT_GT(along, 0.10);
  EXPECT_LT(along, 0.20);
  EXPECT_GT(v3(d.at("r3")).y() - along, 0.25);
}

}  // namespace
}  // namespace kuka_kdl::mass
