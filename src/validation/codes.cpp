#include <kuka_kdl/validation/codes.hpp>

namespace kuka_kdl::validation {

const std::vector<CodeInfo>& codeTable() {
  using S = Severity;
  static const std::vector<CodeInfo> table = {
      {"load.io", S::error, "the file cannot be read (exit 2)"},
      {"load.xml", S::error, "not well-formed XML (with the line), or no `<robot>` element"},
      {"load.urdf", S::error,
       "urdfdom rejects the model (missing attribute, link or joint; the message has urdfdom's words)"},
      {"load.unsupported_joint", S::error, "floating or planar joint: KDL has no such joint"},
      {"load.invalid_value", S::error, "zero-length axis, or a non-finite value the loader refuses"},
      {"xml.encoding", S::error, "bytes that are not UTF-8 (names, comments, values): not well-formed XML"},
      {"xml.non_finite", S::error, "NaN or Inf in a numeric attribute, anywhere (also visual and collision)"},
      {"xml.comment_double_hyphen", S::warning,
       "`--` inside a comment: strict parsers (libxml2, xacro) reject the file"},
      {"structure.duplicate_name", S::error, "two links or two joints with the same name"},
      {"structure.missing_link", S::error, "a joint's parent or child link does not exist (or is not named)"},
      {"structure.multiple_parents", S::error, "a link is the child of more than one joint"},
      {"structure.multiple_roots", S::error,
       "more than one link without a parent joint (a dangling link or a second tree)"},
      {"structure.cycle", S::error, "links on a cycle of joints, which no root leads to"},
      {"structure.no_such_link", S::error, "the requested chain end (`--base`, `--tip`) is not a link"},
      {"structure.no_chain", S::error, "no chain between the requested links"},
      {"structure.chain", S::info, "the chain's joint and segment count"},
      {"structure.checks_skipped", S::info, "the chain checks (fidelity, IK, dynamics) did not run, and why"},
      {"limits.order", S::error, "lower limit not below upper"},
      {"limits.velocity", S::error, "velocity limit not positive"},
      {"limits.effort", S::error, "effort limit negative"},
      {"limits.none", S::info, "a continuous joint without `<limit>`"},
      {"inertia.mass_negative", S::error, "negative mass"},
      {"inertia.massless_moving_link", S::error,
       "a link moved by a joint has no mass while others have (a model with none is kinematics-only)"},
      {"inertia.kinematics_only", S::warning,
       "no moving link has inertial data: a kinematics-only model, valid; the dynamics checks were skipped"},
      {"inertia.not_positive_definite", S::error, "the inertia tensor is not symmetric positive definite"},
      {"inertia.triangle", S::error, "principal moments violate I1 + I2 ≥ I3"},
      {"inertia.pseudo_inertia", S::error,
       "the 4×4 pseudo-inertia is not positive definite: no rigid body has these parameters"},
      {"inertia.com_outside_collision", S::warning,
       "the centre of mass lies outside every collision box, cylinder and sphere of the link"},
      {"inertia.com_mesh_skipped", S::info,
       "the link's collision geometry is a mesh: the centre-of-mass check is skipped"},
      {"inertia.root_ignored", S::warning, "the root link has an `<inertial>`, which KDL ignores"},
      {"collision.mesh_unreadable", S::error, "a collision mesh cannot be found or read (STL and COLLADA are read)"},
      {"collision.bad_shape", S::error, "a collision shape no body can have (a zero or negative size, a NaN)"},
      {"collision.no_geometry", S::warning, "a moving link has visuals but no collision geometry"},
      {"collision.self_at_zero", S::warning,
       "two links that are not adjacent are in collision at the zero configuration (the pair and the depth)"},
      {"collision.model", S::info,
       "the collision model's links and shapes, and the least distance of non-adjacent links at the zero "
       "configuration"},
      {"inertia.massless_leaf", S::info, "a massless frame (e.g. `tool0`)"},
      {"fidelity.fk", S::info, "KDL chain FK equals the URDF's own pose composition (largest error)"},
      {"fidelity.fk_mismatch", S::error, "KDL chain FK differs from the URDF's pose composition"},
      {"ik.opw", S::info, "the chain is OPW-class: the measured parameters and the FK residual of the analytic model"},
      {"ik.not_opw", S::info, "the chain is not OPW-class: the property that fails (no analytic IK)"},
      {"ik.round_trip", S::info, "IK round trips: every generating configuration found, largest residual"},
      {"ik.round_trip_failed", S::error,
       "an IK round trip did not find its generating configuration, or missed the target"},
      {"dynamics.rne_vs_lagrange", S::info,
       "KDL's RNE and the Lagrange–Euler model agree (largest relative difference)"},
      {"dynamics.mismatch", S::error, "KDL's RNE and the Lagrange–Euler model disagree"},
  };
  return table;
}

const CodeInfo* findCode(const std::string& code) noexcept {
  for (const CodeInfo& c : codeTable())
    if (code == c.code) return &c;
  return nullptr;
}

}  // namespace kuka_kdl::validation
