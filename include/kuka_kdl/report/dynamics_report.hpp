/// \file
/// \brief Joint torques of one state of a chain by KDL's recursive Newton-Euler beside the Lagrange-Euler
///        trace model, with the mass matrix, Coriolis/centrifugal and gravity terms, and their text and
///        JSON as `kuka-kdl dynamics` prints them (kuka_kdl::report). Nothing here prints.
#pragma once

#include <kuka_kdl/core/result.hpp>
#include <kuka_kdl/model/robot_model.hpp>
#include <kuka_kdl/task/report_header.hpp>

#include <Eigen/Core>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/rigidbodyinertia.hpp>

#include <string>

namespace kuka_kdl::report {

/// \brief One state of the chain (rad, rad/s, rad/s²) and the payload fixed to its tip.
struct DynamicsInput {
  KDL::JntArray q, qd, qdd;
  KDL::RigidBodyInertia payload = KDL::RigidBodyInertia::Zero();
};

/// \brief The torques of both models (N·m) and the Lagrange-Euler terms.
struct DynamicsResult {
  /// ok; invalid_input (a state of another size than the chain's joints, where "q", or KDL's solvers
  /// failed on the chain: "KDL's dynamics solvers failed on this chain", where "chain"); no_solution (a
  /// term that is not finite, the inputs being too large: "joint '<name>': tau RNE is inf, not a finite
  /// torque (the inputs are too large)", where "joint '<name>'").
  core::Result result;
  double payload_kg = 0;
  KDL::JntArray tau_rne, kdl_coriolis, kdl_gravity;  ///< KDL: RNE and ChainDynParam (the payload a segment)
  Eigen::VectorXd tau_lagrange, coriolis, gravity;   ///< Lagrange-Euler
  Eigen::MatrixXd mass_matrix;                       ///< Lagrange-Euler
  double max_rel_diff = 0;                           ///< max |tau_lagrange - tau_rne| / max(1e-12, max |tau_rne|)
};

/// \brief Both models at \p input on \p chain (gravity core::uprightGravity()). Never throws for bad input.
DynamicsResult computeDynamics(const KinematicChain& chain, const DynamicsInput& input);

/// \brief The text of `kuka-kdl dynamics`: a table of tau RNE, tau L-E, coriolis and gravity per joint,
///        then the largest relative difference. Lines end in "\n".
std::string dynamicsText(const KinematicChain& chain, const DynamicsResult& result);

/// \brief The JSON of `kuka-kdl dynamics --json` (indent 2, a final "\n"): model, robot, base, tip,
///        joint_names, payload_kg, tau_rne, tau_lagrange, max_rel_diff, mass_matrix (by rows), coriolis,
///        gravity, kdl {coriolis, gravity}.
std::string dynamicsJson(const task::ReportHeader& header, const KinematicChain& chain, const DynamicsResult& result);

}  // namespace kuka_kdl::report
