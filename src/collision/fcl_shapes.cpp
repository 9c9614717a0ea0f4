// Shapes as FCL geometry and the signed distance of two of them (src/collision/fcl_shapes.hpp).
#include "fcl_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kuka_kdl::collision::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KDL::Vector toKdl(const fcl::Vector3d& v) {
  return KDL::Vector(v.x(), v.y(), v.z());
}

fcl::Vector3d toEigen(const KDL::Vector& v) {
  return fcl::Vector3d(v.x(), v.y(), v.z());
}

// The deepest point of \p s against the plane through p0 with normal n (the support point in -n): its
// signed height above the plane and the point.
std::pair<double, fcl::Vector3d> lowestPoint(const Posed& s, const fcl::Vector3d& n, const fcl::Vector3d& p0) {
  const fcl::Matrix3d R = s.pose.linear();
  const fcl::Vector3d c = s.pose.translation();
  const Geometry& g = *s.geometry;
  fcl::Vector3d p = c;
  switch (g.kind) {
    case Geometry::Kind::box: {
      const double h[3] = {g.size.x() / 2, g.size.y() / 2, g.size.z() / 2};
      for (int i = 0; i < 3; ++i) p -= (n.dot(R.col(i)) >= 0 ? 1.0 : -1.0) * h[i] * R.col(i);
      break;
    }
    case Geometry::Kind::sphere:
      p = c - g.radius * n;
      break;
    case Geometry::Kind::cylinder: {
      const fcl::Vector3d u = R.col(2);
      const double nu = n.dot(u);
      const fcl::Vector3d w = n - nu * u;
      p = c - (nu >= 0 ? 1.0 : -1.0) * g.length / 2 * u;
      if (w.norm() > 0) p -= g.radius * w.normalized();
      break;
    }
    case Geometry::Kind::mesh: {
      double best = kInf;
      for (const KDL::Vector& v : g.mesh->vertices) {
        const fcl::Vector3d x = s.pose * toEigen(v);
        if (n.dot(x) < best) {
          best = n.dot(x);
          p = x;
        }
      }
      break;
    }
    case Geometry::Kind::half_space:
      return {-kInf, c};
  }
  return {n.dot(p - p0), p};
}

Separation halfSpaceSeparation(const Posed& plane, const Posed& s, bool plane_first) {
  const fcl::Vector3d n = plane.pose.linear().col(2), p0 = plane.pose.translation();
  const auto [height, p] = lowestPoint(s, n, p0);
  Separation out;
  out.collision = height < 0;
  out.distance = height;
  const fcl::Vector3d on_plane = p - height * n;
  out.point_a = toKdl(plane_first ? on_plane : p);
  out.point_b = toKdl(plane_first ? p : on_plane);
  return out;
}

}  // namespace

fcl::Transform3d toFcl(const KDL::Frame& f) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
  t.translation() = toEigen(f.p);
  return t;
}

FclGeometry toFcl(const Geometry& g) {
  std::shared_ptr<fcl::CollisionGeometryd> out;
  switch (g.kind) {
    case Geometry::Kind::box:
      out = std::make_shared<fcl::Boxd>(g.size.x(), g.size.y(), g.size.z());
      break;
    case Geometry::Kind::sphere:
      out = std::make_shared<fcl::Sphered>(g.radius);
      break;
    case Geometry::Kind::cylinder:
      out = std::make_shared<fcl::Cylinderd>(g.radius, g.length);
      break;
    case Geometry::Kind::mesh: {
      auto m = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Vector3d> v;
      v.reserve(g.mesh->vertices.size());
      for (const KDL::Vector& x : g.mesh->vertices) v.push_back(toEigen(x));
      std::vector<fcl::Triangle> t;
      t.reserve(g.mesh->triangles.size());
      for (const auto& tri : g.mesh->triangles) t.emplace_back(tri[0], tri[1], tri[2]);
      m->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
      m->addSubModel(v, t);
      m->endModel();
      out = m;
      break;
    }
    case Geometry::Kind::half_space:
      return nullptr;
  }
  out->computeLocalAABB();
  return out;
}

Posed posed(const Geometry& g, const FclGeometry& f, const KDL::Frame& pose) {
  Posed p;
  p.geometry = &g;
  p.fcl = f.get();
  p.pose = toFcl(pose);
  if (f) {  // the local box's corners, posed: bounds that hold for every shape kind
    const fcl::AABBd& local = f->aabb_local;
    p.box = fcl::AABBd(p.pose * local.min_);
    for (int k = 1; k < 8; ++k)
      p.box += p.pose * fcl::Vector3d(k & 1 ? local.max_.x() : local.min_.x(), k & 2 ? local.max_.y() : local.min_.y(),
                                      k & 4 ? local.max_.z() : local.min_.z());
  } else
    p.box = fcl::AABBd(fcl::Vector3d::Constant(-kInf), fcl::Vector3d::Constant(kInf));
  return p;
}

double lowerBound(const Posed& a, const Posed& b) {
  if (a.fcl == nullptr || b.fcl == nullptr || a.box.overlap(b.box)) return 0;
  return a.box.distance(b.box);
}

Separation separation(const Posed& a, const Posed& b, bool with_distance) {
  if (a.fcl == nullptr) return halfSpaceSeparation(a, b, true);
  if (b.fcl == nullptr) return halfSpaceSeparation(b, a, false);
  Separation out;
  fcl::CollisionRequestd creq(8, true);
  fcl::CollisionResultd cres;
  if (a.box.overlap(b.box)) fcl::collide(a.fcl, a.pose, b.fcl, b.pose, creq, cres);
  if (cres.isCollision()) {
    out.collision = true;
    std::size_t deepest = 0;
    for (std::size_t i = 1; i < cres.numContacts(); ++i)
      if (cres.getContact(i).penetration_depth > cres.getContact(deepest).penetration_depth) deepest = i;
    const fcl::Contactd& c = cres.getContact(deepest);
    out.distance = -std::max(c.penetration_depth, 0.0);
    out.point_a = out.point_b = toKdl(c.pos);
    return out;
  }
  out.distance = kInf;
  if (!with_distance) return out;
  fcl::DistanceRequestd dreq(true);
  dreq.distance_tolerance = 1e-12;
  fcl::DistanceResultd dres;
  fcl::distance(a.fcl, a.pose, b.fcl, b.pose, dreq, dres);
  out.distance = std::max(dres.min_distance, 0.0);
  out.point_a = toKdl(dres.nearest_points[0]);
  out.point_b = toKdl(dres.nearest_points[1]);
  return out;
}

}  // namespace kuka_kdl::collision::detail
