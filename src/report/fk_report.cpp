// kuka-kdl fk's result, text and JSON (fk_report.hpp).
#include <kuka_kdl/report/fk_report.hpp>

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>

#include "../core/json_text.hpp"
#include "report_json.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>

#include <iomanip>
#include <sstream>

namespace kuka_kdl::report {

namespace {

using core::fixedNoNegativeZero;
using Json = nlohmann::ordered_json;

// The orientation three ways: quaternion (x, y, z, w), roll-pitch-yaw and KUKA's A, B, C.
struct Orientation {
  double qx = 0, qy = 0, qz = 0, qw = 1, roll = 0, pitch = 0, yaw = 0;
  explicit Orientation(const KDL::Rotation& r) {
    r.GetQuaternion(qx, qy, qz, qw);
    r.GetRPY(roll, pitch, yaw);
  }
};

void frameRows(std::ostream& o, const KDL::Frame& f) {
  for (int r = 0; r < 4; ++r) {
    o << "  ";
    for (int c = 0; c < 4; ++c) {
      const double v = r < 3 ? (c < 3 ? f.M(r, c) : f.p(r)) : (c == 3 ? 1.0 : 0.0);
      o << " " << std::setw(10) << fixedNoNegativeZero(v, 6);
    }
    o << "\n";
  }
}

}  // namespace

FkResult forwardKinematics(const KinematicChain& chain, const KDL::JntArray& q) {
  FkResult r;
  r.q = q;
  if (q.rows() != chain.dof()) {
    r.result = core::Result::failure(
        core::Outcome::invalid_input,
        std::to_string(q.rows()) + " joint values for " + std::to_string(chain.dof()) + " joints", "q");
    return r;
  }
  KDL::ChainFkSolverPos_recursive fk(chain.chain);
  if (fk.JntToCart(q, r.frame) < 0) {
    r.result = core::Result::failure(core::Outcome::no_solution, "forward kinematics failed", "chain");
    return r;
  }
  const KDL::JntArray lo = chain.lowerLimits(), hi = chain.upperLimits();
  for (unsigned int i = 0; i < chain.dof(); ++i)
    if (q(i) < lo(i) || q(i) > hi(i)) r.joints_outside_limits.push_back(chain.joints[i].name);
  return r;
}

std::string fkText(const task::ReportHeader& header, const KinematicChain& chain, const FkResult& fk) {
  const auto num = [](double v) { return fixedNoNegativeZero(v, 6); };
  const KDL::Frame& f = fk.frame;
  const Orientation o(f.M);
  const conventions::KukaXyzAbc k = conventions::toKukaXyzAbc(f);
  std::ostringstream s;
  s << "model      " << header.model << " (robot '" << header.robot << "')\n";
  s << "chain      " << header.base << " -> " << header.tip << ", " << chain.dof() << " joints\n";
  s << "q [deg]   ";
  for (unsigned int i = 0; i < chain.dof(); ++i)
    s << " " << chain.joints[i].name << "=" << fixedNoNegativeZero(fk.q(i) * 180 / core::kPi, 4);
  s << "\nframe (" << header.tip << " in " << header.base << ")\n";
  frameRows(s, f);
  s << "position   [m]        " << num(f.p.x()) << " " << num(f.p.y()) << " " << num(f.p.z()) << "\n";
  s << "quaternion [x y z w]  " << num(o.qx) << " " << num(o.qy) << " " << num(o.qz) << " " << num(o.qw) << "\n";
  s << "rpy        [rad]      " << num(o.roll) << " " << num(o.pitch) << " " << num(o.yaw) << "\n";
  const auto mm = [](double v) { return fixedNoNegativeZero(v, 3); };
  s << "KUKA       X " << mm(k.x) << "  Y " << mm(k.y) << "  Z " << mm(k.z) << " mm   A " << mm(k.a) << "  B "
    << mm(k.b) << "  C " << mm(k.c) << " deg\n";
  return s.str();
}

std::string fkJson(const task::ReportHeader& header, const KinematicChain& chain, const FkResult& fk) {
  const KDL::Frame& f = fk.frame;
  const Orientation o(f.M);
  const conventions::KukaXyzAbc k = conventions::toKukaXyzAbc(f);
  Json j = detail::headerJson(header);
  j["joint_names"] = chain.jointNames();
  j["q"] = detail::values(fk.q.data);
  j["in_limits"] = fk.joints_outside_limits.empty();
  j["joints_outside_limits"] = fk.joints_outside_limits;
  j["frame"] = core::detail::frameJson(f);
  j["position"] = {f.p.x(), f.p.y(), f.p.z()};
  j["quaternion"] = {{"x", o.qx}, {"y", o.qy}, {"z", o.qz}, {"w", o.qw}};
  j["rpy"] = {o.roll, o.pitch, o.yaw};
  j["kuka_xyzabc"] = {{"x", k.x}, {"y", k.y}, {"z", k.z}, {"a", k.a}, {"b", k.b}, {"c", k.c}};
  return core::detail::jsonText(j);
}

}  // namespace kuka_kdl::report
