// kuka-kdl dynamics' result, text and JSON (dynamics_report.hpp).
#include <kuka_kdl/report/dynamics_report.hpp>

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/dynamics/payload.hpp>

#include "../core/json_text.hpp"
#include "report_json.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace kuka_kdl::report {

namespace {

using Json = nlohmann::ordered_json;

// KDL's RNE and ChainDynParam (the payload as one more fixed segment) beside the Lagrange-Euler model;
// false if KDL's solvers fail.
bool computeTerms(const KDL::Chain& arm, const DynamicsInput& in, DynamicsResult& t) {
  const unsigned n = arm.getNrOfJoints();
  const KDL::Vector gravity = core::uprightGravity();
  const KDL::Chain chain = dynamics::withPayload(arm, in.payload);
  KDL::ChainIdSolver_RNE rne(chain, gravity);
  KDL::ChainDynParam dyn(chain, gravity);
  dynamics::LagrangeEuler le(arm, gravity);
  if (in.payload.getMass() > 0) le.setPayload(in.payload);
  t.tau_rne = t.kdl_coriolis = t.kdl_gravity = KDL::JntArray(n);
  KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntSpaceInertiaMatrix mass(n);
  if (rne.CartToJnt(in.q, in.qd, in.qdd, none, t.tau_rne) < 0 || dyn.JntToMass(in.q, mass) < 0 ||
      dyn.JntToCoriolis(in.q, in.qd, t.kdl_coriolis) < 0 || dyn.JntToGravity(in.q, t.kdl_gravity) < 0)
    return false;
  le.inverseDynamics(in.q, in.qd, in.qdd, t.tau_lagrange);
  le.massMatrix(in.q, t.mass_matrix);
  le.coriolisCentrifugal(in.q, in.qd, t.coriolis);
  le.gravity(in.q, t.gravity);
  return true;
}

// Huge finite inputs can overflow: the first term that is not finite, named with its joint; ok if none.
core::Result finiteTerms(const KinematicChain& kc, const DynamicsResult& t) {
  for (unsigned i = 0; i < kc.dof(); ++i) {
    const std::string joint = "joint '" + kc.joints[i].name + "'";
    const std::pair<const char*, double> terms[] = {
        {"tau RNE", t.tau_rne(i)}, {"tau Lagrange-Euler", t.tau_lagrange(i)}, {"coriolis", t.coriolis(i)},
        {"gravity", t.gravity(i)}, {"KDL coriolis", t.kdl_coriolis(i)},       {"KDL gravity", t.kdl_gravity(i)}};
    for (const auto& [what, v] : terms)
      if (!std::isfinite(v))
        return core::Result::failure(core::Outcome::no_solution,
                                     joint + ": " + what + " is " + core::fixedNoNegativeZero(v, 0) +
                                         ", not a finite torque (the inputs are too large)",
                                     joint);
    if (!t.mass_matrix.row(i).allFinite())
      return core::Result::failure(core::Outcome::no_solution,
                                   joint + ": the mass matrix row is not finite (the inputs are too large)", joint);
  }
  return core::Result::success();
}

}  // namespace

DynamicsResult computeDynamics(const KinematicChain& chain, const DynamicsInput& input) {
  DynamicsResult r;
  r.payload_kg = input.payload.getMass();
  const unsigned n = chain.dof();
  if (input.q.rows() != n || input.qd.rows() != n || input.qdd.rows() != n) {
    r.result = core::Result::failure(core::Outcome::invalid_input,
                                     "the state has " + std::to_string(input.q.rows()) + ", " +
                                         std::to_string(input.qd.rows()) + ", " + std::to_string(input.qdd.rows()) +
                                         " values for " + std::to_string(n) + " joints",
                                     "q");
    return r;
  }
  if (!computeTerms(chain.chain, input, r)) {
    r.result =
        core::Result::failure(core::Outcome::invalid_input, "KDL's dynamics solvers failed on this chain", "chain");
    return r;
  }
  r.result = finiteTerms(chain, r);
  if (n > 0) {  // (no joint: no torque to compare)
    const double scale = std::max(1e-12, r.tau_rne.data.cwiseAbs().maxCoeff());
    r.max_rel_diff = (r.tau_lagrange - r.tau_rne.data).cwiseAbs().maxCoeff() / scale;
  }
  return r;
}

std::string dynamicsText(const KinematicChain& chain, const DynamicsResult& t) {
  using detail::printed;
  std::string s = printed("%-6s %14s %14s %14s %14s\n", "joint", "tau RNE [Nm]", "tau L-E [Nm]", "coriolis", "gravity");
  for (unsigned i = 0; i < chain.dof(); ++i)
    s += printed("%-6s %14.6f %14.6f %14.6f %14.6f\n", chain.joints[i].name.c_str(), t.tau_rne(i), t.tau_lagrange(i),
                 t.coriolis(i), t.gravity(i));
  return s + printed("max relative difference RNE vs Lagrange-Euler: %.3g\n", t.max_rel_diff);
}

std::string dynamicsJson(const task::ReportHeader& header, const KinematicChain& chain, const DynamicsResult& t) {
  using detail::values;
  Json j = detail::headerJson(header);
  j["joint_names"] = chain.jointNames();
  j["payload_kg"] = t.payload_kg;
  j["tau_rne"] = values(t.tau_rne.data);
  j["tau_lagrange"] = values(t.tau_lagrange);
  j["max_rel_diff"] = t.max_rel_diff;
  Json m = Json::array();
  for (Eigen::Index r = 0; r < t.mass_matrix.rows(); ++r) m.push_back(values(t.mass_matrix.row(r).transpose()));
  j["mass_matrix"] = m;
  j["coriolis"] = values(t.coriolis);
  j["gravity"] = values(t.gravity);
  j["kdl"] = {{"coriolis", values(t.kdl_coriolis.data)}, {"gravity", values(t.kdl_gravity.data)}};
  return core::detail::jsonText(j);
}

}  // namespace kuka_kdl::report
