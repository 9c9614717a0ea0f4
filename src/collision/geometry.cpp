// Shapes and their checks (collision/geometry.hpp).
#include <kuka_kdl/collision/geometry.hpp>
#include <kuka_kdl/core/format.hpp>

#include <cmath>

namespace kuka_kdl::collision {

namespace {

bool positive(double v) {
  return std::isfinite(v) && v > 0;
}

}  // namespace

Geometry Geometry::box(double x, double y, double z) {
  Geometry g;
  g.kind = Kind::box;
  g.size = KDL::Vector(x, y, z);
  return g;
}

Geometry Geometry::sphere(double radius) {
  Geometry g;
  g.kind = Kind::sphere;
  g.radius = radius;
  return g;
}

Geometry Geometry::cylinder(double radius, double length) {
  Geometry g;
  g.kind = Kind::cylinder;
  g.radius = radius;
  g.length = length;
  return g;
}

Geometry Geometry::halfSpace() {
  Geometry g;
  g.kind = Kind::half_space;
  return g;
}

Geometry Geometry::fromMesh(TriangleMesh mesh, std::string file) {
  Geometry g;
  g.kind = Kind::mesh;
  g.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
  g.mesh_file = std::move(file);
  return g;
}

std::string Geometry::problem() const {
  switch (kind) {
    case Kind::box:
      if (positive(size.x()) && positive(size.y()) && positive(size.z())) return "";
      return "box size " + core::general(size.x()) + " " + core::general(size.y()) + " " + core::general(size.z()) +
             ": every edge must be a finite length > 0";
    case Kind::sphere:
      return positive(radius) ? "" : "sphere radius " + core::general(radius) + ": must be a finite length > 0";
    case Kind::cylinder:
      if (positive(radius) && positive(length)) return "";
      return "cylinder radius " + core::general(radius) + " length " + core::general(length) +
             ": both must be finite lengths > 0";
    case Kind::mesh:
      if (!mesh || mesh->triangles.empty()) return "mesh has no triangle";
      for (const KDL::Vector& v : mesh->vertices)
        if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z()))
          return "mesh has a vertex that is not finite";
      for (const auto& t : mesh->triangles)
        for (const std::size_t i : t)
          if (i >= mesh->vertices.size()) return "mesh has a triangle with a vertex index out of range";
      return "";
    case Kind::half_space:
      return "";
  }
  return "unknown shape";
}

const char* toString(Geometry::Kind kind) noexcept {
  switch (kind) {
    case Geometry::Kind::box:
      return "box";
    case Geometry::Kind::sphere:
      return "sphere";
    case Geometry::Kind::cylinder:
      return "cylinder";
    case Geometry::Kind::mesh:
      return "mesh";
    case Geometry::Kind::half_space:
      return "half_space";
  }
  return "unknown";
}

}  // namespace kuka_kdl::collision
