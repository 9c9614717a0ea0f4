#include <kuka_kdl/kinematics/dh.hpp>

#include <cmath>

namespace kuka_kdl::kinematics {

Eigen::Isometry3d dhTransform(double theta, double d, double a, double alpha) noexcept {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return Eigen::Isometry3d(m);
}

Eigen::Isometry3d dhForward(const DhRow* rows, const double* q, std::size_t n, const Eigen::Isometry3d& base,
                            const Eigen::Isometry3d& tool) noexcept {
  Eigen::Isometry3d t = base;
  for (std::size_t i = 0; i < n; ++i) {
    const DhRow& r = rows[i];
    t = t * dhTransform(r.sign * q[i] + r.offset, r.d, r.a, r.alpha);
  }
  return t * tool;
}

}  // namespace kuka_kdl::kinematics
