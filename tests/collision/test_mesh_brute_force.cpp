// FCL's mesh-mesh answers against a brute-force test over every triangle pair: the least distance of two
// triangles (vertex-triangle and edge-edge closest points) and whether an edge of one crosses the other.
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace kuka_kdl::collision {
namespace {

using V = KDL::Vector;

double clamp01(double t) {
  return std::max(0.0, std::min(1.0, t));
}

// The closest point of triangle abc to p (barycentric regions, Ericson, Real-Time Collision Detection 5.1.5).
V closestOnTriangle(const V& p, const V& a, const V& b, const V& c) {
  const V ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const V bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const V cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double den = 1 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

// The least distance of segments pq and rs (Ericson 5.1.9, non-degenerate segments).
double segmentDistance(const V& p, const V& q, const V& r, const V& s) {
  const V d1 = q - p, d2 = s - r, w = p - r;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, w), c = dot(d1, w), b = dot(d1, d2);
  const double den = a * e - b * b;
  double t1 = den > 1e-18 ? clamp01((b * f - c * e) / den) : 0;
  double t2 = (b * t1 + f) / e;
  if (t2 < 0 || t2 > 1) {
    t2 = clamp01(t2);
    t1 = clamp01((b * t2 - c) / a);
  }
  return ((p + d1 * t1) - (r + d2 * t2)).Norm();
}

// Does segment pq cross triangle abc?
bool segmentCrosses(const V& p, const V& q, const V& a, const V& b, const V& c) {
  const V n = (b - a) * (c - a);
  const double dp = dot(n, p - a), dq = dot(n, q - a);
  if ((dp > 0) == (dq > 0) || dp == dq) return false;
  const V x = p + (q - p) * (dp / (dp - dq));
  return (closestOnTriangle(x, a, b, c) - x).Norm() < 1e-12;
}

struct Brute {
  double distance = INFINITY;
  bool crossing = false;
};

Brute bruteForce(const TriangleMesh& ma, const KDL::Frame& fa, const TriangleMesh& mb, const KDL::Frame& fb) {
  Brute out;
  for (const auto& ta : ma.triangles)
    for (const auto& tb : mb.triangles) {
      const V A[3] = {fa * ma.vertices[ta[0]], fa * ma.vertices[ta[1]], fa * ma.vertices[ta[2]]};
      const V B[3] = {fb * mb.vertices[tb[0]], fb * mb.vertices[tb[1]], fb * mb.vertices[tb[2]]};
      for (int i = 0; i < 3; ++i) {
        out.distance = std::min(out.distance, (closestOnTriangle(A[i], B[0], B[1], B[2]) - A[i]).Norm());
        out.distance = std::min(out.distance, (closestOnTriangle(B[i], A[0], A[1], A[2]) - B[i]).Norm());
        for (int j = 0; j < 3; ++j)
          out.distance = std::min(out.distance, segmentDistance(A[i], A[(i + 1) % 3], B[j], B[(j + 1) % 3]));
        out.crossing = out.crossing || segmentCrosses(A[i], A[(i + 1) % 3], B[0], B[1], B[2]) ||
                       segmentCrosses(B[i], B[(i + 1) % 3], A[0], A[1], A[2]);
      }
    }
  return out;
}

// A random closed mesh: a perturbed octahedron (8 triangles), radius ~0.1.
TriangleMesh octahedron(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> r(0.06, 0.14);
  TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (const double s : {1.0, -1.0}) {
      V v;
      v(axis) = s * r(rng);
      m.vertices.push_back(v);
    }
  const std::size_t f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (const auto& t : f) m.triangles.push_back({t[0], t[1], t[2]});
  return m;
}

std::string stlText(const TriangleMesh& m) {
  std::ostringstream out;
  out.precision(17);
  out << "solid m\n";
  for (const auto& t : m.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (const std::size_t i : t)
      out << "vertex " << m.vertices[i].x() << " " << m.vertices[i].y() << " " << m.vertices[i].z() << "\n";
    out << "endloop\nendfacet\n";
  }
  return out.str() + "endsolid m\n";
}

TEST(CollisionMeshes, FclAgreesWithABruteForceTriangleTestOnSmallMeshes) {
  std::mt19937_64 rng(test::testSeed());
  const auto dir = std::filesystem::temp_directory_path() / ("kuka_kdl_brute_" + std::to_string(test::testSeed()));
  std::filesystem::create_directories(dir);
  std::uniform_real_distribution<double> angle(-3, 3), offset(-0.05, 0.05), x(0.05, 0.4);
  const int meshes = test::testSamples(20);
  int separated = 0, crossing = 0;
  for (int k = 0; k < meshes; ++k) {
    const TriangleMesh a = octahedron(rng), b = octahedron(rng);
    std::ofstream(dir / "a.stl") << stlText(a);
    std::ofstream(dir / "b.stl") << stlText(b);
    const KDL::Rotation rb = KDL::Rotation::RPY(angle(rng), angle(rng), angle(rng));
    std::ostringstream urdf;
    urdf.precision(17);
    double r, p, y;
    rb.GetRPY(r, p, y);
    urdf
        << R"(<robot name="m"><link name="fixed"><collision><geometry><mesh filename="a.stl"/></geometry></collision></link>)"
        << R"(<link name="slider"><collision><origin xyz="0 )" << offset(rng) << " " << offset(rng) << R"(" rpy=")" << r
        << " " << p << " " << y << R"("/><geometry><mesh filename="b.stl"/></geometry></collision></link>)"
        << R"(<joint name="x" type="prismatic"><parent link="fixed"/><child link="slider"/><axis xyz="1 0 0"/>)"
        << R"(<limit lower="-10" upper="10" effort="1" velocity="1"/></joint></robot>)";
    std::ofstream(dir / "m.urdf") << urdf.str();
    const RobotModel model = RobotModel::fromFile((dir / "m.urdf").string());
    const CollisionModel cm = CollisionModel::fromModel(model);
    for (int t = 0; t < 10; ++t) {
      const double at = x(rng);
      KDL::JntArray q(1);
      q(0) = at;
      const KDL::Frame fb = KDL::Frame(KDL::Vector(at, 0, 0)) * cm.bodies()[1].origin;
      const Brute brute =
          bruteForce(*cm.bodies()[0].geometry.mesh, cm.bodies()[0].origin, *cm.bodies()[1].geometry.mesh, fb);
      const StateCheck s = cm.check(q, AllowedCollisionMatrix{});
      if (brute.crossing) {
        ++crossing;
        EXPECT_TRUE(s.in_collision) << "mesh " << k << " x " << at << test::seedTrace();
      } else if (brute.distance > 1e-6) {
        ++separated;
        EXPECT_FALSE(s.in_collision) << "mesh " << k << " x " << at;
        EXPECT_NEAR(s.min_distance, brute.distance, 1e-9) << "mesh " << k << " x " << at << test::seedTrace();
      }
    }
  }
  EXPECT_GT(separated, meshes);  // both kinds were tried
  EXPECT_GT(crossing, meshes);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kuka_kdl::collision
