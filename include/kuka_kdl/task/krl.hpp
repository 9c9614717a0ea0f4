/// \file
/// \brief KUKA Robot Language (KRL) export of a solved welding job — a module of a .src program and its
///        .dat data list, with every point as an E6POS (X, Y, Z, A, B, C, Status, Turn) in the workpiece
///        BASE with the torch TOOL, and as an E6AXIS — and a reader for the declarations of a .dat file,
///        so that an export can be checked against the job it came from.
#pragma once

#include <kuka_kdl/core/error.hpp>
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/task/weld_job.hpp>

#include <kdl/chain.hpp>

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace kuka_kdl::task {

/// \brief The two files of a KRL module.
struct KrlModule {
  std::string name;  ///< module name (file names are NAME.src and NAME.dat)
  std::string src;
  std::string dat;
};

/// \brief A KRL module name: letters, digits and '_', starting with a letter, at most 24 characters.
bool isValidKrlName(const std::string& name) noexcept;

/// \brief Why \p name is not a KRL module name, for a message after what names it ("--krl-name " +
///        krlNameProblem(name)): "'<name>': use letters, digits and '_', start with a letter, at most 24
///        characters"; empty when isValidKrlName(\p name). The one text of the CLI, Python and writeKrl.
std::string krlNameProblem(const std::string& name);

/// \brief Why a KRL module of a job on \p chain would be wrong, empty when it would not: KRL's axis values are
///        KUKA's, so the chain's joints must be KUKA axes (conventions::kukaAxisProblem), e.g. "KRL is written for
///        KUKA arms only (their joint values are the controller's axis angles): joint 'joint_1' turns about
///        (0, 0, 1) in the zero pose, KUKA's A1 about (0, 0, -1)". Other arms get jointProgramCsv / Json.
std::string krlProblem(const KDL::Chain& chain);

/// \brief Writes the KRL module \p name (letters, digits and '_', starting with a letter, at most 24
///        characters) for \p result: $BASE and $TOOL from \p cell, PTP HOME, the points with their
///        motion (PTP or LIN, with $VEL.CP at each LIN speed), PTP HOME.
/// \throws std::invalid_argument for a bad name or a result that is not solved (a point without q).
KrlModule writeKrl(const std::string& name, const WeldProgram& program, const WeldCell& cell, const WeldResult& result);

/// \brief One aggregate declaration of a .dat file, e.g. DECL E6POS XP1={X 1.0,Y 2.0,...}.
struct KrlDeclaration {
  std::string type;                      ///< upper case: E6POS, E6AXIS, FRAME, POS, AXIS, ...
  std::string name;                      ///< upper case
  std::map<std::string, double> values;  ///< component (upper case) -> value
  int line = 0;

  /// The component \p key, \throws std::out_of_range naming the declaration if it is missing.
  double at(const std::string& key) const;
  conventions::KukaXyzAbc pose() const;  ///< X, Y, Z, A, B, C
};

/// \brief A .dat file that cannot be read; the message names the source and the line.
class KrlError : public core::InputError {
 public:
  /// \p where: "SOURCE:LINE" of the declaration (may be empty).
  explicit KrlError(const std::string& what, std::string where = "") : core::InputError(what, std::move(where)) {}
};

/// \brief The aggregate declarations of a .dat file (DEFDAT ... ENDDAT), by upper-case name.
/// \throws KrlError naming \p source and the line for a malformed declaration.
std::map<std::string, KrlDeclaration> parseKrlDat(const std::string& text, const std::string& source);

}  // namespace kuka_kdl::task
