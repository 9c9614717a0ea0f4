// kuka-kdl ik: inverse kinematics by any of the library's solvers; exit 0 solved, 1 no solution.
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace kuka_kdl::cli {

namespace {

struct IkArgs {
  std::string model;
  std::string pose, frame, xyz_rpy;
  std::string base, tip;  // empty: the defaults of loadChain
  std::string solver = "opw";
  std::string seed;
  std::string metric = "l2";
  int status = -1, turn = -1;
  bool all = false;
  bool degrees = false;
  bool json = false;
};

KDL::Frame parseTarget(const IkArgs& a) {
  const int given = !a.pose.empty() + !a.frame.empty() + !a.xyz_rpy.empty();
  if (given != 1) throw UsageError("give exactly one of --pose, --frame, --xyz-rpy");
  if (!a.pose.empty()) {
    const auto v = parseNumberList(a.pose, "--pose");
    if (v.size() != 6)
      throw UsageError("--pose: expected X,Y,Z,A,B,C (mm, deg), got " + std::to_string(v.size()) + " values");
    return conventions::fromKukaXyzAbc({v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  if (!a.xyz_rpy.empty()) {
    const auto v = parseNumberList(a.xyz_rpy, "--xyz-rpy");
    if (v.size() != 6)
      throw UsageError("--xyz-rpy: expected x,y,z,roll,pitch,yaw (m, rad), got " + std::to_string(v.size()) +
                       " values");
    return KDL::Frame(KDL::Rotation::RPY(v[3], v[4], v[5]), KDL::Vector(v[0], v[1], v[2]));
  }
  const auto v = parseNumberList(a.frame, "--frame");
  if (v.size() != 16) throw UsageError("--frame: expected 16 row-major numbers, got " + std::to_string(v.size()));
  if (std::abs(v[12]) + std::abs(v[13]) + std::abs(v[14]) + std::abs(v[15] - 1) > 1e-9)
    throw UsageError("--frame: the last row must be 0,0,0,1");
  KDL::Rotation r(v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10]);
  // The solvers' own rule (ik::checkRotation: orthonormal within 1e-6, det +1), said here with the
  // argument's name.
  const ik::RotationCheck check = ik::checkRotation(r);
  if (!(check.orthonormality_error <= ik::Tolerances().target))
    throw UsageError("--frame: the rotation part is not orthonormal (largest error of RᵀR − I is " +
                     core::general(check.orthonormality_error, 3) + ", tolerance 1e-6)");
  if (!(check.det > 0))
    throw UsageError("--frame: the rotation part has determinant " + fixed(check.det, 3) +
                     ": a mirror frame, not a proper rotation (no arm reaches it)");
  return KDL::Frame(r, KDL::Vector(v[3], v[7], v[11]));
}

ik::DistanceMetric parseMetric(const std::string& m) {
  if (m == "l2") return ik::DistanceMetric::l2;
  if (m == "max-abs") return ik::DistanceMetric::max_abs;
  if (m == "time") return ik::DistanceMetric::time;
  throw UsageError("--metric: '" + m + "' is not one of l2, max-abs, time");
}

// The chain is not one the solver can serve (not OPW-class, no joints): exit 1 with the code and the
// reason, as JSON too, so that a script can tell it from a usage error.
int refused(const IkArgs& a, const LoadedChain& loaded, const KDL::Frame& target, const IkSolverHandle& handle) {
  if (a.json) {
    nlohmann::ordered_json j = jsonHeader(loaded);
    j["solver"] = a.solver;
    j["joint_names"] = loaded.chain.jointNames();
    j["target"] = frameToJson(target);
    j["error_code"] = handle.code;
    j["message"] = handle.error;
    if (!handle.property.empty()) j["property"] = handle.property;
    j["solutions"] = nlohmann::ordered_json::array();
    std::cout << jsonText(j);
  } else {
    std::cout << "solver " << a.solver << ": " << handle.error << " (code " << handle.code << ")\n";
  }
  return kFindings;
}

// The solver asked for, and the closed form that gives Status and Turn (the solver itself when it is
// analytic, else an "opw" classifier); checks the options that need one.
struct IkSolvers {
  IkSolverHandle handle, classifier;
  ChainIkSolverPos_Analytic* opw = nullptr;
};

void makeSolvers(const IkArgs& a, const KinematicChain& kc, IkSolvers& s) {
  ik::SolverOptions options;
  options.metric = parseMetric(a.metric);
  s.handle = makeIkSolver(a.solver, kc, options);
  if (!s.handle && s.handle.code == 0) throw UsageError("--solver " + a.solver + ": " + s.handle.error);
  if (!s.handle) return;  // a chain the solver cannot serve: the caller reports it as a finding
  // Status and Turn need the closed form; for numeric solvers it classifies their result.
  if (!s.handle.analytic()) s.classifier = makeIkSolver("opw", kc);
  s.opw = s.handle.analytic() ? s.handle.analytic() : s.classifier.analytic();
  if ((a.all || a.status >= 0 || a.turn >= 0) && !s.handle.analytic())
    throw UsageError("--all, --status and --turn need an analytic solver (opw, paul, quadratic)");
  if ((a.status >= 0) != (a.turn >= 0)) throw UsageError("--status and --turn go together");
  if (a.status > 7 || a.turn > 63) throw UsageError("--status takes 0..7 and --turn 0..63 (KUKA S and T bits)");
}

KDL::JntArray parseSeed(const IkArgs& a, unsigned n) {
  return parseJointValues(a.seed, "--seed", n, a.degrees);
}

// The solutions found, as JSON objects (q, status, turn, in_limits, branch with --all), and the code.
struct IkOutcome {
  nlohmann::ordered_json solutions = nlohmann::ordered_json::array();
  int code = 0;
  void add(const double* q, unsigned n, bool in_limits, int status, int turn, int branch) {
    nlohmann::ordered_json s;
    s["q"] = std::vector<double>(q, q + n);
    s["status"] = status;
    s["turn"] = turn;
    s["in_limits"] = in_limits;
    if (branch >= 0) s["branch"] = branch;
    solutions.push_back(s);
  }
};

// The KUKA Status of \p q: the branch of the closed form that this q is (mod 2π); -1 without one.
int classify(ChainIkSolverPos_Analytic* opw, const KDL::Frame& target, const KDL::JntArray& q) {
  int status = -1;
  if (!opw) return status;
  ik::IkSolutionSet set;
  opw->CartToJntAll(target, set, &q);
  for (const auto& s : set.solutions) {
    bool same = s.valid;
    for (unsigned i = 0; i < q.rows() && same; ++i) same = std::abs(std::remainder(s.q[i] - q(i), core::kTwoPi)) < 1e-6;
    if (same) status = s.status;
  }
  return status;
}

IkOutcome solve(const IkArgs& a, const KinematicChain& kc, const IkSolvers& s, const KDL::Frame& target,
                const KDL::JntArray& seed) {
  const unsigned n = kc.dof();
  IkOutcome out;
  if (a.all) {
    ik::IkSolutionSet set;
    out.code = s.opw->CartToJntAll(target, set, a.seed.empty() ? nullptr : &seed);
    for (const auto& sol : set.solutions)
      if (sol.valid) out.add(sol.q.data(), n, sol.in_limits, sol.status, sol.turn, sol.branch);
    return out;
  }
  KDL::JntArray q(n);
  out.code = a.status >= 0 ? s.opw->CartToJntStatusTurn(target, static_cast<std::uint8_t>(a.status),
                                                        static_cast<std::uint8_t>(a.turn), q)
                           : s.handle.solver->CartToJnt(seed, target, q);
  if (out.code < 0) return out;
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  bool in_limits = true;
  for (unsigned i = 0; i < n && in_limits; ++i) in_limits = !(q(i) < lo(i) || q(i) > hi(i));
  out.add(q.data.data(), n, in_limits, classify(s.opw, target, q), n == 6 ? conventions::kukaTurn(q.data.data()) : -1, -1);
  return out;
}

void printOutcome(const IkArgs& a, const LoadedChain& loaded, const KDL::Frame& target, const IkOutcome& out,
                  bool solved, const std::string& message) {
  const KinematicChain& kc = loaded.chain;
  if (a.json) {
    nlohmann::ordered_json j = jsonHeader(loaded);
    j["solver"] = a.solver;
    j["joint_names"] = kc.jointNames();
    j["target"] = frameToJson(target);
    j["error_code"] = out.code;
    j["message"] = message;
    j["solutions"] = solved ? out.solutions : nlohmann::ordered_json::array();
    std::cout << jsonText(j);
    return;
  }
  std::cout << "solver " << a.solver << ": " << message << " (code " << out.code << ")\n";
  if (!solved) return;
  for (const auto& s : out.solutions) {
    std::cout << (s.contains("branch") ? "branch " + std::to_string(s["branch"].get<int>()) + "  " : std::string());
    for (unsigned i = 0; i < kc.dof(); ++i)
      std::cout << kc.joints[i].name << "=" << fixed(s["q"][i].get<double>() * 180 / core::kPi, 4) << " ";
    std::cout << "deg  S=" << s["status"].get<int>() << " T=" << s["turn"].get<int>()
              << (s["in_limits"].get<bool>() ? "" : "  OUTSIDE LIMITS") << "\n";
  }
}

int runIk(const IkArgs& a) {
  const LoadedChain loaded = loadChain(a.model, a.base, a.tip);
  const KDL::Frame target = parseTarget(a);
  IkSolvers solvers;
  makeSolvers(a, loaded.chain, solvers);
  if (!solvers.handle) return refused(a, loaded, target, solvers.handle);
  const KDL::JntArray seed = parseSeed(a, loaded.chain.dof());
  const IkOutcome out = solve(a, loaded.chain, solvers, target, seed);
  const bool solved = out.code >= 0 && !out.solutions.empty();
  printOutcome(a, loaded, target, out, solved, solvers.handle.solver->strError(out.code));
  return solved ? kOk : kFindings;
}

}  // namespace

Action addIkCommand(CLI::App& app) {
  auto args = std::make_shared<IkArgs>();
  CLI::App* sub = app.add_subcommand("ik", "Inverse kinematics: joint values for a tip frame");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  sub->add_option("--pose", args->pose, "target as KUKA X,Y,Z,A,B,C (mm, deg)");
  sub->add_option("--frame", args->frame, "target as 16 row-major numbers of the 4x4 frame (m)");
  sub->add_option("--xyz-rpy", args->xyz_rpy, "target as x,y,z (m), roll,pitch,yaw (rad)");
  sub->add_option("--base", args->base, "base link of the chain (default: base_link, else the root link)");
  sub->add_option("--tip", args->tip, "tip link of the chain (default: tool0, else the end of the serial chain)");
  sub->add_option("--solver", args->solver, "opw, paul, quadratic, kdl-nr-jl, kdl-lma")->capture_default_str();
  sub->add_option("--seed", args->seed, "seed joint values (rad, or deg with --deg); default all 0");
  sub->add_option("--metric", args->metric, "nearest-to-seed metric of opw: l2, max-abs, time")->capture_default_str();
  sub->add_option("--status", args->status, "KUKA Status S: pick the branch as the controller does (with --turn)")
      ->check(CLI::Range(0, 7));
  sub->add_option("--turn", args->turn, "KUKA Turn T (with --status)")->check(CLI::Range(0, 63));
  sub->add_flag("--all", args->all, "every branch of the closed form");
  sub->add_flag("--deg", args->degrees, "--seed is in degrees");
  sub->add_flag("--json", args->json, "print JSON");
  return [args] { return runIk(*args); };
}

}  // namespace kuka_kdl::cli
