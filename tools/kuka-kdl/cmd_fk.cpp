// kuka-kdl fk: forward kinematics of a chain of a URDF model.
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <iomanip>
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
  const std::string& path = loaded.path;
  const RobotModel* model = loaded.model.get();
  const KinematicChain& kc = loaded.chain;
  // '' is the empty list: a chain of fixed joints only has its one fixed frame.
  const std::vector<double> values = a.joints.empty() ? std::vector<double>{} : parseNumberList(a.joints, "--joints");
  if (values.size() != kc.dof())
    throw UsageError("--joints: " + std::to_string(values.size()) + " values given, the chain '" + kc.base + "' -> '" +
                     kc.tip + "' has " + std::to_string(kc.dof()) + " joints");
  KDL::JntArray q(kc.dof());
  for (unsigned int i = 0; i < kc.dof(); ++i) q(i) = a.degrees ? values[i] * core::kPi / 180.0 : values[i];

  warnJointUnits("kuka-kdl fk", "--joints", model::UnitCheck(kc), q, a.degrees);
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  KDL::Frame f;
  if (fk.JntToCart(q, f) < 0) throw UsageError("forward kinematics failed");

  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  std::vector<std::string> outside;
  for (unsigned int i = 0; i < kc.dof(); ++i)
    if (q(i) < lo(i) || q(i) > hi(i)) outside.push_back(kc.joints[i].name);

  double qx, qy, qz, qw, roll, pitch, yaw;
  f.M.GetQuaternion(qx, qy, qz, qw);
  f.M.GetRPY(roll, pitch, yaw);
  const conventions::KukaXyzAbc k = conventions::toKukaXyzAbc(f);

  if (a.json) {
    nlohmann::ordered_json j = jsonHeader(loaded);
    j["joint_names"] = kc.jointNames();
    j["q"] = std::vector<double>(q.data.data(), q.data.data() + q.rows());
    j["in_limits"] = outside.empty();
    j["joints_outside_limits"] = outside;
    j["frame"] = frameToJson(f);
    j["position"] = {f.p.x(), f.p.y(), f.p.z()};
    j["quaternion"] = {{"x", qx}, {"y", qy}, {"z", qz}, {"w", qw}};
    j["rpy"] = {roll, pitch, yaw};
    j["kuka_xyzabc"] = {{"x", k.x}, {"y", k.y}, {"z", k.z}, {"a", k.a}, {"b", k.b}, {"c", k.c}};
    std::cout << jsonText(j);
  } else {
    std::cout << "model      " << path << " (robot '" << model->name() << "')\n";
    std::cout << "chain      " << kc.base << " -> " << kc.tip << ", " << kc.dof() << " joints\n";
    std::cout << "q [deg]   ";
    for (unsigned int i = 0; i < kc.dof(); ++i)
      std::cout << " " << kc.joints[i].name << "=" << fixed(q(i) * 180 / core::kPi, 4);
    std::cout << "\nframe (" << kc.tip << " in " << kc.base << ")\n";
    for (int r = 0; r < 4; ++r) {
      std::cout << "  ";
      for (int c = 0; c < 4; ++c) {
        const double v = r < 3 ? (c < 3 ? f.M(r, c) : f.p(r)) : (c == 3 ? 1.0 : 0.0);
        std::cout << " " << std::setw(10) << fixed(v, 6);
      }
      std::cout << "\n";
    }
    std::cout << "position   [m]        " << fixed(f.p.x(), 6) << " " << fixed(f.p.y(), 6) << " " << fixed(f.p.z(), 6)
              << "\n";
    std::cout << "quaternion [x y z w]  " << fixed(qx, 6) << " " << fixed(qy, 6) << " " << fixed(qz, 6) << " "
              << fixed(qw, 6) << "\n";
    std::cout << "rpy        [rad]      " << fixed(roll, 6) << " " << fixed(pitch, 6) << " " << fixed(yaw, 6) << "\n";
    std::cout << "KUKA       X " << fixed(k.x, 3) << "  Y " << fixed(k.y, 3) << "  Z " << fixed(k.z, 3) << " mm   A "
              << fixed(k.a, 3) << "  B " << fixed(k.b, 3) << "  C " << fixed(k.c, 3) << " deg\n";
  }
  for (const auto& n : outside) std::cerr << "kuka-kdl fk: warning: joint '" << n << "' is outside its limits\n";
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
