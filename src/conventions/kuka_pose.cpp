#include <kuka_kdl/conventions/kuka_pose.hpp>

#include <kuka_kdl/core/constants.hpp>

#include <cmath>
#include <limits>

namespace kuka_kdl::conventions {

namespace {
// Degrees per radian, and its inverse below: the arithmetic the KRL and CLI outputs were pinned with
// (a·(180/π) and a·(1/(180/π)), not a/kDeg).
constexpr double kRadToDeg = 180.0 / core::kPi;

// Maps atan2's [−180, 180] onto (−180, 180].
double halfOpen(double deg) {
  return deg <= -180.0 ? deg + 360.0 : deg;
}
}  // namespace

KukaXyzAbc toKukaXyzAbc(const KDL::Frame& f) noexcept {
  KukaXyzAbc p;
  p.x = f.p.x() * 1000.0;
  p.y = f.p.y() * 1000.0;
  p.z = f.p.z() * 1000.0;
  const KDL::Rotation& r = f.M;
  bool finite = true;
  for (int i = 0; i < 9; ++i) finite = finite && std::isfinite(r.data[i]);
  if (!finite) {  // no angles describe it (atan2 and hypot would still give finite ones)
    p.a = p.b = p.c = std::numeric_limits<double>::quiet_NaN();
    return p;
  }
  const double cb = std::hypot(r(0, 0), r(1, 0));
  double a, b, c;
  if (cb > 1e-12) {
    a = std::atan2(r(1, 0), r(0, 0));
    b = std::atan2(-r(2, 0), cb);
    c = std::atan2(r(2, 1), r(2, 2));
  } else {  // B = ±90: only A − C (B = 90) or A + C (B = −90) is defined; take A = 0
    a = 0;
    b = r(2, 0) < 0 ? core::kHalfPi : -core::kHalfPi;
    c = r(2, 0) < 0 ? std::atan2(r(0, 1), r(1, 1)) : std::atan2(-r(0, 1), r(1, 1));
  }
  p.a = halfOpen(a * kRadToDeg);
  p.b = b * kRadToDeg;
  p.c = halfOpen(c * kRadToDeg);
  return p;
}

KDL::Frame fromKukaXyzAbc(const KukaXyzAbc& p) noexcept {
  const double k = 1.0 / kRadToDeg;
  // Rz(A)·Ry(B)·Rx(C) is KDL's RPY(roll = C, pitch = B, yaw = A).
  return KDL::Frame(KDL::Rotation::RPY(p.c * k, p.b * k, p.a * k),
                    KDL::Vector(p.x / 1000.0, p.y / 1000.0, p.z / 1000.0));
}

}  // namespace kuka_kdl::conventions
