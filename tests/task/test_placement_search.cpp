// The placement search on worker threads with early rejection: the same result as one loop over
// runWeldJob in grid order (placement, score, counts, job), on grids where every kind of rejection
// happens and on one where many different placements tie; any thread count gives the same result.
#include "support/test_support.hpp"

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/task/placement_search.hpp>
#include <kuka_kdl/task/weld_job.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace kuka_kdl {
namespace {

using core::kDeg;

// What one loop over runWeldJob gives, written out independently of the library's search.
struct Sequential {
  long evaluated = 0, accepted = 0;
  long failed = 0, reach = 0, wrist = 0;  // rejected: the job fails (any reason), too stretched, too near A1
  long ties = 0;                          // accepted placements with the best score (the first one included)
  bool found = false;
  double score = 0;
  KDL::Frame placement;
};

Sequential sequentialSearch(const KinematicChain& kc, const task::WeldCell& cell, const task::PlacementGrid& g) {
  Sequential s;
  task::WeldCell c = cell;
  c.dt = g.dt;
  const auto n = [](double lo, double hi, double step) { return static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1; };
  for (int ia = 0; ia < n(g.a_min, g.a_max, g.a_step); ++ia)
    for (int ix = 0; ix < n(g.x_min, g.x_max, g.step); ++ix)
      for (int iy = 0; iy < n(g.y_min, g.y_max, g.step); ++iy)
        for (int iz = 0; iz < n(g.z_min, g.z_max, g.step); ++iz) {
          c.placement = conventions::fromKukaXyzAbc(
              {g.x_min + ix * g.step, g.y_min + iy * g.step, g.z_min + iz * g.step, g.a_min + ia * g.a_step, 0, 0});
          const task::WeldResult r = task::runWeldJob(kc, task::paperProgram(), c);
          ++s.evaluated;
          if (!r.result.ok()) { ++s.failed; continue; }
          if (r.max_reach_ratio > g.max_reach_ratio) { ++s.reach; continue; }
          if (r.min_wrist_axis_distance < g.min_wrist_axis_distance) { ++s.wrist; continue; }
          ++s.accepted;
          const double score = std::min(r.min_limit_margin_deg, r.min_abs_a5_deg);
          if (s.found && score == s.score) ++s.ties;
          if (s.found && score <= s.score) continue;
          s.found = true;
          s.score = score;
          s.placement = c.placement;
          s.ties = 1;
        }
  return s;
}

bool sameFrame(const KDL::Frame& a, const KDL::Frame& b) {
  for (int i = 0; i < 3; ++i) {
    if (a.p(i) != b.p(i)) return false;
    for (int k = 0; k < 3; ++k)
      if (a.M(i, k) != b.M(i, k)) return false;
  }
  return true;
}

// The search with every thread count equals the sequential loop, bit for bit.
void expectSequentialResult(const KinematicChain& kc, const task::WeldCell& cell, task::PlacementGrid g,
                            const Sequential& ref) {
  for (unsigned threads : {1u, 2u, 3u}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    g.threads = threads;
    const task::PlacementSearchResult s = task::searchPlacement(kc, task::paperProgram(), cell, g);
    EXPECT_EQ(s.evaluated, ref.evaluated);
    EXPECT_EQ(s.accepted, ref.accepted);
    ASSERT_EQ(s.found(), ref.found);
    if (!ref.found) {
      EXPECT_EQ(s.result.outcome, core::Outcome::no_solution);
      continue;
    }
    EXPECT_TRUE(sameFrame(s.placement, ref.placement));
    EXPECT_EQ(s.score, ref.score);
    // The job is runWeldJob's at that placement.
    task::WeldCell c = cell;
    c.dt = g.dt;
    c.placement = ref.placement;
    const task::WeldResult job = task::runWeldJob(kc, task::paperProgram(), c);
    EXPECT_TRUE(s.job.result.ok());
    EXPECT_EQ(s.job.samples.size(), job.samples.size());
    EXPECT_EQ(s.job.status, job.status);
    EXPECT_EQ(s.job.min_limit_margin_deg, job.min_limit_margin_deg);
    EXPECT_EQ(s.job.min_abs_a5_deg, job.min_abs_a5_deg);
    EXPECT_EQ(s.score, std::min(job.min_limit_margin_deg, job.min_abs_a5_deg));
  }
}

class PlacementSearch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new RobotModel(RobotModel::fromFile(test::urdfPath("kr16ks.urdf")));
    chain_ = new KinematicChain(model_->chain("base_link", "flange"));
  }
  static void TearDownTestSuite() {
    delete chain_;
    delete model_;
  }
  static RobotModel* model_;
  static KinematicChain* chain_;
};
RobotModel* PlacementSearch::model_ = nullptr;
KinematicChain* PlacementSearch::chain_ = nullptr;

