// Shared helpers of the kuka-kdl command-line tool. Only the tool prints; the library never does.
#pragma once

#include "safe_io.hpp"

#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/model/unit_check.hpp>
#include <kuka_kdl/task/report_header.hpp>

#include <CLI/CLI.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace kuka_kdl::cli {

/// Exit codes of every subcommand.
enum Exit : int { kOk = 0, kFindings = 1, kUsage = 2 };

/// A usage or I/O problem: the tool prints the message and exits with kUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A MODEL argument: an existing file, "-" (stdin), or a built-in name ("kr16ks", "kr6") looked up
/// in $KUKA_KDL_URDF_DIR, then in the urdf/ folder of the tool's data (data_dirs.hpp).
/// \throws UsageError for no such file, and for a directory, device, FIFO or socket (each said).
std::string resolveModel(const std::string& arg);

/// A model and one of its chains, loaded for a subcommand.
struct LoadedChain {
  std::string path;  ///< the resolved MODEL argument
  std::unique_ptr<RobotModel> model;
  KinematicChain chain;
};

/// Resolves \p model_arg (see resolveModel), loads it and takes the chain \p base -> \p tip; an empty end
/// is RobotModel::defaultChainEnds' (base_link or the root; tool0 or the end of the serial chain).
/// \throws UsageError with the loader's message (file and element) on any model error.
LoadedChain loadChain(const std::string& model_arg, const std::string& base, const std::string& tip);

/// As loadChain, for a chain that carries a tool or a payload (weld, trajectory, dynamics): an empty tip is
/// "flange" when the model has that link (RobotModel::toolChainEnds), else as loadChain's.
LoadedChain loadToolChain(const std::string& model_arg, const std::string& base, const std::string& tip);

/// Before a collision check of the model at \p path (resolved): a number that is not finite anywhere in it
/// (urdfdom leaves out a <collision> whose origin has one) or a collision mesh that cannot be read is a usage
/// error naming the element, as the validator's xml.non_finite and collision.* errors say it.
/// \throws UsageError.
void refuseBadCollisionInput(const std::string& path);

/// The robot's collision model of \p loaded (its meshes beside the URDF, in \p package_paths, then in
/// $ROS_PACKAGE_PATH), after refuseBadCollisionInput; with \p acm_file (--acm) its SRDF pairs disabled in \p acm.
/// \throws UsageError naming the file and element.
std::shared_ptr<collision::CollisionModel> loadCollisionModel(const LoadedChain& loaded,
                                                              const std::vector<std::string>& package_paths,
                                                              const std::string& acm_file,
                                                              collision::AllowedCollisionMatrix& acm);

/// The fields every chain subcommand's JSON starts with (model, robot, base, tip), for the library's
/// reports (task::weldJson, report::fkJson, ...).
task::ReportHeader reportHeader(const LoadedChain& loaded);

/// One number of an argument: finite and within the range of a double (subnormal numbers are
/// numbers). \p what names the argument in messages. \throws UsageError.
double parseNumber(const std::string& text, const std::string& what);

/// "0.1,-2,3" -> numbers, each by parseNumber. \throws UsageError.
std::vector<double> parseNumberList(const std::string& text, const std::string& what);

/// The CLI11 check of every floating-point option: parseNumber's rules, its message.
CLI::Validator finiteNumber();

/// \p n joint values from "q1,...,qn" (each by parseNumber), in rad, or in degrees converted to rad
/// (v·π/180) when \p degrees; "" is n zeros. \throws UsageError "<what>: K values for n joints".
KDL::JntArray parseJointValues(const std::string& text, const std::string& what, unsigned n, bool degrees);

/// The unit hints (model::UnitCheck) of joint values \p q given as \p what ("--joints", "--seed") on stderr,
/// one line each: "<who>: warning: --joints: joint 'a2' = ... degrees given as radians? (--deg takes
/// degrees)". \p degrees: the values were given with --deg. The exit code is not changed.
void warnJointUnits(const std::string& who, const std::string& what, const model::UnitCheck& check,
                    const KDL::JntArray& q, bool degrees);
/// The unit hint of a target given as \p what ("--frame") on stderr, if it has one.
void warnTargetUnits(const std::string& who, const std::string& what, const model::UnitCheck& check,
                     const KDL::Frame& target);

/// Registers \p old_name ("--q") as a deprecated spelling of \p current (an option of \p sub storing
/// into \p target): accepted, hidden from --help, not together with \p current; when given,
/// printDeprecationNotes says so on stderr.
void addDeprecatedAlias(CLI::App* sub, const std::string& old_name, CLI::Option* current, std::string& target);
/// One line on stderr for each deprecated spelling given ("kuka-kdl dynamics: note: --q is deprecated,
/// use --joints"); called by main after parsing. False (the message printed: a usage error) when a
/// deprecated spelling and its option were both given.
bool printDeprecationNotes();

/// \p s with the ASCII letters in lower case (file extensions, option values; no locale).
std::string asciiLower(std::string s);

/// Formats with a fixed precision, printing -0 as 0; beyond 1e15 in magnitude (and for NaN, Inf) with
/// 6 significant digits ("1e+300"), never a 300-digit number: core::fixedNoNegativeZero, the one home.
inline std::string fixed(double v, int decimals) {
  return core::fixedNoNegativeZero(v, decimals);
}

}  // namespace kuka_kdl::cli
