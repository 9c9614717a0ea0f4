// A downstream project: loads the installed KR 16 KS model, prints its flange at HOME, and solves it
// back with the closed-form IK, as a drop-in KDL::ChainIkSolverPos.
#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const kuka_kdl::RobotModel model = kuka_kdl::RobotModel::fromFile(URDF_DIR "/kr16ks.urdf");
  const kuka_kdl::KinematicChain kc = model.chain("base_link", "flange");
  KDL::JntArray q(kc.dof());
  q(1) = -M_PI / 2;
  q(2) = M_PI / 2;
  q(4) = 0.5;
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive(kc.chain).JntToCart(q, f);
  std::printf("kr16ks flange: %.3f %.3f %.3f\n", f.p.x(), f.p.y(), f.p.z());

  // Parameters measured on the chain; limits from the URDF; nearest solution to the seed.
  kuka_kdl::ChainIkSolverPos_OPW ik(kc.chain, kc.lowerLimits(), kc.upperLimits());
  KDL::JntArray seed(kc.dof()), solution(kc.dof());
  seed(1) = -1.4;
  seed(2) = 1.4;
  const int code = ik.CartToJnt(seed, f, solution);
  std::printf("ik: %s, A2 %.6f A3 %.6f A5 %.6f\n", ik.strError(code), solution(1), solution(2), solution(4));
  return code < 0;
}
