/// \file
/// \brief Private (src/ik only): the interface between ChainIkSolverPos_Analytic and a method's kernel.
///        The solver builds the kernel inside itself (detail::kKernelBytes) in its one constructor and
///        calls solve() once per target (the one virtual call of the hot path).
#pragma once

#include <stdexcept>

#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/ik/batch.hpp>
#include <kuka_kdl/ik/chainiksolverpos_analytic.hpp>
#include "opw_kernel.hpp"

#include <cstddef>

#include <new>
#include <string>

namespace kuka_kdl::ik::detail {

class Kernel {
 public:
  virtual ~Kernel() = default;
  /// Short name, as makeIkSolver knows it.
  virtual const char* name() const noexcept = 0;
  /// Derives what the kernel needs from the measured model \p m (called after each successful
  /// measurement). \return empty, or why this method cannot serve the chain.
  virtual std::string rebuild(const OpwModel& m) = 0;
  /// The eight branches for the chain tip frame \p tip, in the fixed order of IkSolutionSet; \p seed
  /// (6 values or nullptr) picks the free joints at singularities. \return the number of valid branches.
  virtual int solve(const Eigen::Isometry3d& tip, const double* seed, Branches& out,
                    const Tolerances& tol) const noexcept = 0;
  /// solve() for \p n targets (seed i at \p seeds + i·\p seed_stride, or none): out[i], counts[i]. The OPW
  /// kernel runs them on SIMD lanes at \p level (supported by this CPU); the others pose by pose.
  virtual void solveBatch(SimdLevel level, const KDL::Frame* tips, std::size_t n, const double* seeds,
                          std::size_t seed_stride, Branches* out, int* counts, const Tolerances& tol) const noexcept {
    (void)level;
    for (std::size_t i = 0; i < n; ++i)
      counts[i] = solve(core::toEigen(tips[i]), seeds ? seeds + i * seed_stride : nullptr, out[i], tol);
  }
  /// The model of the fused SIMD batch (src/ik/simd/opw_batch.hpp), or nullptr: only the OPW kernel has one.
  virtual const KernelModel* fusedModel() const noexcept { return nullptr; }
  /// Copy-constructs this kernel into \p storage (detail::kKernelBytes, aligned as the solver's).
  virtual Kernel* copyInto(void* storage) const = 0;
};

/// For the kernels: constructs a \p K from \p args in the solver's storage.
template <class K, class... Args>
Kernel* emplace(void* storage, Args&&... args) {
  static_assert(sizeof(K) <= kKernelBytes, "the kernel does not fit the solver's storage: raise kKernelBytes");
  static_assert(alignof(K) <= 16, "the kernel needs more alignment than the solver's storage");
  Kernel* k = ::new (storage) K(static_cast<Args&&>(args)...);
  // The solver finds its kernel at the start of the storage (std::launder in kernel()): a Kernel base at
  // another offset would be a layout no ABI in use here has, refused rather than read wrongly.
  if (static_cast<void*>(k) != storage) {
    k->~Kernel();
    throw std::logic_error("kuka_kdl: IK kernel base not at offset 0 of its storage");
  }
  return k;
}

/// Constructs the kernel of each method in \p storage (defined beside the kernel).
Kernel* constructOpwKernel(void* storage);
Kernel* constructPaulKernel(void* storage);
Kernel* constructQuadraticKernel(void* storage);

}  // namespace kuka_kdl::ik::detail