TEST_F(PlacementSearch, EveryKindOfRejectionGivesTheSequentialResult) {
  // A coarse grid with a heavy torch: placements out of reach or without one Status, torques over the
  // limits, too stretched, too near the A1 axis (a strict limit), and accepted ones.
  task::WeldCell cell = task::defaultWeldCell();
  cell.payload = 30;
  task::PlacementGrid g;
  g.x_min = 700, g.x_max = 1500, g.y_min = -2100, g.y_max = -900, g.z_min = -1300, g.z_max = -500, g.step = 400;
  g.a_min = 0, g.a_max = 90, g.a_step = 45;
  g.min_wrist_axis_distance = 0.9;
  const Sequential ref = sequentialSearch(*chain_, cell, g);
  EXPECT_EQ(ref.evaluated, 108);
  EXPECT_GT(ref.failed, 0);
  EXPECT_GT(ref.reach, 0);
  EXPECT_GT(ref.wrist, 0);
  ASSERT_GT(ref.accepted, 0);
  expectSequentialResult(*chain_, cell, g, ref);
}

TEST_F(PlacementSearch, TiesKeepTheFirstPlacementInGridOrderWhateverTheThreads) {
  // HOME 4° from the A2 limit: the smallest limit margin of every path is HOME's, the same number for
  // every placement, so the score (min with |A5|) ties among many different placements.
  task::WeldCell cell = task::defaultWeldCell();
  cell.home(1) = chain_->lowerLimits()(1) + 4 * kDeg;
  task::PlacementGrid g;
  g.x_min = 650, g.x_max = 850, g.y_min = -1850, g.y_max = -1650, g.z_min = -950, g.z_max = -750, g.step = 100;
  g.a_min = 30, g.a_max = 60, g.a_step = 15;
  const Sequential ref = sequentialSearch(*chain_, cell, g);
  ASSERT_TRUE(ref.found);
  ASSERT_GE(ref.ties, 2);  // the first of them must win
  expectSequentialResult(*chain_, cell, g, ref);
}

TEST_F(PlacementSearch, ProgressIsReportedUpToTheTotal) {
  task::PlacementGrid g;
  g.x_min = 700, g.x_max = 800, g.y_min = -1800, g.y_max = -1700, g.z_min = -900, g.z_max = -800;
  g.a_min = 45, g.a_max = 45;
  g.threads = 2;
  std::vector<long> done;
  g.progress = [&done](long d, long total) {
    EXPECT_EQ(total, 27);
    done.push_back(d);
  };
  const task::PlacementSearchResult s = task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g);
  EXPECT_TRUE(s.found());
  ASSERT_FALSE(done.empty());
  EXPECT_EQ(done.back(), 27);
  EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
}

TEST_F(PlacementSearch, ABadCellRejectsEveryPlacementAsRunWeldJobDoes) {
  task::WeldCell cell = task::defaultWeldCell();
  cell.payload = -1;  // runWeldJob: invalid_input at every placement
  task::PlacementGrid g;
  g.x_min = 700, g.x_max = 800, g.y_min = -1800, g.y_max = -1700, g.z_min = -900, g.z_max = -800;
  g.a_min = 45, g.a_max = 45;
  const task::PlacementSearchResult s = task::searchPlacement(*chain_, task::paperProgram(), cell, g);
  EXPECT_FALSE(s.found());
  EXPECT_EQ(s.result.outcome, core::Outcome::no_solution);
  EXPECT_EQ(s.evaluated, 27);
  EXPECT_EQ(s.accepted, 0);
}

}  // namespace
}  // namespace kuka_kdl
