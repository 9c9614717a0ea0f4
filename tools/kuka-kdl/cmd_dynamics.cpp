// kuka-kdl dynamics: joint torques by KDL's recursive Newton–Euler and by the Lagrange–Euler trace
// model, side by side, with the mass matrix, Coriolis/centrifugal and gravity terms.
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/dynamics/payload.hpp>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace kuka_kdl::cli {

namespace {

struct DynamicsArgs {
  std::string model;
  std::string joints, qd, qdd;
  std::string base = "base_link";
  std::string tip = "flange";
  double payload = 0;
  std::string payload_cog = "0,0,0";
  bool degrees = false;
  bool json = false;
};

std::vector<double> toVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// The state and the payload of the arguments.
struct DynamicsInput {
  KDL::JntArray q, qd, qdd;
  KDL::RigidBodyInertia payload = KDL::RigidBodyInertia::Zero();
};

DynamicsInput parseInput(const DynamicsArgs& a, unsigned n) {
  if (a.joints.empty()) throw UsageError("--joints is required");
  DynamicsInput in;
  in.q = parseJointValues(a.joints, "--joints", n, a.degrees);
  in.qd = parseJointValues(a.qd, "--qd", n, a.degrees);
  in.qdd = parseJointValues(a.qdd, "--qdd", n, a.degrees);
  if (!(a.payload >= 0) || !std::isfinite(a.payload)) throw UsageError("--payload: must be a mass >= 0 (kg)");
  const auto cog = parseNumberList(a.payload_cog, "--payload-cog");
  if (cog.size() != 3) throw UsageError("--payload-cog: expected x,y,z (m, in the tip frame)");
  in.payload = KDL::RigidBodyInertia(a.payload, KDL::Vector(cog[0], cog[1], cog[2]));
  return in;
}

// KDL's RNE and ChainDynParam (the payload as one more fixed segment) beside the Lagrange-Euler model.
struct Torques {
  KDL::JntArray tau_rne, coriolis, grav;  // KDL
  Eigen::VectorXd tau_le, h, c;           // Lagrange-Euler
  Eigen::MatrixXd d;
};

Torques computeTorques(const KDL::Chain& arm, const DynamicsInput& in) {
  const unsigned n = arm.getNrOfJoints();
  const KDL::Vector gravity = core::uprightGravity();
  const KDL::Chain chain = dynamics::withPayload(arm, in.payload);
  KDL::ChainIdSolver_RNE rne(chain, gravity);
  KDL::ChainDynParam dyn(chain, gravity);
  dynamics::LagrangeEuler le(arm, gravity);
  if (in.payload.getMass() > 0) le.setPayload(in.payload);

  Torques t{KDL::JntArray(n), KDL::JntArray(n), KDL::JntArray(n), {}, {}, {}, {}};
  KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntSpaceInertiaMatrix mass(n);
  if (rne.CartToJnt(in.q, in.qd, in.qdd, none, t.tau_rne) < 0 || dyn.JntToMass(in.q, mass) < 0 ||
      dyn.JntToCoriolis(in.q, in.qd, t.coriolis) < 0 || dyn.JntToGravity(in.q, t.grav) < 0)
    throw UsageError("KDL's dynamics solvers failed on this chain");
  le.inverseDynamics(in.q, in.qd, in.qdd, t.tau_le);
  le.massMatrix(in.q, t.d);
  le.coriolisCentrifugal(in.q, in.qd, t.h);
  le.gravity(in.q, t.c);
  return t;
}

// Huge finite inputs can overflow: a result that is not finite is an error naming the joint (printed
// here); false then.
bool allFinite(const KinematicChain& kc, const Torques& t) {
  for (unsigned i = 0; i < kc.dof(); ++i) {
    const std::pair<const char*, double> terms[] = {
        {"tau RNE", t.tau_rne(i)}, {"tau Lagrange-Euler", t.tau_le(i)}, {"coriolis", t.h(i)},
        {"gravity", t.c(i)},       {"KDL coriolis", t.coriolis(i)},     {"KDL gravity", t.grav(i)}};
    for (const auto& [what, v] : terms)
      if (!std::isfinite(v)) {
        std::cerr << "kuka-kdl dynamics: joint '" << printable(kc.joints[i].name) << "': " << what << " is "
                  << fixed(v, 0) << ", not a finite torque (the inputs are too large)\n";
        return false;
      }
    if (!t.d.row(i).allFinite()) {
      std::cerr << "kuka-kdl dynamics: joint '" << printable(kc.joints[i].name)
                << "': the mass matrix row is not finite (the inputs are too large)\n";
      return false;
    }
  }
  return true;
}

void printJson(const LoadedChain& loaded, double payload_kg, const Torques& t, double max_rel) {
  const KinematicChain& kc = loaded.chain;
  nlohmann::ordered_json j = jsonHeader(loaded);
  j["joint_names"] = kc.jointNames();
  j["payload_kg"] = payload_kg;
  j["tau_rne"] = toVector(t.tau_rne.data);
  j["tau_lagrange"] = toVector(t.tau_le);
  j["max_rel_diff"] = max_rel;
  nlohmann::ordered_json m = nlohmann::ordered_json::array();
  for (unsigned r = 0; r < kc.dof(); ++r) m.push_back(toVector(t.d.row(r).transpose()));
  j["mass_matrix"] = m;
  j["coriolis"] = toVector(t.h);
  j["gravity"] = toVector(t.c);
  j["kdl"] = {{"coriolis", toVector(t.coriolis.data)}, {"gravity", toVector(t.grav.data)}};
  std::cout << jsonText(j);
}

void printText(const KinematicChain& kc, const Torques& t, double max_rel) {
  std::cout << formatted("%-6s %14s %14s %14s %14s\n", "joint", "tau RNE [Nm]", "tau L-E [Nm]", "coriolis", "gravity");
  for (unsigned i = 0; i < kc.dof(); ++i)
    std::cout << formatted("%-6s %14.6f %14.6f %14.6f %14.6f\n", kc.joints[i].name.c_str(), t.tau_rne(i), t.tau_le(i),
                           t.h(i), t.c(i));
  std::cout << formatted("max relative difference RNE vs Lagrange-Euler: %.3g\n", max_rel);
}

int runDynamics(const DynamicsArgs& a) {
  const LoadedChain loaded = loadChain(a.model, a.base, a.tip);
  const DynamicsInput in = parseInput(a, loaded.chain.dof());
  warnJointUnits("kuka-kdl dynamics", "--joints", model::UnitCheck(loaded.chain), in.q, a.degrees);
  const Torques t = computeTorques(loaded.chain.chain, in);
  if (!allFinite(loaded.chain, t)) return kFindings;
  const double scale = std::max(1e-12, t.tau_rne.data.cwiseAbs().maxCoeff());
  const double max_rel = (t.tau_le - t.tau_rne.data).cwiseAbs().maxCoeff() / scale;
  if (a.json)
    printJson(loaded, a.payload, t, max_rel);
  else
    printText(loaded.chain, t, max_rel);
  return kOk;
}

}  // namespace

Action addDynamicsCommand(CLI::App& app) {
  auto args = std::make_shared<DynamicsArgs>();
  CLI::App* sub = app.add_subcommand("dynamics", "Joint torques: KDL's RNE beside the Lagrange-Euler trace model");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  CLI::Option* joints = sub->add_option("--joints,-q", args->joints, "joint positions q1,...,qn (rad, or deg with --deg)");
  addDeprecatedAlias(sub, "--q", joints, args->joints);
  sub->add_option("--qd", args->qd, "joint velocities (rad/s, or deg/s); default 0");
  sub->add_option("--qdd", args->qdd, "joint accelerations (rad/s², or deg/s²); default 0");
  sub->add_option("--base", args->base, "base link of the chain")->capture_default_str();
  sub->add_option("--tip", args->tip, "tip link of the chain (the payload is fixed to it)")->capture_default_str();
  sub->add_option("--payload", args->payload, "payload mass at the tip (kg)")->check(finiteNumber());
  sub->add_option("--payload-cog", args->payload_cog, "payload centre of mass in the tip frame (m)")
      ->capture_default_str();
  sub->add_flag("--deg", args->degrees, "joint values (and their rates) are in degrees");
  sub->add_flag("--json", args->json, "print JSON");
  return [args] { return runDynamics(*args); };
}

}  // namespace kuka_kdl::cli
