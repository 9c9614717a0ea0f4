// Plugins that the loader must refuse, one per KUKA_KDL_TEST_PLUGIN_<kind> (tests/CMakeLists.txt), each
// with a solver that would work: the refusal is the loader's, not the solver's.
#include <kuka_kdl/ik/solver_plugin.hpp>

#include <stdexcept>

namespace {

kuka_kdl::ik::IkSolverHandle viaBuiltin(const KDL::Chain& chain, const kuka_kdl::ik::IkLimits& limits,
                                        const kuka_kdl::ik::SolverOptions& options) {
  return kuka_kdl::ik::makeIkSolver("kdl-nr-jl", chain, limits, options);
}

}  // namespace

KUKA_KDL_SOLVER_PLUGIN(registrar) {
#if defined(KUKA_KDL_TEST_PLUGIN_duplicate)  // the name of lma_plugin.cpp's solver
  registrar.add("plugin-lma", viaBuiltin);
#elif defined(KUKA_KDL_TEST_PLUGIN_builtin)  // a built-in's name
  registrar.add("opw", viaBuiltin);
#elif defined(KUKA_KDL_TEST_PLUGIN_partial)  // a good name, then a taken one: neither may be registered
  registrar.add("plugin-partial-good", viaBuiltin);
  registrar.add("plugin-lma", viaBuiltin);
#elif defined(KUKA_KDL_TEST_PLUGIN_throws)
  registrar.add("plugin-throws", viaBuiltin);
  throw std::runtime_error("no licence for this solver");
#elif defined(KUKA_KDL_TEST_PLUGIN_empty)
  (void)registrar;
#else
#error "define one KUKA_KDL_TEST_PLUGIN_<kind>"
#endif
}
