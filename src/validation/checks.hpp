// Private to src/validation: the check groups that validate.cpp runs, one file each.
#pragma once

#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/model/urdf_parse.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>

namespace kuka_kdl::validation::detail {

std::string linkElement(const std::string& name);
std::string jointElement(const std::string& name);

// ---- xml_checks.cpp: on the text and on the model's one structure pass (model/urdf_parse.hpp) ----
/// xml.encoding (the first byte that is not UTF-8, with its line) and xml.comment_double_hyphen.
void checkText(const std::string& xml, Report& report);
/// xml.non_finite for each numeric attribute that is NaN or Inf, as the structure pass visits them
/// (\p report must outlive the visitor's use).
model::AttributeVisitor nonFiniteScanner(Report& report);
/// The finding code of a structure problem ("structure.cycle", ...), or nullptr for too_deep (the
/// loader's refusal, load.invalid_value, reports it).
const char* findingCode(model::StructureProblem::Kind kind) noexcept;
/// load.xml when the text is not well formed (with the line), else a finding for each structure problem.
void reportStructure(const model::UrdfStructure& structure, Report& report);
/// The offset of the first byte that is not part of a well-formed UTF-8 sequence, or npos.
std::size_t firstInvalidUtf8(const std::string& s);
/// The line of the link or joint that \p element ("joint 'a3' <axis>") names, or 0.
int lineOf(const model::UrdfStructure& structure, const std::string& element);

// ---- model_checks.cpp: on the loaded model ----
void checkLimits(const model::RobotModel& model, Report& report);
/// xml.encoding for each robot, link and joint name that is not UTF-8, with the bad bytes as \xHH.
void checkNames(const model::RobotModel& model, Report& report);
void checkInertias(const model::RobotModel& model, Report& report);
/// No link below the root has a mass: a kinematics-only model (dynamics checks are skipped).
bool kinematicsOnly(const model::RobotModel& model);
/// structure.chain or the reason there is none; the chain if it exists.
std::optional<model::KinematicChain> checkChain(const model::RobotModel& model, const Options& options, Report& report);

// ---- collision_checks.cpp: the collision geometry (collision area) ----
/// collision.mesh_unreadable, collision.bad_shape, collision.no_geometry, collision.self_at_zero, collision.model.
void checkCollisions(const model::RobotModel& model, Report& report);

// ---- chain_checks.cpp: sampled comparisons of independent computations on the chain ----
/// The sampled checks' progress (Options::progress): one count over all of them, fixed before the first
/// (the states of the fidelity and dynamics checks, the IK round trips); a check that does not run skips
/// its share (finish()), so that done reaches total. Each call tells the callback, on the calling thread;
/// an exception from it propagates.
class Progress {
 public:
  using Callback = std::function<void(std::size_t done, std::size_t total)>;
  Progress(const Callback& callback, std::size_t total) : callback_(callback), total_(total) {}
  /// \p n more items done.
  void advance(std::size_t n) {
    done_ = std::min(total_, done_ + n);
    if (callback_) callback_(done_, total_);
  }
  /// Done so far plus \p offset (at most the total), told without counting it: progress within a block.
  void within(std::size_t offset) const {
    if (callback_) callback_(std::min(total_, done_ + offset), total_);
  }
  /// The rest done: the last call, done == total.
  void finish() { advance(total_ - std::min(done_, total_)); }
  const Callback& callback() const noexcept { return callback_; }

 private:
  Callback callback_;  // a copy: the caller may pass a temporary
  std::size_t done_ = 0, total_ = 0;
};

/// The items the sampled checks count for \p options: the fidelity states (when \p fidelity), the IK
/// round trips and the dynamics states.
std::size_t sampledItems(const Options& options, bool fidelity);

/// KDL's chain FK against urdfdom's own pose algebra (urdf::Rotation quaternion products).
void checkFidelity(const urdf::ModelInterface& urdf, const model::KinematicChain& kc, const Options& options,
                   Report& report, Progress& progress);
/// OPW class and parameters (ik::extractOpwModel), and FK -> all-solutions IK round trips.
void checkAnalyticIk(const model::KinematicChain& kc, const Options& options, Report& report, Progress& progress);
/// KDL's recursive Newton-Euler against the Lagrange-Euler trace model.
void checkDynamics(const model::KinematicChain& kc, const Options& options, Report& report, Progress& progress);

}  // namespace kuka_kdl::validation::detail
