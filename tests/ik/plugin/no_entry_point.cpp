// A shared library that is not a solver plugin: it defines no KUKA_KDL_SOLVER_PLUGIN.
extern "C" int kuka_kdl_test_not_a_plugin() {
  return 42;
}
