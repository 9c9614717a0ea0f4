// The first validator: the shipped models are valid; each defect is found and named.
#include <kuka_kdl/validation/validate.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace kuka_kdl::validation {
namespace {

std::string model(const std::string& inertial, const std::string& limit, const std::string& extra = "") {
  return R"(<robot name="v"><link name="base_link"/><link name="arm">)" + inertial + R"(</link><link name="tool0"/>
    <joint name="j1" type="revolute"><parent link="base_link"/><child link="arm"/><axis xyz="0 0 1"/>)" +
         limit + R"(</joint><joint name="j2" type="fixed"><parent link="arm"/><child link="tool0"/></joint>)" + extra +
         "</robot>";
}
const std::string kGoodInertial =
    R"(<inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";
const std::string kGoodLimit = R"(<limit lower="-1" upper="1" velocity="1" effort="5"/>)";

bool has(const Report& r, const std::string& code, const std::string& element = "") {
  for (const auto& f : r.findings)
    if (f.code == code && (element.empty() || f.element == element)) return true;
  return false;
}

TEST(Validate, ShippedModelsAreValidWithoutWarnings) {
  for (const char* m : {"kr16ks.urdf", "kr6.urdf"}) {
    const Report r = validateFile(test::urdfPath(m));
    EXPECT_TRUE(r.valid(true)) << m << "\n" << r.toJson();
    EXPECT_EQ(r.count(Severity::warning), 0u) << m;
  }
}

TEST(Validate, GoodMiniModel) {
  const Report r = validateString(model(kGoodInertial, kGoodLimit), "mini");
  EXPECT_TRUE(r.valid(true)) << r.toJson();
}

TEST(Validate, LimitDefects) {
  EXPECT_TRUE(has(validateString(model(kGoodInertial, R"(<limit lower="1" upper="-1" velocity="1" effort="5"/>)"), "t"),
                  "limits.order", "joint 'j1'"));
  EXPECT_TRUE(
      has(validateString(model(kGoodInertial, R"(<limit lower="-1" upper="1" velocity="-2" effort="5"/>)"), "t"),
          "limits.velocity", "joint 'j1'"));
  EXPECT_TRUE(
      has(validateString(model(kGoodInertial, R"(<limit lower="-1" upper="1" velocity="1" effort="-5"/>)"), "t"),
          "limits.effort", "joint 'j1'"));
}

TEST(Validate, InertiaDefects) {
  const auto inertial = [](const std::string& mass, const std::string& i) {
    return "<inertial><mass value=\"" + mass + "\"/><inertia " + i + "/></inertial>";
  };
  EXPECT_TRUE(
      has(validateString(model(inertial("-2", R"(ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1")"), kGoodLimit),
                         "t"),
          "inertia.mass_negative", "link 'arm'"));
  EXPECT_TRUE(has(
      validateString(model(inertial("2", R"(ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5")"), kGoodLimit), "t"),
      "inertia.triangle", "link 'arm'"));
  const Report indefinite = validateString(
      model(inertial("2", R"(ixx="0.1" ixy="0.3" ixz="0" iyy="0.1" iyz="0" izz="0.1")"), kGoodLimit), "t");
  EXPECT_TRUE(has(indefinite, "inertia.not_positive_definite", "link 'arm'"));
  EXPECT_TRUE(has(indefinite, "inertia.pseudo_inertia", "link 'arm'"));
  EXPECT_FALSE(indefinite.valid());
  EXPECT_TRUE(has(validateString(model("", kGoodLimit), "t"), "inertia.massless_moving_link", "link 'arm'"));
}

TEST(Validate, RootInertiaIsAWarning) {
  std::string xml = model(kGoodInertial, kGoodLimit);
  xml.replace(xml.find("<link name=\"base_link\"/>"), 24, "<link name=\"base_link\">" + kGoodInertial + "</link>");
  const Report r = validateString(xml, "t");
  EXPECT_TRUE(has(r, "inertia.root_ignored", "link 'base_link'"));
  EXPECT_TRUE(r.valid(false));
  EXPECT_FALSE(r.valid(true));
}

TEST(Validate, LoadFailuresAndChainProblemsAreFindings) {
  EXPECT_TRUE(has(validateString("<robot", "t"), "load.xml"));
  EXPECT_TRUE(has(
      validateString(
          model(kGoodInertial, kGoodLimit,
                R"(<link name="x"/><joint name="f" type="floating"><parent link="tool0"/><child link="x"/></joint>)"),
          "t"),
      "load.unsupported_joint", "joint 'f'"));
  Options o;
  o.tip = "flange";
  EXPECT_TRUE(has(validateString(model(kGoodInertial, kGoodLimit), "t", o), "structure.no_such_link", "link 'flange'"));
  const Report missing = validateFile("/nonexistent.urdf");
  EXPECT_TRUE(missing.io_error);
  EXPECT_TRUE(has(missing, "load.io"));
}

TEST(Validate, DoubleHyphenInACommentIsAWarning) {
  std::string xml = model(kGoodInertial, kGoodLimit);
  xml.insert(xml.find("<link name=\"arm\">"), "\n\n<!-- run tool --write first -->");
  const Report r = validateString(xml, "t");
  EXPECT_TRUE(has(r, "xml.comment_double_hyphen", "line 3"));
  EXPECT_TRUE(r.valid(false));
  EXPECT_FALSE(r.valid(true));
}

TEST(Validate, JsonReportHasTheDocumentedFields) {
  const Report r =
      validateString(model(kGoodInertial, R"(<limit lower="1" upper="-1" velocity="1" effort="5"/>)"), "t");
  const nlohmann::json j = nlohmann::json::parse(r.toJson());
  EXPECT_EQ(j["source"], "t");
  EXPECT_EQ(j["robot"], "v");
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["counts"]["error"], 1);
  bool found = false;
  for (const auto& f : j["findings"])
    if (f["code"] == "limits.order") {
      found = true;
      EXPECT_EQ(f["severity"], "error");
      EXPECT_EQ(f["element"], "joint 'j1'");
    }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace kuka_kdl::validation
