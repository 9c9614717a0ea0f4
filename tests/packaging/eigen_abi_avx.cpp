// Compiled by the CTests packaging.eigen_abi_*: a consumer translation unit that includes a public header
// holding fixed-size Eigen members. With -mavx2 alone it must not compile (core/eigen_abi.hpp); with
// -mavx2 -DEIGEN_MAX_STATIC_ALIGN_BYTES=16 it must.
#include <kuka_kdl/ik/opw_model.hpp>

int main() {
  return sizeof(kuka_kdl::ik::OpwModel) > 0 ? 0 : 1;
}
