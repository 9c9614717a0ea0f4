// The placement search on worker threads with early rejection: the same result as one loop over
// runWeldJob in grid order (placement, score, counts, job), on grids where every kind of rejection
// happens and on one where many different placements tie; any thread count gives the same result. And
// the search's screen (task::screenWeldPath) against stage 5 itself, with effort limits lowered so that
// placements are rejected on torques, one of them exactly at its limit.
#include "support/test_support.hpp"

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/task/placement_search.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <limits>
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

// The grid's placements in the order of the sequential loop (A, X, Y, Z; Z fastest), written here
// independently of placement_search.cpp.
std::vector<KDL::Frame> gridPlacements(const task::PlacementGrid& g) {
  const auto n = [](double lo, double hi, double step) {
    return static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1;
  };
  std::vector<KDL::Frame> out;
  for (int ia = 0; ia < n(g.a_min, g.a_max, g.a_step); ++ia)
    for (int ix = 0; ix < n(g.x_min, g.x_max, g.step); ++ix)
      for (int iy = 0; iy < n(g.y_min, g.y_max, g.step); ++iy)
        for (int iz = 0; iz < n(g.z_min, g.z_max, g.step); ++iz)
          out.push_back(conventions::fromKukaXyzAbc(
              {g.x_min + ix * g.step, g.y_min + iy * g.step, g.z_min + iz * g.step, g.a_min + ia * g.a_step, 0, 0}));
  return out;
}

Sequential sequentialSearch(const KinematicChain& kc, const task::WeldCell& cell, const task::PlacementGrid& g) {
  Sequential s;
  task::WeldCell c = cell;
  c.dt = g.dt;
  for (const KDL::Frame& placement : gridPlacements(g)) {
    c.placement = placement;
    const task::WeldResult r = task::runWeldJob(kc, task::paperProgram(), c);
    ++s.evaluated;
    if (!r.result.ok()) {
      ++s.failed;
      continue;
    }
    if (r.max_reach_ratio > g.max_reach_ratio) {
      ++s.reach;
      continue;
    }
    if (r.min_wrist_axis_distance < g.min_wrist_axis_distance) {
      ++s.wrist;
      continue;
    }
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

TEST_F(PlacementSearch, AGridTooFineIsRefusedNotOverflowed) {
  task::PlacementGrid g;
  g.step = 1e-300;  // the counts would overflow a long
  const task::PlacementSearchResult r =
      task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g);
  EXPECT_EQ(r.result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(r.result.where, "grid");
  EXPECT_EQ(r.evaluated, 0);
  g.step = 50;
  g.x_max = std::numeric_limits<double>::infinity();
  EXPECT_EQ(task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g).result.where, "grid");
  // Issue 23: 1.7e7 placements (about 36 minutes) were accepted below the old cap of 1e8; refused at once
  // now, with the estimate.
  g = task::PlacementGrid();
  g.step = 8;  // 126 x 151 x 101 x 9 placements
  // "At once" without a clock: the first report of placements searched would throw out of searchPlacement.
  g.progress = [](long done, long) {
    if (done > 0) throw std::logic_error("work began");
  };
  const task::PlacementSearchResult fine =
      task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g);
  EXPECT_EQ(fine.result.where, "grid");
  for (const char* part : {"1.73e+07 placements", " min on 2 cores", "at most 10000000"})
    EXPECT_NE(fine.result.message.find(part), std::string::npos) << part << " in: " << fine.result.message;
}

TEST_F(PlacementSearch, APathBeyondTheSampleCapIsNamedNotARejection) {
  // A grid dt so fine that every job's path exceeds WeldCell::max_samples: the search says so (it was
  // "no placement accepted"), each job refused before its path is sampled.
  task::PlacementGrid g;
  g.x_min = 700, g.x_max = 800, g.y_min = -1800, g.y_max = -1700, g.z_min = -900, g.z_max = -800;
  g.a_min = 45, g.a_max = 45;
  g.dt = 0.00001;
  const task::PlacementSearchResult s =
      task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g);
  EXPECT_EQ(s.result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(s.result.where, "cell.max_samples");
  EXPECT_NE(s.result.message.find("raise dt or the cap"), std::string::npos) << s.result.message;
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
  const task::PlacementSearchResult s =
      task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g);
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

// One placement through the stages: the screen's verdict and evaluateWeldPath's (the acceptance of the
// search) on the same path, and the exact largest |τ| of every axis.
struct StagesAt {
  bool planned = false;
  task::ScreenedPath screen;
  bool accepted = false;
  double score = 0;
  double max_tau[6] = {};
};

