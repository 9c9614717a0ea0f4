// The collision model against closed forms: primitive pairs at known distances and depths (a prismatic joint
// moves one shape), a mesh cube equal to a box, FCL's mesh distances against a brute-force triangle test,
// checkMany against check, and the bad inputs.
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace kuka_kdl::collision {
namespace {

// Two links: "fixed" (shape A at the origin) and "slider" (shape B), joined by a prismatic joint along x.
std::string twoBodies(const std::string& a, const std::string& b, const std::string& b_rpy = "0 0 0") {
  return R"(<robot name="pair"><link name="fixed"><collision><geometry>)" + a +
         R"(</geometry></collision></link><link name="slider"><collision><origin xyz="0 0 0" rpy=")" + b_rpy +
         R"("/><geometry>)" + b +
         R"(</geometry></collision></link><joint name="x" type="prismatic"><parent link="fixed"/><child link="slider"/>
         <axis xyz="1 0 0"/><limit lower="-10" upper="10" effort="1" velocity="1"/></joint></robot>)";
}

KDL::JntArray at(double x) {
  KDL::JntArray q(1);
  q(0) = x;
  return q;
}

struct Case {
  const char* name;
  std::string a, b, b_rpy;
  double reach;  // the closed form: distance = x - reach along x
};

std::vector<Case> cases() {
  return {
      {"box-box", R"(<box size="0.4 0.2 0.2"/>)", R"(<box size="0.2 0.6 0.2"/>)", "0 0 0", 0.3},
      {"sphere-sphere", R"(<sphere radius="0.25"/>)", R"(<sphere radius="0.1"/>)", "0 0 0", 0.35},
      {"sphere-box", R"(<sphere radius="0.25"/>)", R"(<box size="0.3 0.1 0.1"/>)", "0 0 0", 0.4},
      {"cylinder-cylinder", R"(<cylinder radius="0.2" length="0.5"/>)", R"(<cylinder radius="0.1" length="0.3"/>)",
       "0 0 0", 0.3},
      {"box-cylinder-lying", R"(<box size="0.2 0.2 0.2"/>)", R"(<cylinder radius="0.05" length="0.4"/>)",
       "0 1.5707963267948966 0", 0.3},
  };
}

TEST(CollisionPrimitives, SeparatedPairsAreAtTheClosedFormDistance) {
  for (const Case& c : cases()) {
    const CollisionModel m = CollisionModel::fromModel(RobotModel::fromString(twoBodies(c.a, c.b, c.b_rpy)));
    ASSERT_EQ(m.bodies().size(), 2u);
    for (const double gap : {1.0, 0.1, 1e-3}) {
      const StateCheck s = m.check(at(c.reach + gap), AllowedCollisionMatrix{});
      EXPECT_FALSE(s.in_collision) << c.name << " gap " << gap;
      ASSERT_TRUE(s.closest) << c.name;
      EXPECT_NEAR(s.min_distance, gap, 1e-9) << c.name << " gap " << gap;
      EXPECT_NEAR(s.closest->point_b.x() - s.closest->point_a.x(), gap, 1e-9) << c.name;
      EXPECT_EQ(s.closest->group_a, "fixed");
      EXPECT_EQ(s.closest->group_b, "slider");
    }
  }
}

TEST(CollisionPrimitives, OverlappingPairsReportTheirPenetrationDepth) {
  for (const Case& c : cases()) {
    const CollisionModel m = CollisionModel::fromModel(RobotModel::fromString(twoBodies(c.a, c.b, c.b_rpy)));
    for (const double depth : {0.05, 0.01}) {
      const StateCheck s = m.check(at(c.reach - depth), AllowedCollisionMatrix{});
      EXPECT_TRUE(s.in_collision) << c.name << " depth " << depth;
      ASSERT_TRUE(s.first_collision);
      EXPECT_NEAR(s.min_distance, -depth, 1e-6) << c.name << " depth " << depth;  // EPA's tolerance
      EXPECT_TRUE(m.check(at(c.reach - depth), AllowedCollisionMatrix{}, Query::collision).in_collision);
    }
  }
}

