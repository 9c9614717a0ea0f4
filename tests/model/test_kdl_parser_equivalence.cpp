// The KDL tree is what kdl_parser builds: checked against urdfdom's own data and pose algebra
// (urdf::Rotation quaternions), which share no code with KDL or with the loader's conversions.
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>
#include <kdl/treefksolverpos_recursive.hpp>

#include <cmath>
#include <map>
#include <random>

namespace kuka_kdl {
namespace {

// A model with every joint type KDL supports, non-normalised axes, rotated joint and inertial frames.
const char* kAllTypes = R"(<?xml version="1.0"?>
<robot name="all_types">
  <link name="root"/>
  <link name="a"><inertial><origin xyz="0.1 0.2 0.3" rpy="0.3 -0.4 1.1"/><mass value="2.5"/>
    <inertia ixx="0.5" ixy="0.01" ixz="-0.02" iyy="0.4" iyz="0.03" izz="0.3"/></inertial></link>
  <link name="b"><inertial><origin xyz="-0.1 0 0.05" rpy="1.2 0.2 -0.7"/><mass value="1.5"/>
    <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.25" iyz="0" izz="0.15"/></inertial></link>
  <link name="c"><inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="d"/>
  <link name="side"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j_rev" type="revolute"><parent link="root"/><child link="a"/>
    <origin xyz="0.1 -0.2 0.7" rpy="0.5 0.1 -0.3"/><axis xyz="0 0 -2"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j_pri" type="prismatic"><parent link="a"/><child link="b"/>
    <origin xyz="0.3 0 0.1" rpy="-0.2 0.9 0.4"/><axis xyz="1 1 0"/>
    <limit lower="-0.5" upper="0.5" velocity="1" effort="1"/></joint>
  <joint name="j_con" type="continuous"><parent link="b"/><child link="c"/>
    <origin xyz="0 0.4 0" rpy="0 0 1.5"/><axis xyz="0.3 -0.4 0.5"/></joint>
  <joint name="j_fix" type="fixed"><parent link="c"/><child link="d"/>
    <origin xyz="0.05 0.05 0.05" rpy="0.1 0.2 0.3"/></joint>
  <joint name="j_side" type="revolute"><parent link="a"/><child link="side"/>
    <origin xyz="0 0 0.2" rpy="0 1.5707963 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>
)";

struct UPose {
  urdf::Rotation r;
  urdf::Vector3 p;
};

UPose compose(const UPose& a, const UPose& b) {
  const urdf::Vector3 rp = a.r * b.p;
  return {a.r * b.r, urdf::Vector3(a.p.x + rp.x, a.p.y + rp.y, a.p.z + rp.z)};
}

// Pose of the joint's child link frame for joint value q, with urdfdom's types only.
UPose jointPose(const urdf::Joint& j, double q) {
  UPose origin{j.parent_to_joint_origin_transform.rotation, j.parent_to_joint_origin_transform.position};
  UPose motion;  // identity
  const urdf::Vector3& ax = j.axis;
  const double n = std::sqrt(ax.x * ax.x + ax.y * ax.y + ax.z * ax.z);
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
    const double s = std::sin(q / 2) / n;
    motion.r = urdf::Rotation(ax.x * s, ax.y * s, ax.z * s, std::cos(q / 2));
  } else if (j.type == urdf::Joint::PRISMATIC) {
    motion.p = urdf::Vector3(ax.x / n * q, ax.y / n * q, ax.z / n * q);
  }
  return compose(origin, motion);
}

Eigen::Matrix3d quatToMatrix(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

void expectTreeMatchesUrdfdom(const std::string& xml, int samples, std::uint64_t seed) {
  const RobotModel model = RobotModel::fromString(xml, "test");
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(xml);
  ASSERT_TRUE(u);
  KDL::TreeFkSolverPos_recursive fk(model.tree());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> dist(-3.0, 3.0);
  const KDL::SegmentMap& segments = model.tree().getSegments();
  for (int s = 0; s < samples; ++s) {
    KDL::JntArray q(model.tree().getNrOfJoints());
    std::map<std::string, double> by_joint;
    for (const auto& [name, el] : segments) {
      const KDL::Joint& j = el.segment.getJoint();
      if (j.getType() == KDL::Joint::None) continue;
      const double v = dist(rng);
      q(el.q_nr) = v;
      by_joint[j.getName()] = v;
    }
    for (const auto& [name, link] : u->links_) {
      // urdfdom: compose parent_to_joint_origin_transform and the joint motion up to the root.
      UPose pose;
      for (urdf::LinkConstSharedPtr l = link; l->parent_joint; l = l->getParent())
        pose = compose(
            jointPose(*l->parent_joint, by_joint.count(l->parent_joint->name) ? by_joint[l->parent_joint->name] : 0.0),
            pose);
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(q, f, name), 0) << name;
      const Eigen::Matrix3d r = quatToMatrix(pose.r);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(f.p(i), (i == 0 ? pose.p.x : i == 1 ? pose.p.y : pose.p.z), 1e-12) << name;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.M(i, k), r(i, k), 1e-12) << name;
      }
    }
  }
}

