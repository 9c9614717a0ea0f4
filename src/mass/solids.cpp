#include <kuka_kdl/mass/solids.hpp>

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/model/inertia.hpp>

#include <cmath>

namespace kuka_kdl::mass {

using core::kPi;
using model::parallelAxis;

Eigen::Matrix3d inertiaAboutOrigin(const MassProperties& mp) {
  return model::inertiaAboutOrigin(mp.mass, mp.com, mp.inertia);
}

MassProperties operator+(const MassProperties& a, const MassProperties& b) {
  MassProperties s;
  s.mass = a.mass + b.mass;
  if (s.mass == 0) return s;
  s.com = (a.mass * a.com + b.mass * b.com) / s.mass;
  s.inertia = a.inertia + parallelAxis(a.mass, a.com - s.com) + b.inertia + parallelAxis(b.mass, b.com - s.com);
  return s;
}

MassProperties transformed(const MassProperties& mp, const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  MassProperties out;
  out.mass = mp.mass;
  out.com = r * mp.com + t;
  out.inertia = model::rotateTensor(r, mp.inertia);
  return out;
}

Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy.x()), sr = std::sin(rpy.x());
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Eigen::Matrix3d rz, ry, rx;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  return rz * ry * rx;
}

double Solid::volume() const noexcept {
  switch (shape) {
    case Shape::box:
      return size.x() * size.y() * size.z();
    case Shape::cylinder:
      return kPi * radius * radius * length;
    case Shape::tube:
      return kPi * (radius * radius - inner_radius * inner_radius) * length;
    case Shape::sphere:
      return 4.0 / 3.0 * kPi * radius * radius * radius;
  }
  return 0;
}

Eigen::Matrix3d Solid::unitInertia() const noexcept {
  const double m = volume();
  Eigen::Vector3d d = Eigen::Vector3d::Zero();  // every Shape sets it; an invalid enum value gets zeros
  switch (shape) {
    case Shape::box: {
      const Eigen::Vector3d s2 = size.cwiseProduct(size);
      d << s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y();
      d *= m / 12.0;
      break;
    }
    case Shape::cylinder: {
      const double lateral = m * (3 * radius * radius + length * length) / 12.0;
      d << lateral, lateral, m * radius * radius / 2.0;
      break;
    }
    case Shape::tube: {
      const double r2 = radius * radius + inner_radius * inner_radius;
      const double lateral = m * (3 * r2 + length * length) / 12.0;
      d << lateral, lateral, m * r2 / 2.0;
      break;
    }
    case Shape::sphere: {
      const double i = 2.0 / 5.0 * m * radius * radius;
      d << i, i, i;
      break;
    }
  }
  return d.asDiagonal();
}

std::string solidDefect(const Solid& s) {
  if (!s.xyz.allFinite() || !s.rpy.allFinite() || !s.size.allFinite() || !std::isfinite(s.radius) ||
      !std::isfinite(s.inner_radius) || !std::isfinite(s.length) || !std::isfinite(s.relative_density))
    return "a value is not finite";
  if (s.sign != 1 && s.sign != -1) return "sign must be +1 or -1";
  if (!(s.relative_density > 0)) return "relative_density must be > 0";
  switch (s.shape) {
    case Solid::Shape::box:
      if (!(s.size.minCoeff() > 0)) return "box size must be > 0 in x, y and z";
      break;
    case Solid::Shape::cylinder:
      if (!(s.radius > 0) || !(s.length > 0)) return "cylinder radius and length must be > 0";
      break;
    case Solid::Shape::tube:
      if (!(s.length > 0) || !(s.inner_radius >= 0) || !(s.radius > s.inner_radius))
        return "tube needs length > 0 and outer_radius > inner_radius >= 0";
      break;
    case Solid::Shape::sphere:
      if (!(s.radius > 0)) return "sphere radius must be > 0";
      break;
  }
  return {};
}

MassProperties compose(const std::vector<Solid>& solids, double link_mass) {
  if (!(link_mass > 0) || !std::isfinite(link_mass)) throw std::invalid_argument("link mass must be > 0");
  if (solids.empty()) throw std::invalid_argument("no solids");
  double weighted_volume = 0;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const std::string defect = solidDefect(solids[i]);
    if (!defect.empty()) throw std::invalid_argument("solid " + std::to_string(i) + ": " + defect);
    weighted_volume += solids[i].sign * solids[i].relative_density * solids[i].volume();
  }
  if (!(weighted_volume > 0)) throw std::invalid_argument("the net (signed) volume is not positive");
  const double rho = link_mass / weighted_volume;
  // First moments and second moments about the link origin, accumulated with signs.
  double mass = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d about_origin = Eigen::Matrix3d::Zero();
  for (const Solid& s : solids) {
    const double k = s.sign * s.relative_density * rho;
    const Eigen::Matrix3d r = rpyMatrix(s.rpy);
    const double m = k * s.volume();
    mass += m;
    first += m * s.xyz;
    about_origin += model::rotateTensor(r, s.unitInertia(), k) + parallelAxis(m, s.xyz);
  }
  MassProperties mp;
  mp.mass = mass;
  mp.com = first / mass;
  mp.inertia = model::inertiaAboutCom(mass, mp.com, about_origin);
  return mp;
}

Eigen::Matrix3d CadMassReport::tensorAboutCadOrigin() const {
  const double k = convention == ProductConvention::integral ? -1.0 : 1.0;
  Eigen::Matrix3d t;
  t << moments.x(), k * products.x(), k * products.y(),  //
      k * products.x(), moments.y(), k * products.z(),   //
      k * products.y(), k * products.z(), moments.z();
  return t;
}

MassProperties CadMassReport::centroidalInCad() const {
  MassProperties mp;
  mp.mass = mass;
  mp.com = centroid;
  mp.inertia = model::inertiaAboutCom(mass, centroid, tensorAboutCadOrigin());
  return mp;
}

MassProperties CadMassReport::inLinkFrame() const {
  return transformed(centroidalInCad(), link_from_cad, -(link_from_cad * link_origin));
}

}  // namespace kuka_kdl::mass
