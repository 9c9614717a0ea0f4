// A downstream project: loads the installed KR 16 KS model and prints its flange at HOME.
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
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive(kc.chain).JntToCart(q, f);
  std::printf("kr16ks flange at HOME: %.3f %.3f %.3f\n", f.p.x(), f.p.y(), f.p.z());
  return 0;
}
