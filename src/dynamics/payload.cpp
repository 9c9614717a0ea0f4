#include <kuka_kdl/dynamics/payload.hpp>

namespace kuka_kdl::dynamics {

KDL::Chain withPayload(const KDL::Chain& chain, const KDL::RigidBodyInertia& payload) {
  KDL::Chain out = chain;
  if (payload.getMass() > 0)
    out.addSegment(KDL::Segment("payload", KDL::Joint(KDL::Joint::None), KDL::Frame::Identity(), payload));
  return out;
}

}  // namespace kuka_kdl::dynamics
