// A solver plugin: KDL's Levenberg-Marquardt solver under the name "plugin-lma".
#include <kuka_kdl/ik/solver_plugin.hpp>

#include <kdl/chainiksolverpos_lma.hpp>

#include <memory>

namespace {

// Owns its chain: KDL's solvers keep a reference to the chain they are given.
class OwningLma : public KDL::ChainIkSolverPos {
 public:
  explicit OwningLma(const KDL::Chain& c) : chain_(c), lma_(chain_, 1e-12, 500) {}
  int CartToJnt(const KDL::JntArray& q_init, const KDL::Frame& p_in, KDL::JntArray& q_out) override {
    return (error = lma_.CartToJnt(q_init, p_in, q_out));
  }
  void updateInternalDataStructures() override { lma_.updateInternalDataStructures(); }
  const char* strError(const int e) const override { return lma_.strError(e); }

 private:
  KDL::Chain chain_;
  KDL::ChainIkSolverPos_LMA lma_;
};

kuka_kdl::ik::IkSolverHandle makeLma(const KDL::Chain& chain, const kuka_kdl::ik::IkLimits&,
                                     const kuka_kdl::ik::SolverOptions&) {
  kuka_kdl::ik::IkSolverHandle h;
  if (chain.getNrOfJoints() > 6) {
    h.code = KDL::SolverI::E_SIZE_MISMATCH;
    h.error = "KDL's LMA solver handles at most 6 joints";
  } else {
    h.solver = std::make_unique<OwningLma>(chain);
  }
  return h;
}

}  // namespace

KUKA_KDL_SOLVER_PLUGIN(registrar) {
  registrar.add("plugin-lma", makeLma);
}
