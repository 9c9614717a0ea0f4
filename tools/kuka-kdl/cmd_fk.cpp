// kuka-kdl fk: forward kinematics of a chain of a URDF model.
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/report/fk_report.hpp>

#include <iostream>
#include <memory>

namespace kuka_kdl::cli {

namespace {

struct FkArgs {
  std::string model;
  std::string joints;
  bool degrees = false;
  std::string base, tip;  // empty: the defaults of loadChain
  bool json = false;
};

int runFk(const FkArgs& a) {
  const LoadedChain loaded = loadChain(a.model, a.base, a.tip);
  const KinematicChain& kc = loaded.chain;
  // '' is the empty list: a chain of fixed joints only has its one fixed frame.
  const std::vector<double> values = a.joints.empty() ? std::vector<double>{} : parseNumberList(a.joints, "--joints");
  if (values.size() != kc.dof())
    throw UsageError("--joints: " + std::to_string(values.size()) + " values given, the chain '" + kc.base + "' -> '" +
                     kc.tip + "' has " + std::to_string(kc.dof()) + " joints");
  KDL::JntArray q(kc.dof());
  for (unsigned int i = 0; i < kc.dof(); ++i) q(i) = a.degrees ? values[i] * core::kPi / 180.0 : values[i];

  warnJointUnits("kuka-kdl fk", "--joints", model::UnitCheck(kc), q, a.degrees);
  const report::FkResult fk = report::forwardKinematics(kc, q);
  if (!fk.result) throw UsageError(fk.result.message);
  const task::ReportHeader header = reportHeader(loaded);
  std::cout << (a.json ? report::fkJson(header, kc, fk) : report::fkText(header, kc, fk));
  for (const auto& n : fk.joints_outside_limits)
    std::cerr << "kuka-kdl fk: warning: joint '" << n << "' is outside its limits\n";
  return kOk;
}

}  // namespace

Action addFkCommand(CLI::App& app) {
  auto args = std::make_shared<FkArgs>();
  CLI::App* sub = app.add_subcommand("fk", "Forward kinematics: the tip frame for given joint values");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  sub->add_option("--joints,-q", args->joints, "joint values q1,...,qn (rad, or deg with --deg); '' for none")
      ->required();
  sub->add_flag("--deg", args->degrees, "joint values are in degrees");
  sub->add_option("--base", args->base, "base link of the chain (default: base_link, else the root link)");
  sub->add_option("--tip", args->tip, "tip link of the chain (default: tool0, else the end of the serial chain)");
  sub->add_flag("--json", args->json, "print JSON");
  return [args] { return runFk(*args); };
}

}  // namespace kuka_kdl::cli