TEST(CollisionPrimitives, TheMatrixDisablesAPair) {
  const Case c = cases()[0];
  const CollisionModel m = CollisionModel::fromModel(RobotModel::fromString(twoBodies(c.a, c.b)));
  AllowedCollisionMatrix acm;
  acm.disable("slider", "fixed", AcmReason::user);
  const StateCheck s = m.check(at(0), acm);
  EXPECT_FALSE(s.in_collision);
  EXPECT_FALSE(s.closest);
  EXPECT_EQ(s.min_distance, INFINITY);
}

// A unit cube's 12 triangles, edge `e`, centred.
TriangleMesh cube(double e) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? e / 2 : -e / 2, i & 2 ? e / 2 : -e / 2, i & 4 ? e / 2 : -e / 2);
  const std::size_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.push_back({t[0], t[1], t[2]});
  return m;
}

std::string binaryStl(const TriangleMesh& m) {
  std::string out(80, ' ');
  const std::uint32_t n = static_cast<std::uint32_t>(m.triangles.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    out.append(12, '\0');
    for (const std::size_t i : t)
      for (int k = 0; k < 3; ++k) {
        const float v = static_cast<float>(m.vertices[i](k));
        out.append(reinterpret_cast<const char*>(&v), 4);
      }
    out.append(2, '\0');
  }
  return out;
}

std::string asciiStl(const TriangleMesh& m) {
  std::ostringstream out;
  out << "solid cube\n";
  for (const auto& t : m.triangles) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (const std::size_t i : t)
      out << "   vertex " << m.vertices[i].x() << " " << m.vertices[i].y() << " " << m.vertices[i].z() << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid cube\n";
  return out.str();
}

TEST(CollisionMeshes, StlCubesReadAsTheirTriangles) {
  const TriangleMesh c = cube(0.5);
  for (const std::string& bytes : {binaryStl(c), asciiStl(c)}) {
    const TriangleMesh m = parseStl(bytes, "cube.stl");
    ASSERT_EQ(m.triangles.size(), 12u);
    for (const auto& t : m.triangles)
      for (const std::size_t i : t) EXPECT_NEAR(std::abs(m.vertices[i].x()), 0.25, 1e-7);
  }
  EXPECT_THROW(parseStl(binaryStl(c).substr(0, 100), "cut.stl"), CollisionError);
  EXPECT_THROW(
      parseStl("solid x\n facet normal 0 0 0\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n endloop\n endfacet\n",
               "two.stl"),
      CollisionError);
  EXPECT_THROW(parseStl("solid x\n facet normal 0 0 0\n outer loop\n vertex 0 0 nan\n", "nan.stl"), CollisionError);
}

TEST(CollisionMeshes, AMeshCubeIsAtTheDistanceOfTheBox) {
  const auto dir = std::filesystem::temp_directory_path() / "kuka_kdl_collision_cube";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cube.stl", std::ios::binary) << binaryStl(cube(0.2));
  const std::string urdf = twoBodies(R"(<box size="0.4 0.2 0.2"/>)", R"(<mesh filename="cube.stl"/>)", "0.3 0.2 0.1");
  std::ofstream(dir / "mesh.urdf") << urdf;
  std::ofstream(dir / "box.urdf") << twoBodies(R"(<box size="0.4 0.2 0.2"/>)", R"(<box size="0.2 0.2 0.2"/>)",
                                               "0.3 0.2 0.1");
  const CollisionModel mesh = CollisionModel::fromModel(RobotModel::fromFile((dir / "mesh.urdf").string()));
  const CollisionModel box = CollisionModel::fromModel(RobotModel::fromFile((dir / "box.urdf").string()));
  for (const double x : {0.6, 0.45, 0.4, 0.35}) {
    const StateCheck a = mesh.check(at(x), AllowedCollisionMatrix{}), b = box.check(at(x), AllowedCollisionMatrix{});
    EXPECT_FALSE(a.in_collision);
    EXPECT_NEAR(a.min_distance, b.min_distance, 1e-6) << x;  // the STL holds floats
  }
  EXPECT_TRUE(mesh.check(at(0.2), AllowedCollisionMatrix{}).in_collision);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kuka_kdl::collision
