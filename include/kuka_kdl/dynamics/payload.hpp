/// \file
/// \brief A payload on the tip of a chain, as KDL's dynamics solvers see it: the one home of
///        "chain + payload" for RNE and ChainDynParam (the Lagrange–Euler model takes it by setPayload).
#pragma once

#include <kdl/chain.hpp>
#include <kdl/rigidbodyinertia.hpp>

namespace kuka_kdl::dynamics {

/// \brief \p chain with \p payload (in the tip frame) fixed to its tip as one more fixed segment named
///        "payload"; \p chain unchanged when the payload's mass is 0. The joints and their order stay the
///        same, so joint arrays of \p chain fit the result; a wrench array needs one more entry.
KDL::Chain withPayload(const KDL::Chain& chain, const KDL::RigidBodyInertia& payload);

}  // namespace kuka_kdl::dynamics
