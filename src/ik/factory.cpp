#include <kuka_kdl/ik/factory.hpp>

#include "solver_registry_internal.hpp"

#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/ik/chainiksolverpos_paul.hpp>
#include <kuka_kdl/ik/chainiksolverpos_quadratic.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>

namespace kuka_kdl::ik {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KDL::JntArray filled(const KDL::JntArray& given, unsigned n, double fallback) {
  if (given.rows() == n) return given;
  KDL::JntArray a(n);
  for (unsigned i = 0; i < n; ++i) a(i) = fallback;
  return a;
}

// Holds the chain copy so that it is constructed before, and outlives, the solver that refers to it.
struct ChainHolder {
  explicit ChainHolder(const KDL::Chain& c) : chain(c) {}
  KDL::Chain chain;
};

template <class Solver>
class OwningAnalytic : private ChainHolder, public Solver {
 public:
  OwningAnalytic(const KDL::Chain& c, const IkLimits& l, const SolverOptions& o)
      : ChainHolder(c),
        Solver(chain, filled(l.lower, 6, -kInf), filled(l.upper, 6, kInf), filled(l.velocity, 6, 1.0), o) {}
};

template <class Solver>
IkSolverHandle makeAnalytic(IkSolverHandle h, const KDL::Chain& chain, const IkLimits& limits,
                            const SolverOptions& options) {
  auto s = std::make_unique<OwningAnalytic<Solver>>(chain, limits, options);
  if (!s->extraction().ok) {
    h.code = ChainIkSolverPos_Analytic::E_NOT_OPW_CHAIN;
    h.property = s->extraction().property;
    // A method that refuses an OPW-class arm (Paul and the quadratics need b = 0) says so.
    h.error = h.property == "solver"
                  ? "the chain is OPW-class, but the " + h.name + " method cannot serve it: " + s->extraction().message
                  : "chain is not OPW-class: " + h.property + ": " + s->extraction().message;
    return h;
  }
  h.solver = std::move(s);
  return h;
}

// KDL's numeric solvers iterate on a NaN or Inf target or seed and end with their own failure code (−5):
// the wrappers refuse those inputs first with the documented E_NON_FINITE_INPUT, once the sizes are
// right (a size mismatch stays KDL's E_SIZE_MISMATCH).
int checkNumericInputs(const KDL::Chain& chain, const KDL::JntArray& q_init, const KDL::Frame& p_in,
                       const KDL::JntArray& q_out) {
  const unsigned n = chain.getNrOfJoints();
  if (q_init.rows() != n || q_out.rows() != n) return KDL::SolverI::E_NOERROR;
  bool finite = q_init.data.allFinite();
  for (int i = 0; i < 3; ++i) finite = finite && std::isfinite(p_in.p(i));
  for (const double m : p_in.M.data) finite = finite && std::isfinite(m);
  return finite ? KDL::SolverI::E_NOERROR : ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT;
}

// The text of E_NON_FINITE_INPUT (the analytic solvers' table), else \p kdl's own.
const char* numericStrError(int e, const KDL::SolverI& kdl) {
  if (e == ChainIkSolverPos_Analytic::E_NON_FINITE_INPUT)
    for (const auto& c : ChainIkSolverPos_Analytic::kCodes)
      if (c.code == e) return c.text;
  return kdl.strError(e);
}

class OwningNrJl : private ChainHolder, public KDL::ChainIkSolverPos {
 public:
  OwningNrJl(const KDL::Chain& c, const IkLimits& l)
      : ChainHolder(c),
        fk_(chain),
        vel_(chain),
        nr_(chain, filled(l.lower, chain.getNrOfJoints(), -kInf), filled(l.upper, chain.getNrOfJoints(), kInf), fk_,
            vel_, 500, 1e-12) {}
  int CartToJnt(const KDL::JntArray& q_init, const KDL::Frame& p_in, KDL::JntArray& q_out) override {
    if (const int e = checkNumericInputs(chain, q_init, p_in, q_out)) return (error = e);
    return (error = nr_.CartToJnt(q_init, p_in, q_out));
  }
  void updateInternalDataStructures() override {
    fk_.updateInternalDataStructures();
    vel_.updateInternalDataStructures();
    nr_.updateInternalDataStructures();
  }
  const char* strError(const int e) const override { return numericStrError(e, nr_); }

 private:
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel_pinv vel_;
  KDL::ChainIkSolverPos_NR_JL nr_;
};

class OwningLma : private ChainHolder, public KDL::ChainIkSolverPos {
 public:
  explicit OwningLma(const KDL::Chain& c) : ChainHolder(c), lma_(chain, 1e-12, 500) {}
  int CartToJnt(const KDL::JntArray& q_init, const KDL::Frame& p_in, KDL::JntArray& q_out) override {
    if (const int e = checkNumericInputs(chain, q_init, p_in, q_out)) return (error = e);
    return (error = lma_.CartToJnt(q_init, p_in, q_out));
  }
  void updateInternalDataStructures() override { lma_.updateInternalDataStructures(); }
  const char* strError(const int e) const override { return numericStrError(e, lma_); }

