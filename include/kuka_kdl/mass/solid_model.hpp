/// \file
/// \brief The declared simplified solid model of a robot (urdf/solids/*.json): per link a target
///        mass and primitives, or a CAD mass-property report. Source of every <inertial> in urdf/.
#pragma once

#include <kuka_kdl/core/error.hpp>
#include <kuka_kdl/mass/solids.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kuka_kdl::mass {

/// \brief A solid-model file that cannot be used; the message names the file and the JSON path
///        ("kr6.json: links[2] 'link_2'.mass: expected a number"), where() the file and the entry
///        ("kr6.json: links[2] 'link_2'.mass", or just the file when the whole file is unusable).
class SolidModelError : public core::InputError {
 public:
  SolidModelError(const std::string& what, std::string where) : core::InputError(what, std::move(where)) {}
};

/// \brief One link of a solid model.
struct LinkSolids {
  std::string name;
  double mass = 0;                       ///< kg; the primitives are scaled to it (ignored when \c cad is given)
  std::string mass_note;                 ///< why this mass
  std::string material = "kuka_orange";  ///< robot-level <material> of its visuals ("" for none)
  std::vector<Solid> solids;             ///< drawn as visual and collision geometry
  std::optional<CadMassReport> cad;      ///< when present, the inertial comes from it
  std::string cad_note;

  /// The link's mass properties in its URDF link frame.
  MassProperties massProperties() const;
};

/// \brief A whole robot's solid model.
struct SolidModel {
  std::string source;  ///< file path
  std::string model;   ///< e.g. "kr16ks"
  std::string urdf;    ///< URDF file name it belongs to, relative to the solid model's folder's parent
  double total_mass = 0;
  std::string total_mass_source;
  std::vector<LinkSolids> links;

  /// \brief Reads \p path (core::readFile, at most core::kSolidsCap; a FIFO, a directory or a device is
  ///        refused) and parses it.
  /// \throws SolidModelError naming the file and the offending entry; when the file cannot be read, with
  ///         core::readFile's message ("solid model 'x.json': no such file") and where() = \p path.
  static SolidModel fromFile(const std::string& path);
  static SolidModel fromString(const std::string& json, const std::string& source = "<string>");

  double sumOfLinkMasses() const;
  const LinkSolids* findLink(const std::string& name) const noexcept;
};

}  // namespace kuka_kdl::mass
