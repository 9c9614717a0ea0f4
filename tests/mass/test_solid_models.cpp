// The shipped URDFs and their solid models do not drift apart; the models are physical and add up
// to the published arm masses.
#include <kuka_kdl/core/error.hpp>
#include <kuka_kdl/core/read_file.hpp>
#include <kuka_kdl/mass/urdf_links.hpp>
#include <kuka_kdl/model/inertia.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace kuka_kdl::mass {
namespace {

std::string slurp(const std::string& path) {
  std::string text;
  const core::Result read = core::readFile(path, text, core::kUrdfCap, "test file");
  EXPECT_TRUE(read.ok()) << read.message;
  return text;
}

class ShippedSolids : public ::testing::TestWithParam<std::string> {
 protected:
  std::string urdf() const { return test::urdfPath(GetParam() + ".urdf"); }
  SolidModel solids() const { return SolidModel::fromFile(test::urdfPath("solids/" + GetParam() + ".json")); }
};

TEST_P(ShippedSolids, UrdfLinksAreExactlyTheRegeneratedOnes) {
  const std::string text = slurp(urdf());
  const LinkRegeneration regen = regenerateLinks(text, solids());
  EXPECT_TRUE(regen.changed.empty()) << "run `kuka-kdl inertia " << urdf() << " --write`; first drifted link: "
                                     << (regen.changed.empty() ? "" : regen.changed.front());
  EXPECT_EQ(regen.text, text);
}

TEST_P(ShippedSolids, LoadedInertialsEqualTheSolidModel) {
  const RobotModel model = RobotModel::fromFile(urdf());
  for (const LinkSolids& l : solids().links) {
    SCOPED_TRACE(l.name);
    const model::LinkInfo* link = model.findLink(l.name);
    ASSERT_NE(link, nullptr);
    ASSERT_TRUE(link->inertial.has_value());
    const MassProperties mp = l.massProperties();
    EXPECT_NEAR(link->inertial->mass, mp.mass, 1e-8 * mp.mass);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(link->inertial->origin.p(i), mp.com(i), 1e-9);
    EXPECT_LT((model::inertiaInLinkAxes(*link->inertial) - mp.inertia).cwiseAbs().maxCoeff(),
              1e-8 * mp.inertia.cwiseAbs().maxCoeff());
  }
}

TEST_P(ShippedSolids, MassesAddUpToThePublishedArmMass) {
  const SolidModel s = solids();
  double published = 0;
  for (const auto& row : test::readTable(test::dataPath("published_masses.csv")))
    if (row[0] == GetParam()) published = std::stod(row[1]);
  ASSERT_GT(published, 0);
  EXPECT_NEAR(s.total_mass, published, 1e-12);
  EXPECT_NEAR(s.sumOfLinkMasses(), published, 1e-9);
  // And the URDF holds all of it.
  double urdf_mass = 0;
  const RobotModel model = RobotModel::fromFile(urdf());
  for (const model::LinkInfo& l : model.links())
    if (l.inertial) urdf_mass += l.inertial->mass;
  EXPECT_NEAR(urdf_mass, published, 1e-6);
}

TEST_P(ShippedSolids, EveryInertiaIsPhysical) {
  const RobotModel model = RobotModel::fromFile(urdf());
  for (const model::LinkInfo& l : model.links()) {
    if (!l.inertial) continue;
    const model::InertiaCheck c = model::checkInertia(*l.inertial);
    EXPECT_TRUE(c.physical()) << l.name << ": principal moments " << c.principal_moments.transpose();
    EXPECT_GT(c.principal_moments.minCoeff(), 0) << l.name;
    EXPECT_GT(c.min_pseudo_eigenvalue, 0) << l.name;
  }
}

TEST_P(ShippedSolids, EveryMovingLinkHasMass) {
  const RobotModel model = RobotModel::fromFile(urdf());
  for (const model::JointInfo& j : model.joints())
    if (j.movable()) {
      const model::LinkInfo* child = model.findLink(j.child_link);
      ASSERT_TRUE(child->inertial) << j.child_link;
      EXPECT_GT(child->inertial->mass, 0) << j.child_link;
    }
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedSolids, ::testing::Values("kr16ks", "kr6"));

TEST(SolidModelFile, ErrorsNameTheFileAndTheEntry) {
  const auto message = [](const std::string& json) {
    try {
      SolidModel::fromString(json, "bad.json");
    } catch (const SolidModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = R"({"model": "m", "urdf": "m.urdf", "total_mass": {"value": 1}, "links": [)";
  EXPECT_NE(message("{").find("bad.json: not valid JSON"), std::string::npos);
  const std::string neg =
      message(head + R"({"name": "l", "mass": 1, "solids": [{"shape": "box", "size": [1, -1, 1]}]}]})");
  EXPECT_NE(neg.find("links[0] 'l'.solids[0]"), std::string::npos) << neg;
  const std::string shape = message(head + R"({"name": "l", "mass": 1, "solids": [{"shape": "cone"}]}]})");
  EXPECT_NE(shape.find("unknown shape"), std::string::npos) << shape;
  const std::string dup = message(head + R"({"name": "l", "mass": 1, "solids": [{"shape": "sphere", "radius": 1}]},
      {"name": "l", "mass": 1, "solids": [{"shape": "sphere", "radius": 1}]}]})");
  EXPECT_NE(dup.find("listed twice"), std::string::npos) << dup;
  const std::string hollow =
      message(head + R"({"name": "l", "mass": 1, "solids": [{"shape": "sphere", "radius": 1, "sign": -1}]}]})");
  EXPECT_NE(hollow.find("net (signed) volume"), std::string::npos) << hollow;
}

TEST(SolidModelFile, ErrorsAreInputErrorsWithWhere) {
  const std::string head = R"({"model": "m", "urdf": "m.urdf", "total_mass": {"value": 1}, "links": [)";
  try {
    SolidModel::fromString(head + R"({"name": "l", "mass": "x", "solids": []}]})", "bad.json");
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.json: links[0] 'l'.mass: expected a number");
    EXPECT_EQ(e.where(), "bad.json: links[0] 'l'.mass");
  }
  try {
    SolidModel::fromString("{", "bad.json");
    ADD_FAILURE() << "no error";
  } catch (const SolidModelError& e) {
    EXPECT_EQ(e.where(), "bad.json");
  }
  // fromFile reads through core::readFile: its message, where = the path; a directory is refused.
  const std::string missing = test::dataPath("no_such_solids.json");
  try {
    SolidModel::fromFile(missing);
    ADD_FAILURE() << "no error";
  } catch (const SolidModelError& e) {
    EXPECT_EQ(std::string(e.what()), "solid model '" + missing + "': no such file");
    EXPECT_EQ(e.where(), missing);
  }
  EXPECT_THROW(SolidModel::fromFile(test::dataPath("")), SolidModelError);
}

TEST(SolidModelFile, RegenerationRefusesAUrdfWithoutTheLink) {
  const SolidModel m = SolidModel::fromString(
      R"({"model": "m", "urdf": "m.urdf", "total_mass": {"value": 1},
          "links": [{"name": "arm", "mass": 1, "solids": [{"shape": "sphere", "radius": 0.1}]}]})",
      "m.json");
  EXPECT_THROW(regenerateLinks("<robot name=\"m\"><link name=\"other\"/></robot>", m), SolidModelError);
  const LinkRegeneration r = regenerateLinks("<robot name=\"m\">\n  <link name=\"arm\"/>\n</robot>\n", m);
  EXPECT_EQ(r.changed, std::vector<std::string>{"arm"});
  EXPECT_NO_THROW(RobotModel::fromString(r.text));
  // Idempotent: a second pass changes nothing.
  EXPECT_TRUE(regenerateLinks(r.text, m).changed.empty());
}

}  // namespace
}  // namespace kuka_kdl::mass
