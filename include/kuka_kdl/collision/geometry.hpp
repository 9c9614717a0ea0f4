/// \file
/// \brief Collision shapes (namespace kuka_kdl::collision): boxes, spheres, cylinders, triangle meshes read from
///        STL or COLLADA files, and half-spaces (a floor), and the error their readers throw.
#pragma once

#include <kuka_kdl/core/error.hpp>

#include <kdl/frames.hpp>

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace kuka_kdl::collision {

/// \brief Bad collision input: a mesh that cannot be read, a shape no body can have (a zero or negative size,
///        NaN), an SRDF naming links the model does not have, a cell object that is not well formed.
///        what() names the file and the element ("meshes/link_2.stl: …", "link 'link_2' <collision> 1: …").
class CollisionError : public core::InputError {
 public:
  using core::InputError::InputError;
};

/// \brief Triangles in the mesh's own frame (m): vertices and, per triangle, three vertex indices.
struct TriangleMesh {
  std::vector<KDL::Vector> vertices;
  std::vector<std::array<std::size_t, 3>> triangles;
};

/// \brief The triangles of a binary or ASCII STL file's bytes. \p source names it in messages.
/// \throws CollisionError if the bytes are neither (a truncated binary STL, a facet with 2 vertices, text
///         that is not a number, a NaN or infinite coordinate) or hold no triangle.
TriangleMesh parseStl(const std::string& bytes, const std::string& source);

/// \brief The triangles of a COLLADA (.dae) document: every <triangles>, <polylist> and <polygons> (fans) of
///        the geometries the visual scene instantiates, under their nodes' <matrix>/<translate>/<rotate>/
///        <scale>, in metres (<unit meter>) with Z up (<up_axis> Y_UP and X_UP rotated).
/// \throws CollisionError naming the element at fault, or if there is no triangle.
TriangleMesh parseDae(const std::string& text, const std::string& source);

/// \brief The mesh in file \p path: STL or DAE by its extension (any case), read with core::readFile's cap.
/// \throws CollisionError naming the file: unreadable, another format, or not a mesh (parseStl, parseDae).
TriangleMesh readMesh(const std::string& path);

/// \brief One shape in its own frame. A box is centred, edges along the axes; a cylinder is centred with its
///        axis along z; a half-space is the solid z ≤ 0 of its frame (a floor whose top is its frame's xy plane).
struct Geometry {
  enum class Kind { box, sphere, cylinder, mesh, half_space };
  Kind kind = Kind::box;
  KDL::Vector size;                          ///< box: edge lengths (m)
  double radius = 0;                         ///< sphere, cylinder (m)
  double length = 0;                         ///< cylinder (m)
  std::shared_ptr<const TriangleMesh> mesh;  ///< mesh: its triangles, scaled
  std::string mesh_file;                     ///< mesh: the file it was read from (for messages), may be empty

  static Geometry box(double x, double y, double z);
  static Geometry sphere(double radius);
  static Geometry cylinder(double radius, double length);
  static Geometry halfSpace();
  static Geometry fromMesh(TriangleMesh mesh, std::string file = {});

  /// Empty if the shape is well formed, else what is wrong ("box size 0 0.1 0.1: every edge must be > 0",
  /// "mesh has no triangle", "a vertex is not finite").
  std::string problem() const;
};

const char* toString(Geometry::Kind kind) noexcept;  ///< "box", "sphere", "cylinder", "mesh", "half_space"

}  // namespace kuka_kdl::collision
