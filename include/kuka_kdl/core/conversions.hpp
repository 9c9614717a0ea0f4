/// \file
/// \brief KDL ↔ Eigen, the one home of the conversions (kuka_kdl::core). KDL::Rotation stores its
///        matrix row-major in \c data; these copy element by element, so there is no layout to get wrong.
#pragma once

#include <kuka_kdl/core/eigen_abi.hpp>
#include <Eigen/Geometry>
#include <kdl/frames.hpp>

namespace kuka_kdl::core {

inline Eigen::Vector3d toEigen(const KDL::Vector& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

inline Eigen::Matrix3d toEigen(const KDL::Rotation& r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  return m;
}

inline Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = toEigen(f.M);
  t.translation() = toEigen(f.p);
  return t;
}

/// The 4×4 homogeneous matrix of \p f (the papers print frames this way).
inline Eigen::Matrix4d toMatrix4(const KDL::Frame& f) {
  return toEigen(f).matrix();
}

inline KDL::Vector toKdl(const Eigen::Vector3d& v) {
  return KDL::Vector(v.x(), v.y(), v.z());
}

inline KDL::Rotation toKdl(const Eigen::Matrix3d& m) {
  return KDL::Rotation(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}

inline KDL::Frame toKdl(const Eigen::Isometry3d& t) {
  return KDL::Frame(toKdl(Eigen::Matrix3d(t.linear())), toKdl(Eigen::Vector3d(t.translation())));
}

/// The frame of a homogeneous matrix (its last row is not read).
inline KDL::Frame toKdl(const Eigen::Matrix4d& m) {
  return KDL::Frame(toKdl(Eigen::Matrix3d(m.topLeftCorner<3, 3>())), toKdl(Eigen::Vector3d(m.topRightCorner<3, 1>())));
}

}  // namespace kuka_kdl::core
