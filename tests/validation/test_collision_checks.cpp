// The validator's collision checks (collision.*): each on a small model made to have it, and the shipped
// models' collision model reported without findings.
#include <kuka_kdl/validation/validate.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace kuka_kdl::validation {
namespace {

const Finding* find(const Report& r, const std::string& code) {
  for (const Finding& f : r.findings)
    if (f.code == code) return &f;
  return nullptr;
}

// a -j1-> b -j2-> c, each link's body given.
std::string threeLinks(const std::string& a, const std::string& b, const std::string& c) {
  const std::string joint = R"(<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  return "<robot name=\"v\"><link name=\"a\">" + a + "</link><link name=\"b\">" + b + "</link><link name=\"c\">" + c +
         "</link><joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>" + joint +
         "<joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"0 0 0.5\"/>" +
         joint + "</robot>";
}

std::string box(const std::string& size, const std::string& xyz = "0 0 0") {
  return "<collision><origin xyz=\"" + xyz + "\"/><geometry><box size=\"" + size + "\"/></geometry></collision>";
}

Options quick() {
  Options o;
  o.chain_checks = false;
  return o;
}

TEST(CollisionChecks, NonAdjacentLinksOverlappingAtZeroAreNamedWithTheDepth) {
  // c sits 0.5 m above a; its 0.6 m tall box reaches down through a's 0.2 m box: the least push apart is sideways,
  // 0.1 + 0.05 = 0.15 m (through z it would be 0.2 m).
  const Report r =
      validateString(threeLinks(box("0.2 0.2 0.2"), box("0.05 0.05 0.05", "0 0 0.25"), box("0.1 0.1 0.6", "0 0 -0.3")),
                     "v.urdf", quick());
  const Finding* f = find(r, "collision.self_at_zero");
  ASSERT_NE(f, nullptr) << r.toJson();
  EXPECT_EQ(f->severity, Severity::warning);
  EXPECT_NE(f->message.find("links 'a' and 'c'"), std::string::npos) << f->message;
  EXPECT_NE(f->message.find("depth 150.0 mm"), std::string::npos) << f->message;
  EXPECT_FALSE(r.has("collision.model"));
}

TEST(CollisionChecks, AMovingLinkDrawnWithoutCollisionGeometryIsAWarning) {
  const Report r =
      validateString(threeLinks(box("0.2 0.2 0.2"), "<visual><geometry><sphere radius=\"0.1\"/></geometry></visual>",
                                box("0.1 0.1 0.1")),
                     "v.urdf", quick());
  const Finding* f = find(r, "collision.no_geometry");
  ASSERT_NE(f, nullptr) << r.toJson();
  EXPECT_EQ(f->element, "link 'b'");
  EXPECT_GT(f->line, 0);
  // b has no geometry: a and c are adjacent through it (MoveIt's rule), so their overlap is not a finding.
  EXPECT_FALSE(r.has("collision.self_at_zero"));
}

TEST(CollisionChecks, AMeshThatCannotBeReadIsAnError) {
  const auto dir = std::filesystem::temp_directory_path() / "kuka_kdl_validate_mesh";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.stl") << "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0\n";
  std::ofstream(dir / "v.urdf") << threeLinks(
      box("0.2 0.2 0.2"), "<collision><geometry><mesh filename=\"bad.stl\"/></geometry></collision>",
      "<collision><geometry><mesh filename=\"gone.stl\"/></geometry></collision>");
  const Report r = validateFile((dir / "v.urdf").string(), quick());
  std::vector<std::string> elements;
  for (const Finding& f : r.findings)
    if (f.code == "collision.mesh_unreadable") elements.push_back(f.element + ": " + f.message);
  ASSERT_EQ(elements.size(), 2u) << r.toJson();
  EXPECT_EQ(elements[0].rfind("link 'b' <collision> 1: mesh 'bad.stl' cannot be read: ", 0), 0u) << elements[0];
  EXPECT_EQ(elements[1], "link 'c' <collision> 1: mesh 'gone.stl' is not found beside the URDF");
  EXPECT_FALSE(r.valid());
  std::filesystem::remove_all(dir);
}

TEST(CollisionChecks, TheShippedModelsHaveAClearCollisionModel) {
  for (const char* m : {"kr16ks.urdf", "kr6.urdf"}) {
    const Report r = validateFile(test::urdfPath(m), quick());
    ASSERT_TRUE(r.has("collision.model")) << m;
    for (const char* code :
         {"collision.mesh_unreadable", "collision.bad_shape", "collision.no_geometry", "collision.self_at_zero"})
      EXPECT_FALSE(r.has(code)) << m << " " << code;
  }
}

}  // namespace
}  // namespace kuka_kdl::validation
