// kuka-kdl collisions: one state of a model's collision model (in collision? how far apart?), and the
// allowed-collision matrix computed as MoveIt's Setup Assistant does and written as SRDF.
#include "cli_common.hpp"
#include "commands.hpp"
#include "safe_io.hpp"

#include <kuka_kdl/collision/collision_report.hpp>
#include <kuka_kdl/core/read_file.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <iostream>
#include <memory>

namespace kuka_kdl::cli {

namespace {

struct CollisionsArgs {
  std::string model;
  std::string joints;
  bool degrees = false;
  bool json = false;
  std::string acm;   // --acm FILE: the SRDF to use
  std::string srdf;  // --srdf OUT: compute the matrix and write it
  std::size_t samples = 10000;
  std::uint64_t seed = collision::AcmOptions{}.seed;
  unsigned threads = 0;
  std::vector<std::string> package_paths;
};

collision::CollisionModel loadCollisionModel(const CollisionsArgs& a, std::string& path) {
  path = resolveModel(a.model);
  const std::string text = readInput(path, core::kUrdfCap, "MODEL");
  if (path != "-") refuseBadCollisionInput(path);
  try {
    const RobotModel model = RobotModel::fromString(text, path);
    collision::MeshOptions meshes;
    meshes.urdf_path = path;
    meshes.package_paths = a.package_paths;
    return collision::CollisionModel::fromModel(model, meshes);
  } catch (const core::InputError& e) {
    throw UsageError(e.what());
  }
}

// The matrix the state is checked with, and how it was made.
collision::AllowedCollisionMatrix matrixOf(const CollisionsArgs& a, const collision::CollisionModel& cm,
                                           std::string& source) {
  if (!a.acm.empty()) {
    source = "SRDF " + a.acm;
    try {
      return collision::readSrdf(a.acm, cm);
    } catch (const collision::CollisionError& e) {
      throw UsageError(std::string("--acm: ") + e.what());
    }
  }
  if (a.srdf.empty()) {
    source = "adjacent links";
    return collision::adjacentPairs(cm);
  }
  collision::AcmOptions o;
  o.samples = a.samples;
  o.seed = a.seed;
  o.threads = a.threads;
  source = "computed from " + std::to_string(a.samples) + " states, seed " + std::to_string(a.seed);
  const collision::AllowedCollisionMatrix acm = collision::computeAcm(cm, o);
  writeFileAtomically(a.srdf, collision::toSrdf(acm, cm.robotName()));
  return acm;
}

int runCollisions(const CollisionsArgs& a) {
  std::string path;
  const collision::CollisionModel cm = loadCollisionModel(a, path);
  const unsigned n = static_cast<unsigned>(cm.jointNames().size());
  const KDL::JntArray q = a.joints.empty() ? cm.defaultState() : parseJointValues(a.joints, "--joints", n, a.degrees);
  std::string source;
  const collision::AllowedCollisionMatrix acm = matrixOf(a, cm, source);
  const collision::StateCheck check = cm.check(q, acm);
  const collision::StateReportInputs in{path, source, a.degrees};
  std::cout << (a.json ? collision::stateJson(cm, q, acm, check, in) : collision::stateText(cm, q, acm, check, in));
  if (!a.srdf.empty())
    std::cerr << "kuka-kdl collisions: wrote " << a.srdf << " (" << acm.size()
              << " pairs disabled: " << acm.count(collision::AcmReason::adjacent) << " Adjacent, "
              << acm.count(collision::AcmReason::default_state) << " Default, "
              << acm.count(collision::AcmReason::always) << " Always, " << acm.count(collision::AcmReason::never)
              << " Never)\n";
  return check.in_collision ? kFindings : kOk;
}

}  // namespace

Action addCollisionsCommand(CLI::App& app) {
  auto args = std::make_shared<CollisionsArgs>();
  CLI::App* sub =
      app.add_subcommand("collisions", "Collision check of one state (FCL), and the allowed-collision matrix as SRDF");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  sub->add_option("--joints,-q", args->joints,
                  "values of every moving joint of the model, in its tree order (rad, or deg with --deg); default: "
                  "each at 0 or its nearest limit");
  sub->add_flag("--deg", args->degrees, "joint values are in degrees");
  sub->add_flag("--json", args->json, "print JSON");
  auto* acm = sub->add_option("--acm", args->acm,
                              "SRDF whose <disable_collisions> pairs are not checked "
                              "(default: only adjacent links are not)");
  sub->add_option("--srdf", args->srdf,
                  "compute the allowed-collision matrix (adjacent, default-state, always and never colliding pairs "
                  "over --samples random states) and write it as SRDF; the state is checked with it")
      ->excludes(acm);
  sub->add_option("--samples", args->samples, "random states of the matrix (--srdf)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  sub->add_option("--seed", args->seed, "seed of the matrix's random states (--srdf)")->capture_default_str();
  sub->add_option("--threads", args->threads, "worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0u, 1024u));
  sub->add_option("--package-path", args->package_paths,
                  "a folder package://NAME/ meshes are looked for in (NAME/ inside it, or the folder itself when "
                  "named NAME); repeatable, searched before $ROS_PACKAGE_PATH");
  return [args] { return runCollisions(*args); };
}

}  // namespace kuka_kdl::cli
