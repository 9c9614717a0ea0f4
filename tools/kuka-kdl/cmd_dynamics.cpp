// kuka-kdl dynamics: joint torques by KDL's recursive Newton–Euler and by the Lagrange–Euler trace
// model, side by side, with the mass matrix, Coriolis/centrifugal and gravity terms.
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/dynamics/massless.hpp>
#include <kuka_kdl/report/dynamics_report.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace kuka_kdl::cli {

namespace {

struct DynamicsArgs {
  std::string model;
  std::string joints, qd, qdd;
  std::string base;  // empty: base_link or the root
  std::string tip;   // empty: flange, else tool0 or the end of the serial chain (loadToolChain)
  double payload = 0;
  std::string payload_cog = "0,0,0";
  bool degrees = false;
  bool json = false;
};

// The state and the payload of the arguments.
report::DynamicsInput parseInput(const DynamicsArgs& a, unsigned n) {
  if (a.joints.empty()) throw UsageError("--joints is required");
  report::DynamicsInput in;
  in.q = parseJointValues(a.joints, "--joints", n, a.degrees);
  in.qd = parseJointValues(a.qd, "--qd", n, a.degrees);
  in.qdd = parseJointValues(a.qdd, "--qdd", n, a.degrees);
  if (!(a.payload >= 0) || !std::isfinite(a.payload)) throw UsageError("--payload: must be a mass >= 0 (kg)");
  const auto cog = parseNumberList(a.payload_cog, "--payload-cog");
  if (cog.size() != 3) throw UsageError("--payload-cog: expected x,y,z (m, in the tip frame)");
  in.payload = KDL::RigidBodyInertia(a.payload, KDL::Vector(cog[0], cog[1], cog[2]));
  return in;
}

int runDynamics(const DynamicsArgs& a) {
  const LoadedChain loaded = loadToolChain(a.model, a.base, a.tip);
  const report::DynamicsInput in = parseInput(a, loaded.chain.dof());
  warnJointUnits("kuka-kdl dynamics", "--joints", model::UnitCheck(loaded.chain), in.q, a.degrees);
  if (const std::string w = dynamics::masslessWarning(loaded.chain); !w.empty())
    std::cerr << "kuka-kdl dynamics: warning: " << printable(w) << "\n";
  const report::DynamicsResult r = report::computeDynamics(loaded.chain, in);
  if (r.result.outcome == core::Outcome::invalid_input) throw UsageError(r.result.message);
  if (!r.result) {  // a term that is not finite (the inputs too large)
    std::cerr << "kuka-kdl dynamics: " << printable(r.result.message) << "\n";
    return kFindings;
  }
  std::cout << (a.json ? report::dynamicsJson(reportHeader(loaded), loaded.chain, r)
                       : report::dynamicsText(loaded.chain, r));
  return kOk;
}

}  // namespace

Action addDynamicsCommand(CLI::App& app) {
  auto args = std::make_shared<DynamicsArgs>();
  CLI::App* sub = app.add_subcommand("dynamics", "Joint torques: KDL's RNE beside the Lagrange-Euler trace model");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  CLI::Option* joints =
      sub->add_option("--joints,-q", args->joints, "joint positions q1,...,qn (rad, or deg with --deg)");
  addDeprecatedAlias(sub, "--q", joints, args->joints);
  sub->add_option("--qd", args->qd, "joint velocities (rad/s, or deg/s); default 0");
  sub->add_option("--qdd", args->qdd, "joint accelerations (rad/s², or deg/s²); default 0");
  sub->add_option("--base", args->base, "base link of the chain; default: base_link, else the root");
  sub->add_option("--tip", args->tip,
                  "tip link of the chain (the payload is fixed to it); default: flange, else tool0 or the end of the "
                  "serial chain");
  sub->add_option("--payload", args->payload, "payload mass at the tip (kg)")->check(finiteNumber());
  sub->add_option("--payload-cog", args->payload_cog, "payload centre of mass in the tip frame (m)")
      ->capture_default_str();
  sub->add_flag("--deg", args->degrees, "joint values (and their rates) are in degrees");
  sub->add_flag("--json", args->json, "print JSON");
  return [args] { return runDynamics(*args); };
}

}  // namespace kuka_kdl::cli