 private:
  KDL::ChainIkSolverPos_LMA lma_;
};

}  // namespace

namespace detail {

const std::vector<std::string>& builtinSolverNames() {
  static const std::vector<std::string> names{"opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"};
  return names;
}

}  // namespace detail

std::vector<std::string> ikSolverNames() {
  std::vector<std::string> names = detail::builtinSolverNames();
  for (std::string& n : registeredSolverNames()) names.push_back(std::move(n));
  return names;
}

namespace {

// Why the chain or the limits cannot be served by any method (the same check for the built-ins and the
// registered solvers); false if they can.
bool refuseChain(IkSolverHandle& h, const KDL::Chain& chain, const IkLimits& limits) {
  const unsigned n = chain.getNrOfJoints();
  if (n == 0) {
    h.code = KDL::SolverI::E_SIZE_MISMATCH;
    h.error = "the chain has no movable joint: there is nothing to solve for";
    return true;
  }
  for (const KDL::JntArray* a : {&limits.lower, &limits.upper, &limits.velocity})
    if (a->rows() != 0 && a->rows() != n) {
      h.code = KDL::SolverI::E_SIZE_MISMATCH;
      h.error = "limits have " + std::to_string(a->rows()) + " values for a chain of " + std::to_string(n) + " joints";
      return true;
    }
  return false;
}

IkSolverHandle makeBuiltin(IkSolverHandle h, const KDL::Chain& chain, const IkLimits& limits,
                           const SolverOptions& options) {
  const std::string& name = h.name;
  if (name == "opw") return makeAnalytic<ChainIkSolverPos_OPW>(std::move(h), chain, limits, options);
  if (name == "paul") return makeAnalytic<ChainIkSolverPos_Paul>(std::move(h), chain, limits, options);
  if (name == "quadratic") return makeAnalytic<ChainIkSolverPos_Quadratic>(std::move(h), chain, limits, options);
  if (name == "kdl-nr-jl") {
    h.solver = std::make_unique<OwningNrJl>(chain, limits);
  } else if (chain.getNrOfJoints() > 6) {  // kdl-lma
    h.code = KDL::SolverI::E_SIZE_MISMATCH;
    h.error = "KDL's LMA solver handles at most 6 joints";
  } else {
    h.solver = std::make_unique<OwningLma>(chain);
  }
  return h;
}

// A registered solver's factory, called without the registry's lock; its handle made consistent (the name
// makeIkSolver was given, no error with a solver, a code < 0 and a message without one).
IkSolverHandle makeRegistered(const std::string& name, const SolverFactory& factory, const KDL::Chain& chain,
                              const IkLimits& limits, const SolverOptions& options) {
  IkSolverHandle h;
  try {
    h = factory(chain, limits, options);
  } catch (const std::exception& e) {
    h = IkSolverHandle{};
    h.error = std::string("the factory of solver '") + name + "' threw: " + e.what();
  } catch (...) {
    h = IkSolverHandle{};
    h.error = "the factory of solver '" + name + "' threw an exception that is not a std::exception";
  }
  h.name = name;
  if (h.solver) {
    h.error.clear();
    h.code = 0;
    h.property.clear();
    return h;
  }
  if (h.code == 0) h.code = KDL::SolverI::E_UNDEFINED;
  if (h.error.empty()) h.error = "the factory of solver '" + name + "' made no solver and did not say why";
  return h;
}

}  // namespace

IkSolverHandle makeIkSolver(const std::string& name, const KDL::Chain& chain, const IkLimits& limits,
                            const SolverOptions& options) {
  IkSolverHandle h;
  h.name = name;
  const auto& builtins = detail::builtinSolverNames();
  const bool builtin = std::find(builtins.begin(), builtins.end(), name) != builtins.end();
  const std::shared_ptr<const SolverFactory> factory = builtin ? nullptr : detail::findRegisteredSolver(name);
  if (!builtin && !factory) {
    std::string known;
    for (const auto& k : ikSolverNames()) known += (known.empty() ? "" : ", ") + k;
    h.error = "unknown IK solver '" + name + "' (known: " + known + ")";
    return h;
  }
  if (refuseChain(h, chain, limits)) return h;
  if (builtin) return makeBuiltin(std::move(h), chain, limits, options);
  return makeRegistered(name, *factory, chain, limits, options);
}

IkSolverHandle makeIkSolver(const std::string& name, const KinematicChain& chain, const SolverOptions& options) {
  return makeIkSolver(name, chain.chain, IkLimits{chain.lowerLimits(), chain.upperLimits(), chain.velocityLimits()},
                      options);
}

}  // namespace kuka_kdl::ik
