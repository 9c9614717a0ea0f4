// Private to src/collision/: shapes as FCL geometry, and the signed distance of two posed shapes (FCL's
// collide and distance; a half-space by its support point, which FCL 0.7's distance cannot take).
#pragma once

#include <kuka_kdl/collision/geometry.hpp>

#include <fcl/fcl.h>

#include <memory>

namespace kuka_kdl::collision::detail {

using FclGeometry = std::shared_ptr<const fcl::CollisionGeometryd>;

/// The FCL shape of \p g (an OBBRSS tree for a mesh); null for a half-space.
FclGeometry toFcl(const Geometry& g);

fcl::Transform3d toFcl(const KDL::Frame& f);

/// One posed shape.
struct Posed {
  const Geometry* geometry = nullptr;
  const fcl::CollisionGeometryd* fcl = nullptr;  // null for a half-space
  fcl::Transform3d pose;
  fcl::AABBd box;  // world-aligned bounds (a half-space: unbounded)
};

Posed posed(const Geometry& g, const FclGeometry& f, const KDL::Frame& pose);

/// The signed distance of a pair and its points.
struct Separation {
  bool collision = false;
  double distance = 0;  // < 0: penetration depth
  KDL::Vector point_a, point_b;
};

/// In collision (signed distance < 0) or not, with the signed distance when \p with_distance; without it the
/// distance of a pair not in collision is left at +inf.
Separation separation(const Posed& a, const Posed& b, bool with_distance);

/// A lower bound of the distance of the two (0 when their bounds overlap or one is a half-space).
double lowerBound(const Posed& a, const Posed& b);

}  // namespace kuka_kdl::collision::detail
