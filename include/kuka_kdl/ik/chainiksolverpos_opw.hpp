/// \file
/// \brief The OPW closed form (Brandstötter, Angerer & Hofbaur 2014; derived for kuka_kdl from the
///        canonical model of opw_model.hpp) as a drop-in KDL::ChainIkSolverPos. Replaces KDL::ChainIkSolverPos_NR_JL.
#pragma once

#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>

namespace kuka_kdl::ik {

/// \brief Closed-form IK for ortho-parallel arms with a spherical wrist (see ChainIkSolverPos_Analytic
///        for the interface, the codes, the metrics, limits and thread safety).
///        Constructors: (chain, q_min, q_max, v_max = {}, options = {}) and (chain, options = {}).
class ChainIkSolverPos_OPW : public detail::AnalyticSolver<detail::Method::opw> {
 public:
  using AnalyticSolver::AnalyticSolver;
};

}  // namespace kuka_kdl::ik

// Top-level names (docs/architecture.md "Namespaces")
namespace kuka_kdl {
using ik::ChainIkSolverPos_OPW;
}  // namespace kuka_kdl
