/// \file
/// \brief A payload on the tip of a chain, as KDL's dynamics solvers see it: the one home of
///        "chain + payload" for RNE and ChainDynParam (the Lagrange–Euler model takes it by setPayload),
///        and of the test that a payload is a physical rigid body.
#pragma once

#include <kuka_kdl/core/result.hpp>

#include <kdl/chain.hpp>
#include <kdl/rigidbodyinertia.hpp>

namespace kuka_kdl::dynamics {

/// \brief Whether \p payload is a physical rigid body: mass finite and >= 0, centre of mass finite and, for
///        a mass > 0, a rotational inertia about the centre of mass that is symmetric positive
///        semi-definite with principal moments satisfying the triangle inequality I1 + I2 >= I3 (the tests of
///        model::checkInertia, a point mass with zero moments allowed), to a relative 1e-12 of the tensor
///        KDL keeps about the tip origin. Otherwise invalid_input, where "payload", with a message that gives
///        the principal moments.
core::Result checkPayload(const KDL::RigidBodyInertia& payload);

/// \brief \p chain with \p payload (in the tip frame) fixed to its tip as one more fixed segment named
///        "payload"; \p chain unchanged when the payload's mass is 0. The joints and their order stay the
///        same, so joint arrays of \p chain fit the result; a wrench array needs one more entry.
/// \throws std::invalid_argument with checkPayload's message for a payload that is not physical (check
///        input with checkPayload first).
KDL::Chain withPayload(const KDL::Chain& chain, const KDL::RigidBodyInertia& payload);

}  // namespace kuka_kdl::dynamics