StagesAt stagesAt(const KinematicChain& kc, const task::WeldCell& c, const task::PlacementGrid& g) {
  StagesAt out;
  task::WeldRobot robot(kc, c);
  const task::WeldProgram program = task::paperProgram();
  task::SolvedPoints solved = task::solveWeldPoints(robot, program, c);
  if (!solved.result) return out;
  const task::ConfigurationChoice choice = task::chooseConfiguration(solved.branches, robot.axes, c.home, c.status);
  if (!choice.result) return out;
  task::WeldPath path = task::startWeldPath(c.home);
  if (!task::planWeldPath(path, solved.points, solved.branches, program, choice.status, robot, c) ||
      !path.violations.empty())
    return out;
  out.planned = true;
  const dynamics::RevoluteRne rne(robot.loaded_chain, core::uprightGravity());
  out.screen = task::screenWeldPath(robot, rne, path.samples, path.segments, solved.points,
                                    {g.max_reach_ratio, g.min_wrist_axis_distance});
  const task::PathEvaluation e = task::evaluateWeldPath(robot, path.samples, path.segments, solved.points);
  out.accepted = e.violations.empty() && e.max_reach_ratio <= g.max_reach_ratio &&
                 e.min_wrist_axis_distance >= g.min_wrist_axis_distance;
  out.score = std::min(e.min_limit_margin_deg, e.min_abs_a5_deg);
  for (unsigned i = 0; i < 6; ++i) out.max_tau[i] = e.joints[i].max_abs_tau;
  return out;
}

std::vector<StagesAt> stagesOnGrid(const KinematicChain& kc, const task::WeldCell& cell, const task::PlacementGrid& g) {
  std::vector<StagesAt> out;
  task::WeldCell c = cell;
  c.dt = g.dt;
  for (const KDL::Frame& placement : gridPlacements(g)) {
    c.placement = placement;
    out.push_back(stagesAt(kc, c, g));
  }
  return out;
}

// Every decided verdict is stage 5's, with its score bit for bit; returns how many were left undecided.
long expectScreenAgrees(const std::vector<StagesAt>& all) {
  long undecided = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    SCOPED_TRACE("placement " + std::to_string(k));
    const StagesAt& s = all[k];
    if (!s.planned) continue;
    if (s.screen.verdict == task::PathScreen::undecided) {
      ++undecided;
      continue;
    }
    EXPECT_EQ(s.screen.verdict == task::PathScreen::accepted, s.accepted);
    if (s.screen.verdict == task::PathScreen::accepted)
      EXPECT_EQ(std::min(s.screen.min_limit_margin_deg, s.screen.min_abs_a5_deg), s.score);
  }
  return undecided;
}

TEST_F(PlacementSearch, TheScreenNeverChangesAVerdictNearTheEffortLimits) {
  task::WeldCell cell = task::defaultWeldCell();
  cell.payload = 15;
  task::PlacementGrid g;
  g.x_min = 700, g.x_max = 1500, g.y_min = -2100, g.y_max = -900, g.z_min = -1300, g.z_max = -500, g.step = 200;
  g.a_min = 0, g.a_max = 90, g.a_step = 45;
  g.dt = 0.1;
  // With the URDF's limits: the screen decides as stage 5, and leaves nothing undecided.
  const std::vector<StagesAt> plain = stagesOnGrid(*chain_, cell, g);
  EXPECT_EQ(expectScreenAgrees(plain), 0);
  // A2's effort limit lowered to the median of the accepted placements' largest A2 torque: about half
  // of them are rejected on torques.
  std::vector<double> a2;
  for (const StagesAt& s : plain)
    if (s.planned && s.accepted) a2.push_back(s.max_tau[1]);
  ASSERT_GE(a2.size(), 10u);
  std::sort(a2.begin(), a2.end());
  KinematicChain lowered = *chain_;
  lowered.joints[1].limits.effort = a2[a2.size() / 2];
  const std::vector<StagesAt> median = stagesOnGrid(lowered, cell, g);
  long accepted = 0, rejected = 0;
  for (const StagesAt& s : median) (s.accepted ? accepted : rejected) += s.planned ? 1 : 0;
  EXPECT_GT(accepted, 0);
  EXPECT_GT(rejected, 0);
  // The median placement itself is exactly at the limit (|τ| == limit: not exceeded): left undecided.
  EXPECT_GE(expectScreenAgrees(median), 1);
  // And the search with the screen gives the sequential loop's result on that chain.
  expectSequentialResult(lowered, cell, g, sequentialSearch(lowered, cell, g));
}

}  // namespace
}  // namespace kuka_kdl
