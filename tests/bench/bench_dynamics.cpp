// Dynamics benchmark: the Lagrange–Euler trace model (O(n⁴) with the h_ikm tensor) against KDL's
// recursive Newton–Euler (O(n)) per inverse-dynamics call, on the shipped models and on seeded random
// chains of n = 3…12 revolute joints, in the same run.
//
//   build/tests/bench_dynamics
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <benchmark/benchmark.h>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <cstdio>
#include <map>
#include <random>
#include <string>

namespace {

using namespace kuka_kdl;
const KDL::Vector kGravity = core::uprightGravity();
std::map<std::string, std::map<std::string, double>> g_ns;  // chain -> solver -> ns per call

KDL::Chain randomChain(unsigned n) {
  std::mt19937_64 rng(1000 + n);
  std::uniform_real_distribution<double> d(-1, 1);
  KDL::Chain c;
  for (unsigned i = 0; i < n; ++i) {
    const KDL::Vector axis(d(rng), d(rng), d(rng));
    c.addSegment(KDL::Segment(
        "l" + std::to_string(i),
        KDL::Joint("j" + std::to_string(i), KDL::Vector(0, 0, 0), axis / axis.Norm(), KDL::Joint::RotAxis),
        KDL::Frame(KDL::Rotation::RPY(d(rng), d(rng), d(rng)), KDL::Vector(0.3 * d(rng), 0.3 * d(rng), 0.3)),
        KDL::RigidBodyInertia(2 + d(rng), KDL::Vector(0.1 * d(rng), 0.1 * d(rng), 0.1),
                              KDL::RotationalInertia(0.1, 0.12, 0.08, 0.01, 0, 0.01))));
  }
  return c;
}

struct States {
  std::vector<KDL::JntArray> q, qd, qdd;
};
States states(unsigned n) {
  States s;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int k = 0; k < 64; ++k) {
    KDL::JntArray a(n), b(n), c(n);
    for (unsigned i = 0; i < n; ++i) {
      a(i) = d(rng);
      b(i) = d(rng);
      c(i) = d(rng);
    }
    s.q.push_back(a);
    s.qd.push_back(b);
    s.qdd.push_back(c);
  }
  return s;
}

void run(benchmark::State& st, const std::string& name, const KDL::Chain& chain, bool lagrange) {
  const unsigned n = chain.getNrOfJoints();
  const States s = states(n);
  dynamics::LagrangeEuler le(chain, kGravity);
  KDL::ChainIdSolver_RNE rne(chain, kGravity);
  KDL::Wrenches none(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau(n);
  Eigen::VectorXd t;
  std::size_t k = 0;
  for (auto _ : st) {
    if (lagrange)
      le.inverseDynamics(s.q[k], s.qd[k], s.qdd[k], t);
    else
      rne.CartToJnt(s.q[k], s.qd[k], s.qdd[k], none, tau);
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(tau);
    k = (k + 1) % s.q.size();
  }
  st.SetItemsProcessed(st.iterations());
}

class Collect : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const std::string n = r.benchmark_name();  // "LE/<chain>" or "RNE/<chain>"
      const auto slash = n.find('/');
      g_ns[n.substr(slash + 1)][n.substr(0, slash)] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::pair<std::string, KDL::Chain>> chains;
  for (const char* m : {"kr16ks", "kr6"})
    chains.emplace_back(
        m, RobotModel::fromFile(std::string(KUKA_KDL_URDF_DIR) + "/" + m + ".urdf").chain("base_link", "flange").chain);
  for (unsigned n = 3; n <= 12; ++n)
    chains.emplace_back("random_n" + std::string(n < 10 ? "0" : "") + std::to_string(n), randomChain(n));
  for (const auto& [name, chain] : chains) {
    benchmark::RegisterBenchmark(("LE/" + name).c_str(), [name = name, chain = chain](benchmark::State& s) {
      run(s, name, chain, true);
    })->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("RNE/" + name).c_str(), [name = name, chain = chain](benchmark::State& s) {
      run(s, name, chain, false);
    })->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  Collect reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  std::printf("\n%-12s %14s %14s %10s\n", "chain", "L-E us/call", "RNE us/call", "L-E / RNE");
  for (const auto& [name, m] : g_ns) {
    const auto le = m.find("LE"), rne = m.find("RNE");
    if (le == m.end() || rne == m.end()) continue;
    std::printf("%-12s %14.2f %14.3f %10.0f\n", name.c_str(), le->second, rne->second, le->second / rne->second);
  }
  return 0;
}