TEST(KdlParserEquivalence, TreePosesEqualUrdfdomPoseCompositionOnRandomQ) {
  SCOPED_TRACE(test::seedTrace());
  expectTreeMatchesUrdfdom(kAllTypes, test::testSamples(200), test::testSeed());
}

class ShippedTree : public ::testing::TestWithParam<std::string> {};
TEST_P(ShippedTree, TreePosesEqualUrdfdomPoseCompositionOnRandomQ) {
  SCOPED_TRACE(test::seedTrace());
  std::ifstream in(test::urdfPath(GetParam() + ".urdf"));
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expectTreeMatchesUrdfdom(xml, test::testSamples(200), test::testSeed() + 1);
}
INSTANTIATE_TEST_SUITE_P(Models, ShippedTree, ::testing::Values("kr16ks", "kr6"));

TEST(KdlParserEquivalence, SegmentsFollowKdlParserRules) {
  const RobotModel model = RobotModel::fromString(kAllTypes, "test");
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(kAllTypes);
  EXPECT_EQ(model.tree().getNrOfSegments(), u->links_.size() - 1);  // every link but the root
  EXPECT_EQ(model.tree().getNrOfJoints(), 4u);
  for (const auto& [name, joint] : u->joints_) {
    const auto it = model.tree().getSegment(joint->child_link_name);
    ASSERT_NE(it, model.tree().getSegments().end()) << name;
    const KDL::Segment& seg = it->second.segment;
    EXPECT_EQ(it->second.parent->first, joint->parent_link_name);
    EXPECT_EQ(seg.getJoint().getName(), name);
    const KDL::Joint::JointType expected = joint->type == urdf::Joint::FIXED       ? KDL::Joint::None
                                           : joint->type == urdf::Joint::PRISMATIC ? KDL::Joint::TransAxis
                                                                                   : KDL::Joint::RotAxis;
    EXPECT_EQ(seg.getJoint().getType(), expected) << name;
    // f_tip is the joint origin; the joint axis is the URDF axis in the parent frame, normalised.
    const Eigen::Matrix3d r = quatToMatrix(joint->parent_to_joint_origin_transform.rotation);
    const KDL::Frame tip = seg.getFrameToTip();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(tip.M(i, k), r(i, k), 1e-15) << name;
    if (expected != KDL::Joint::None) {
      const Eigen::Vector3d ax = r * Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
      const KDL::Vector kax = seg.getJoint().JointAxis();
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(kax(i), ax(i), 1e-15) << name;
    }
  }
}

TEST(KdlParserEquivalence, RotatedInertialFramesAreRotatedIntoTheLinkFrame) {
  const RobotModel model = RobotModel::fromString(kAllTypes, "test");
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(kAllTypes);
  for (const char* name : {"a", "b", "c", "side"}) {
    const urdf::Inertial& in = *u->getLink(name)->inertial;
    // Independent: Eigen only. Inertia about the link origin = R·I_c·Rᵀ + m(|c|²1 − c cᵀ).
    Eigen::Matrix3d ic;
    ic << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d r = quatToMatrix(in.origin.rotation);
    const Eigen::Vector3d c(in.origin.position.x, in.origin.position.y, in.origin.position.z);
    const Eigen::Matrix3d expected =
        r * ic * r.transpose() + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    const KDL::RigidBodyInertia& kin = model.tree().getSegment(name)->second.segment.getInertia();
    EXPECT_DOUBLE_EQ(kin.getMass(), in.mass) << name;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(kin.getCOG()(i), c(i), 1e-15) << name;
    const KDL::RotationalInertia ri = kin.getRotationalInertia();  // about the segment origin
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(ri.data[3 * i + k], expected(i, k), 1e-13) << name;
  }
}

}  // namespace
}  // namespace kuka_kdl
