#include <kuka_kdl/ik/factory.hpp>

#include <kuka_kdl/ik/chainiksolverpos_opw.hpp>
#include <kuka_kdl/ik/chainiksolverpos_paul.hpp>
#include <kuka_kdl/ik/chainiksolverpos_quadratic.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <limits>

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

class OwningNrJl : private ChainHolder, public KDL::ChainIkSolverPos {
 public:
  OwningNrJl(const KDL::Chain& c, const IkLimits& l)
      : ChainHolder(c),
        fk_(chain),
        vel_(chain),
        nr_(chain, filled(l.lower, chain.getNrOfJoints(), -kInf), filled(l.upper, chain.getNrOfJoints(), kInf), fk_,
            vel_, 500, 1e-12) {}
  int CartToJnt(const KDL::JntArray& q_init, const KDL::Frame& p_in, KDL::JntArray& q_out) override {
    return (error = nr_.CartToJnt(q_init, p_in, q_out));
  }
  void updateInternalDataStructures() override {
    fk_.updateInternalDataStructures();
    vel_.updateInternalDataStructures();
    nr_.updateInternalDataStructures();
  }
  const char* strError(const int e) const override { return nr_.strError(e); }

 private:
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel_pinv vel_;
  KDL::ChainIkSolverPos_NR_JL nr_;
};

class OwningLma : private ChainHolder, public KDL::ChainIkSolverPos {
 public:
  explicit OwningLma(const KDL::Chain& c) : ChainHolder(c), lma_(chain, 1e-12, 500) {}
  int CartToJnt(const KDL::JntArray& q_init, const KDL::Frame& p_in, KDL::JntArray& q_out) override {
    return (error = lma_.CartToJnt(q_init, p_in, q_out));
  }
  void updateInternalDataStructures() override { lma_.updateInternalDataStructures(); }
  const char* strError(const int e) const override { return lma_.strError(e); }

 private:
  KDL::ChainIkSolverPos_LMA lma_;
};

}  // namespace

const std::vector<std::string>& ikSolverNames() {
  static const std::vector<std::string> names{"opw", "paul", "quadratic", "kdl-nr-jl", "kdl-lma"};
  return names;
}

IkSolverHandle makeIkSolver(const std::string& name, const KDL::Chain& chain, const IkLimits& limits,
                            const SolverOptions& options) {
  IkSolverHandle h;
  h.name = name;
  const unsigned n = chain.getNrOfJoints();
  const bool known = std::find(ikSolverNames().begin(), ikSolverNames().end(), name) != ikSolverNames().end();
  if (known && n == 0) {
    h.code = KDL::SolverI::E_SIZE_MISMATCH;
    h.error = "the chain has no movable joint: there is nothing to solve for";
    return h;
  }
  for (const KDL::JntArray* a : {&limits.lower, &limits.upper, &limits.velocity})
    if (a->rows() != 0 && a->rows() != n) {
      h.code = KDL::SolverI::E_SIZE_MISMATCH;
      h.error = "limits have " + std::to_string(a->rows()) + " values for a chain of " + std::to_string(n) + " joints";
      return h;
    }
  if (name == "opw") {
    return makeAnalytic<ChainIkSolverPos_OPW>(std::move(h), chain, limits, options);
  } else if (name == "paul") {
    return makeAnalytic<ChainIkSolverPos_Paul>(std::move(h), chain, limits, options);
  } else if (name == "quadratic") {
    return makeAnalytic<ChainIkSolverPos_Quadratic>(std::move(h), chain, limits, options);
  } else if (name == "kdl-nr-jl") {
    h.solver = std::make_unique<OwningNrJl>(chain, limits);
  } else if (name == "kdl-lma") {
    if (n > 6) {
      h.code = KDL::SolverI::E_SIZE_MISMATCH;
      h.error = "KDL's LMA solver handles at most 6 joints";
      return h;
    }
    h.solver = std::make_unique<OwningLma>(chain);
  } else {
    std::string known;
    for (const auto& k : ikSolverNames()) known += (known.empty() ? "" : ", ") + k;
    h.error = "unknown IK solver '" + name + "' (known: " + known + ")";
  }
  return h;
}

IkSolverHandle makeIkSolver(const std::string& name, const KinematicChain& chain, const SolverOptions& options) {
  return makeIkSolver(name, chain.chain, IkLimits{chain.lowerLimits(), chain.upperLimits(), chain.velocityLimits()},
                      options);
}

}  // namespace kuka_kdl::ik
