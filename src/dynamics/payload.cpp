#include <kuka_kdl/dynamics/payload.hpp>

#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/model/inertia.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kuka_kdl::dynamics {

namespace {

std::string momentsText(const Eigen::Vector3d& p) {
  return core::general(p(0)) + ", " + core::general(p(1)) + ", " + core::general(p(2)) + " kg m^2";
}

}  // namespace

core::Result checkPayload(const KDL::RigidBodyInertia& payload) {
  const auto fail = [](const std::string& message) {
    return core::Result::failure(core::Outcome::invalid_input, message, "payload");
  };
  const double m = payload.getMass();
  const Eigen::Vector3d com = core::toEigen(payload.getCOG());
  const Eigen::Matrix3d about_origin = model::toMatrix(payload.getRotationalInertia());
  if (!std::isfinite(m) || !com.allFinite() || !about_origin.allFinite())
    return fail("the mass, centre of mass and inertia must be finite");
  if (m < 0) return fail("the mass must be >= 0 (kg), got " + core::general(m));
  if (m == 0) return core::Result::success();
  const Eigen::Matrix3d about_com = model::inertiaAboutCom(m, com, about_origin);
  const model::InertiaCheck c = model::checkInertia(m, com, about_com);
  // The tolerance of the tensor kept about the tip origin: a point mass's moments about its centre of mass
  // come out of that subtraction as round-off around zero.
  const double tol = 1e-12 * std::max(about_origin.cwiseAbs().maxCoeff(), c.principal_moments.cwiseAbs().maxCoeff());
  const Eigen::Vector3d& p = c.principal_moments;  // ascending
  if ((about_com - about_com.transpose()).cwiseAbs().maxCoeff() > tol || p(0) < -tol)
    return fail(
        "the rotational inertia about the centre of mass is not symmetric positive semi-definite "
        "(principal moments " +
        momentsText(p) + ")");
  if (p(0) + p(1) < p(2) - tol)
    return fail("the principal moments violate the triangle inequality I1 + I2 >= I3 (" + momentsText(p) + ")");
  return core::Result::success();
}

KDL::Chain withPayload(const KDL::Chain& chain, const KDL::RigidBodyInertia& payload) {
  if (const core::Result r = checkPayload(payload); !r) throw std::invalid_argument(r.message);
  KDL::Chain out = chain;
  if (payload.getMass() > 0)
    out.addSegment(KDL::Segment("payload", KDL::Joint(KDL::Joint::None), KDL::Frame::Identity(), payload));
  return out;
}

}  // namespace kuka_kdl::dynamics
