/// \file
/// \brief Mass properties of simplified solid models (boxes, cylinders, tubes, spheres, with signs
///        for removed material) and of CAD mass-property reports. Eigen only; no I/O.
#pragma once

#include <kuka_kdl/core/eigen_abi.hpp>
#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace kuka_kdl::mass {

/// \brief Mass, centre of mass and the inertia tensor about the centre of mass, all in one
///        reference frame (metres, kg, kg·m²). The tensor uses the usual sign: off-diagonal
///        entries are −∫xy dm.
struct MassProperties {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// \brief The inertia tensor about the reference origin of a body (parallel-axis theorem).
Eigen::Matrix3d inertiaAboutOrigin(const MassProperties& mp);

/// \brief Sum of two bodies (both in the same reference frame).
MassProperties operator+(const MassProperties& a, const MassProperties& b);

/// \brief The body expressed in another frame: p' = R·p + t.
MassProperties transformed(const MassProperties& mp, const Eigen::Matrix3d& r, const Eigen::Vector3d& t);

/// \brief URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy);

/// \brief One primitive of a solid model, posed in its link frame.
/// \note Cylinders and tubes lie along their local z axis, as URDF cylinders do; box \c size is
///       the full edge lengths.
struct Solid {
  enum class Shape { box, cylinder, tube, sphere };
  Shape shape = Shape::box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box
  double radius = 0;                               ///< cylinder, sphere; outer radius of a tube
  double inner_radius = 0;                         ///< tube
  double length = 0;                               ///< cylinder, tube
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();   ///< centre of the primitive in the link frame
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();   ///< orientation of the primitive in the link frame
  int sign = +1;                                   ///< −1: material removed from the other solids of the link
  double relative_density = 1;                     ///< density relative to the link's base density
  std::string note;

  /// Volume, m³ (always positive; \c sign is applied by the composition).
  double volume() const noexcept;
  /// Inertia about the primitive's own centroid, in its own axes, for unit density.
  Eigen::Matrix3d unitInertia() const noexcept;
};

/// \brief Why a primitive cannot be used: empty when it is fine, else e.g. "radius must be > 0".
std::string solidDefect(const Solid& s);

/// \brief Composes the solids of one link into a body of total mass \p link_mass with one base
///        density ρ = link_mass / Σ sign·relative_density·volume (relative densities scale it).
/// \throws std::invalid_argument if a primitive is defective, the net weighted volume is not
///         positive, or \p link_mass is not positive.
MassProperties compose(const std::vector<Solid>& solids, double link_mass);

/// \brief A CAD mass-property report (e.g. Solid Edge's "Physical Properties"): moments and products
///        about the CAD origin in CAD axes, the centroid, and where the link frame is.
struct CadMassReport {
  /// How the CAD tool prints products of inertia.
  enum class ProductConvention {
    integral,  ///< P_xy = +∫xy dm (Solid Edge, SolidWorks): the tensor entry is −P_xy
    tensor,    ///< the printed value is the tensor entry −∫xy dm
  };
  double mass = 0;
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();   ///< Ixx, Iyy, Izz about the CAD origin
  Eigen::Vector3d products = Eigen::Vector3d::Zero();  ///< xy, xz, yz as printed
  ProductConvention convention = ProductConvention::integral;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();           ///< in CAD coordinates
  Eigen::Vector3d link_origin = Eigen::Vector3d::Zero();        ///< link frame origin in CAD coordinates
  Eigen::Matrix3d link_from_cad = Eigen::Matrix3d::Identity();  ///< rotation CAD axes -> link axes

  /// The inertia tensor about the CAD origin, in CAD axes, usual sign.
  Eigen::Matrix3d tensorAboutCadOrigin() const;
  /// The body about its centroid, in CAD axes (parallel-axis theorem, Steiner).
  MassProperties centroidalInCad() const;
  /// The body in the link frame: com = R·(centroid − link_origin), inertia R·I_c·Rᵀ.
  MassProperties inLinkFrame() const;
};

}  // namespace kuka_kdl::mass
