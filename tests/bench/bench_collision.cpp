// Benchmarks of the collision area (docs/benchmarks.md), on the KR 16 KS's collision model (31 primitive
// shapes on 7 links):
//   check/collision/M    one self-collision check (in collision? the first pair), M = the matrix: adjacent
//                        links only (15 pairs checked) or the computed SRDF matrix (5 pairs checked)
//   check/distance/M     the same with the least signed distance over the checked pairs
//   path/6236/T          checkMany of 6,236 seeded states (the default weld path's sample count) with distances,
//                        on T threads (wall-clock time)
//   acm/10000/T          computeAcm with MoveIt's 10,000 random states, on T threads
//   smoke                the CTest smoke case (bench_collision.smoke)
//   build/tests/bench_collision --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

namespace {

using namespace kuka_kdl;

const collision::CollisionModel& kr16() {
  static const collision::CollisionModel m =
      collision::CollisionModel::fromModel(RobotModel::fromFile(std::string(KUKA_KDL_URDF_DIR) + "/kr16ks.urdf"));
  return m;
}

const collision::AllowedCollisionMatrix& matrix(int computed) {
  static const collision::AllowedCollisionMatrix adjacent = collision::adjacentPairs(kr16());
  static const collision::AllowedCollisionMatrix sampled = collision::computeAcm(kr16());
  return computed ? sampled : adjacent;
}

std::vector<KDL::JntArray> states(std::size_t n) {
  std::mt19937_64 rng(7);
  std::vector<KDL::JntArray> out(n, KDL::JntArray(6));
  for (KDL::JntArray& q : out)
    for (unsigned i = 0; i < 6; ++i)
      q(i) = std::uniform_real_distribution<double>(kr16().jointLimits()[i].first, kr16().jointLimits()[i].second)(rng);
  return out;
}

void check(benchmark::State& state, collision::Query query) {
  const std::vector<KDL::JntArray> qs = states(1024);
  const collision::CheckedPairs pairs = kr16().pairsFor(matrix(static_cast<int>(state.range(0))));
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    hits += kr16().check(qs[i++ & 1023], pairs, query).in_collision ? 1 : 0;
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.SetLabel(state.range(0) ? "computed matrix" : "adjacent links");
}

void BM_CheckCollision(benchmark::State& state) {
  check(state, collision::Query::collision);
}
BENCHMARK(BM_CheckCollision)->Name("check/collision")->Arg(0)->Arg(1);

void BM_CheckDistance(benchmark::State& state) {
  check(state, collision::Query::distance);
}
BENCHMARK(BM_CheckDistance)->Name("check/distance")->Arg(0)->Arg(1);

void BM_Path(benchmark::State& state) {
  const std::vector<KDL::JntArray> qs = states(6236);
  const collision::AllowedCollisionMatrix& acm = matrix(1);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        kr16().checkMany(qs, acm, collision::Query::distance, static_cast<unsigned>(state.range(0))).size());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 6236);
}
BENCHMARK(BM_Path)->Name("path/6236")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Acm(benchmark::State& state) {
  collision::AcmOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(collision::computeAcm(kr16(), o).size());
}
BENCHMARK(BM_Acm)->Name("acm/10000")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Smoke(benchmark::State& state) {
  const std::vector<KDL::JntArray> qs = states(16);
  for (auto _ : state) benchmark::DoNotOptimize(kr16().checkMany(qs, matrix(0), collision::Query::distance, 2).size());
}
BENCHMARK(BM_Smoke)->Name("smoke");

}  // namespace

BENCHMARK_MAIN();
