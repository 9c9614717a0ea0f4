// The welding job on the KR 16 KS: every point solved in one configuration and reached, the path
// inside every axis limit, LIN moves straight, torques by RNE confirmed by the Lagrange-Euler model,
// the default placement's margins, and clear failures for a cell that cannot work.
#include "support/test_support.hpp"
#include "task/progress_probe.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/norm.hpp>
#include <kuka_kdl/dynamics/lagrange_euler.hpp>
#include <kuka_kdl/task/placement_search.hpp>
#include <kuka_kdl/task/weld_job.hpp>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <stdexcept>
#include <cmath>

namespace kuka_kdl {
namespace {

using core::kDeg;

class WeldJob : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new RobotModel(RobotModel::fromFile(test::urdfPath("kr16ks.urdf")));
    chain_ = new KinematicChain(model_->chain("base_link", "flange"));
    result_ = new task::WeldResult(task::runWeldJob(*chain_, task::paperProgram(), task::defaultWeldCell()));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete chain_;
    delete model_;
  }
  static RobotModel* model_;
  static KinematicChain* chain_;
  static task::WeldResult* result_;
};
RobotModel* WeldJob::model_ = nullptr;
KinematicChain* WeldJob::chain_ = nullptr;
task::WeldResult* WeldJob::result_ = nullptr;

int statusOf(const KDL::Chain& to_wrist, const KDL::JntArray& q) {
  return test::kukaStatusFromGeometry(to_wrist, q);
}

TEST_F(WeldJob, EveryPointIsReachedInOneConfiguration) {
  const task::WeldResult& r = *result_;
  ASSERT_TRUE(r.result.ok()) << r.result.message << (r.violations.empty() ? "" : r.violations[0]);
  ASSERT_EQ(r.points.size(), 11u);
  const task::WeldCell cell = task::defaultWeldCell();
  KDL::Chain tcp = chain_->chain;
  tcp.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), cell.tool));
  KDL::ChainFkSolverPos_recursive fk(tcp);
  const KDL::Chain wrist = model_->chain("base_link", "link_5").chain;
  const auto frames = task::composeFrames(task::paperProgram());
  for (const task::WeldPoint& p : r.points) {
    SCOPED_TRACE("point " + std::to_string(p.index));
    // The target is placement · task frame · alignment, rebuilt here.
    KDL::Frame task_frame;
    for (int i = 0; i < 3; ++i) {
      task_frame.p(i) = frames[p.index - 1](i, 3);
      for (int j = 0; j < 3; ++j) task_frame.M(i, j) = frames[p.index - 1](i, j);
    }
    const KDL::Frame target = cell.placement * task_frame * cell.alignment;
    KDL::Frame f;
    fk.JntToCart(p.q, f);
    EXPECT_LT(test::translationError(f, target), 1e-10);
    EXPECT_LT(test::rotationError(f, target), 1e-10);
    // The torch points into the work: TCP x = −z of the task frame.
    EXPECT_LT(core::norm(f.M.UnitX() + cell.placement.M * task_frame.M.UnitZ()), 1e-10);
    EXPECT_EQ(p.status, r.status);
    EXPECT_EQ(statusOf(wrist, p.q), r.status);
    for (unsigned i = 0; i < 6; ++i) {
      EXPECT_GE(p.q(i), chain_->joints[i].limits.lower);
      EXPECT_LE(p.q(i), chain_->joints[i].limits.upper);
    }
  }
}

TEST_F(WeldJob, PathStaysInsideTheAxisLimitsWithoutBranchFlips) {
  const task::WeldResult& r = *result_;
  ASSERT_TRUE(r.result.ok());
  const task::WeldCell cell = task::defaultWeldCell();
  const KDL::Chain wrist = model_->chain("base_link", "link_5").chain;
  ASSERT_EQ(r.segments.size(), 12u);  // HOME → 1, 1 → 2, ..., 10 → 11, 11 → HOME
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    const task::WeldSample& a = r.samples[k - 1];
    const task::WeldSample& b = r.samples[k];
    ASSERT_GT(b.t, a.t);
    for (unsigned i = 0; i < 6; ++i) {
      const model::JointLimits& l = chain_->joints[i].limits;
      const double amax = l.velocity / cell.ramp_time;
      ASSERT_GE(b.q(i), l.lower) << "sample " << k;
      ASSERT_LE(b.q(i), l.upper) << "sample " << k;
      ASSERT_LE(std::abs(b.qd(i)), l.velocity * (1 + 1e-6)) << "sample " << k << " axis " << i + 1;
      ASSERT_LE(std::abs(b.qdd(i)), amax * (1 + 1e-3)) << "sample " << k << " axis " << i + 1;
      // Continuity: no jump larger than the axis can move in one step.
      ASSERT_LE(std::abs(b.q(i) - a.q(i)), l.velocity * (b.t - a.t) * 1.05 + 1e-12) << "sample " << k;
    }
    if (r.segments[b.segment].motion == task::Motion::lin)
      ASSERT_EQ(statusOf(wrist, b.q), r.status) << "LIN sample " << k << " left the configuration";
  }
  // Every move starts and ends at rest, at its stops.
  EXPECT_EQ(r.samples.front().q.data, cell.home.data);
  EXPECT_EQ(r.samples.back().q.data, cell.home.data);
  EXPECT_NEAR(r.duration, r.samples.back().t, 1e-9);
  // The seams (LIN) run at the programmed 20 mm/s: the slowest segment takes its length / speed.
  for (const task::WeldSegment& s : r.segments)
    if (s.motion == task::Motion::lin) {
      EXPECT_GT(s.profile.duration, s.length_m / 0.02);
      EXPECT_LT(s.profile.duration, s.length_m / 0.02 + 0.1);
      EXPECT_EQ(s.slowdown, 1);
    }
}

TEST_F(WeldJob, LinMovesAreStraightWithConstantOrientation) {
  const task::WeldResult& r = *result_;
  ASSERT_TRUE(r.result.ok());
  int lin_samples = 0;
  for (const task::WeldSample& s : r.samples) {
    const task::WeldSegment& g = r.segments[s.segment];
    if (g.motion != task::Motion::lin) continue;
    const KDL::Frame& a = r.points[g.from - 1].target;
    const KDL::Frame& b = r.points[g.to - 1].target;
    const KDL::Vector ab = b.p - a.p, as = s.tcp.p - a.p;
    const double u = KDL::dot(as, ab) / KDL::dot(ab, ab);
    EXPECT_GE(u, -1e-9);
    EXPECT_LE(u, 1 + 1e-9);
    EXPECT_LT(core::norm(as - ab * u), 1e-9);
    EXPECT_LT(test::rotationError(s.tcp, a), 1e-9);  // the paper's Cartesian moves keep the orientation
    ++lin_samples;
  }
  EXPECT_GT(lin_samples, 1000);
}

TEST_F(WeldJob, TorquesByRneAgreeWithLagrangeEulerWithTheTorch) {
  const task::WeldResult& r = *result_;
  ASSERT_TRUE(r.result.ok());
  const task::WeldCell cell = task::defaultWeldCell();
  dynamics::LagrangeEuler le(chain_->chain, core::uprightGravity());
  le.setPayload(KDL::RigidBodyInertia(cell.payload, cell.payload_cog));
  double worst = 0;
  for (std::size_t k = 0; k < r.samples.size(); k += 37) {
    const task::WeldSample& s = r.samples[k];
    Eigen::VectorXd tau;
    le.inverseDynamics(s.q, s.qd, s.qdd, tau);
    worst = std::max(worst, (tau - s.tau.data).cwiseAbs().maxCoeff() / std::max(1.0, s.tau.data.cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(worst, 1e-9);
  for (const task::JointUsage& u : r.joints) EXPECT_LE(u.max_abs_tau, u.effort_limit) << u.name;
}

TEST_F(WeldJob, DefaultPlacementReachesEveryPointWithMargin) {
  // docs/welding.md's claim for the default cell (found by a grid search maximising the smaller of the
  // two first margins).
  const task::WeldResult& r = *result_;
  EXPECT_GE(r.min_limit_margin_deg, 30);
  EXPECT_GE(r.min_abs_a5_deg, 30);
  EXPECT_GE(r.min_wrist_axis_distance, 0.5);
  EXPECT_LE(r.max_reach_ratio, 0.9);
  EXPECT_GE(r.feasible_statuses.size(), 1u);
}

TEST_F(WeldJob, ACellThatCannotWorkSaysWhy) {
  task::WeldCell far = task::defaultWeldCell();
  far.placement.p = KDL::Vector(3, 0, 0);
  task::WeldResult r = task::runWeldJob(*chain_, task::paperProgram(), far);
  EXPECT_FALSE(r.result.ok());
  EXPECT_NE(r.result.message.find("point 1 (line "), std::string::npos) << r.result.message;
  EXPECT_NE(r.result.message.find("out of reach"), std::string::npos) << r.result.message;
  EXPECT_EQ(r.result.outcome, core::Outcome::no_solution);
  EXPECT_EQ(r.result.where, "point 1");

  task::WeldCell forced = task::defaultWeldCell();
  forced.status = 0;  // A5 > 0, elbow down ...: not feasible for this placement
  ASSERT_EQ(std::count(result_->feasible_statuses.begin(), result_->feasible_statuses.end(), 0), 0);
  r = task::runWeldJob(*chain_, task::paperProgram(), forced);
  EXPECT_FALSE(r.result.ok());
  EXPECT_NE(r.result.message.find("Status 0"), std::string::npos) << r.result.message;
  EXPECT_EQ(r.result.outcome, core::Outcome::no_solution);
  EXPECT_EQ(r.result.where, "cell.status");

  task::WeldCell bad = task::defaultWeldCell();
  bad.dt = 0;
  EXPECT_NE(task::runWeldJob(*chain_, task::paperProgram(), bad).result.message.find("invalid cell"),
            std::string::npos);
  EXPECT_EQ(task::runWeldJob(*chain_, task::paperProgram(), bad).result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(task::runWeldJob(*chain_, task::paperProgram(), bad).result.where, "cell.dt");
  const KinematicChain short_chain = model_->chain("base_link", "link_3");
  EXPECT_NE(task::runWeldJob(short_chain, task::paperProgram(), task::defaultWeldCell()).result.message.find("not 6"),
            std::string::npos);
  EXPECT_EQ(task::runWeldJob(short_chain, task::paperProgram(), task::defaultWeldCell()).result.where, "chain");
}

TEST_F(WeldJob, ChoosingAnotherFeasibleStatusKeepsItEverywhere) {
  for (int s : result_->feasible_statuses) {
    task::WeldCell cell = task::defaultWeldCell();
    cell.status = s;
    cell.dt = 0.05;
    const task::WeldResult r = task::runWeldJob(*chain_, task::paperProgram(), cell);
    ASSERT_EQ(r.status, s) << r.result.message;
    for (const task::WeldPoint& p : r.points) EXPECT_EQ(p.status, s);
  }
}

// Consecutive samples never move an axis more than its speed allows.
void expectContinuous(const task::WeldResult& r, const KinematicChain& kc) {
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    ASSERT_GE(r.samples[k].t, r.samples[k - 1].t) << "sample " << k;
    for (unsigned i = 0; i < 6; ++i)
      ASSERT_LE(std::abs(r.samples[k].q(i) - r.samples[k - 1].q(i)),
                kc.joints[i].limits.velocity * (r.samples[k].t - r.samples[k - 1].t) * 1.05 + 1e-12)
          << "sample " << k << " axis " << i + 1;
  }
}

TEST_F(WeldJob, LinMovesThatTurnTheTorchStayContinuousAndArriveWhereTheLinEnds) {
  // Pure reorientations by LIN: -170° and exactly 180° (the half-turn axis case) about the task z,
  // i.e. about the torch axis: A6 turns past ±180° on the way, and the point's q is where the LIN ends.
  for (const char* gamma : {"-170", "180", "95"}) {
    SCOPED_TRACE(std::string("gamma = ") + gamma);
    const task::WeldProgram p = task::parseProgram(
        std::string("point 1 ptp start x=0 y=1 z=1.3\npoint 2 lin spherical gamma=") + gamma + "\n", "turn");
    task::WeldCell cell = task::defaultWeldCell();
    const task::WeldResult r = task::runWeldJob(*chain_, p, cell);
    ASSERT_TRUE(r.result.ok()) << r.result.message << (r.violations.empty() ? "" : r.violations[0]);
    expectContinuous(r, *chain_);
    const task::WeldSegment& lin = r.segments[1];
    ASSERT_EQ(lin.motion, task::Motion::lin);
    EXPECT_NEAR(lin.rotation_rad, std::abs(std::stod(gamma)) * kDeg, 1e-9);
    // Every LIN sample: the TCP stays put and turns about one fixed axis, monotonically.
    const KDL::Frame& start = r.points[0].target;
    double last = -1;
    KDL::Vector axis;
    for (const task::WeldSample& s : r.samples) {
      if (s.segment != 1) continue;
      EXPECT_LT(core::norm(s.tcp.p - start.p), 1e-9);
      const double angle = test::rotationError(start, s.tcp);
      EXPECT_GE(angle, last - 1e-9);
      last = angle;
      if (angle > 0.1 && angle < core::kPi - 0.1) {
        const KDL::Vector a = (start.M.Inverse() * s.tcp.M).GetRot();
        const KDL::Vector unit = a / core::norm(a);
        if (core::norm(axis) == 0) axis = unit;
        EXPECT_LT(core::norm(unit - axis), 1e-6);
      }
    }
    EXPECT_NEAR(last, lin.rotation_rad, 1e-9);
    KDL::Chain tcp = chain_->chain;
    tcp.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), cell.tool));
    KDL::ChainFkSolverPos_recursive fk(tcp);
    KDL::Frame f;
    fk.JntToCart(r.points[1].q, f);
    EXPECT_LT(test::translationError(f, r.points[1].target), 1e-10);
    EXPECT_LT(test::rotationError(f, r.points[1].target), 1e-10);
  }
}

TEST_F(WeldJob, ZeroLengthMovesAddNoSamplesAndNoNaN) {
  const task::WeldProgram p = task::parseProgram(
      "point 1 ptp start x=0 y=1 z=1.3\npoint 2 lin cartesian\npoint 3 ptp spherical\npoint 4 lin cartesian x=0.01\n",
      "zero");
  const task::WeldResult r = task::runWeldJob(*chain_, p, task::defaultWeldCell());
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  EXPECT_EQ(r.segments[1].profile.duration, 0);
  EXPECT_EQ(r.segments[2].profile.duration, 0);
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    EXPECT_GT(r.samples[k].t, r.samples[k - 1].t);
    EXPECT_TRUE(r.samples[k].qdd.data.allFinite() && r.samples[k].tau.data.allFinite()) << "sample " << k;
  }
  EXPECT_EQ(r.points[1].q.data, r.points[0].q.data);
}

TEST_F(WeldJob, AbsurdSpeedsOrStepsAreRefusedNotRun) {
  task::WeldProgram p =
      task::parseProgram("lin_speed: 1e-9\npoint 1 ptp start x=0 y=1 z=1.3\npoint 2 lin cartesian x=0.1\n", "slow");
  task::WeldResult r = task::runWeldJob(*chain_, p, task::defaultWeldCell());
  EXPECT_FALSE(r.result.ok());
  EXPECT_NE(r.result.message.find("the path would have at least"), std::string::npos) << r.result.message;
  EXPECT_EQ(r.result.where, "cell.max_samples");
  EXPECT_FALSE(r.solved());
  task::WeldCell coarse = task::defaultWeldCell();
  coarse.dt = 1;  // LIN steps are still at most 1 mm and 1°
  p.lin_speed = 0.02;
  r = task::runWeldJob(*chain_, p, coarse);
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  int lin_samples = 0;
  for (const task::WeldSample& s : r.samples) lin_samples += s.segment == 1;
  EXPECT_GE(lin_samples, 100);
}

TEST_F(WeldJob, TooManySamplesAreRefusedBeforeThePathIsSampled) {
  // Issue 23: the cap (WeldCell::max_samples) is checked on the moves' profiles before any sample is
  // made: refused at once with the estimate (samples, memory, time) and how to raise it.
  task::WeldCell cell = task::defaultWeldCell();
  cell.dt = 0.00003;  // 2 million samples
  // "At once" without a clock: any report before the job's last one (a move planned, samples evaluated)
  // would throw out of runWeldJob.
  const auto no_work = [](std::size_t done, std::size_t total) {
    if (done != total) throw std::logic_error("work began: " + std::to_string(done) + " of " + std::to_string(total));
  };
  const task::WeldResult r = task::runWeldJob(*chain_, task::paperProgram(), cell, no_work);
  EXPECT_EQ(r.result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(r.result.where, "cell.max_samples");
  EXPECT_TRUE(r.samples.size() <= 1) << r.samples.size();
  for (const char* part : {"the path would have at least 2.08e+06 samples every 3e-05 s", " GB and ",
                           "the cap is 800000", "max_samples", "--max-samples N"})
    EXPECT_NE(r.result.message.find(part), std::string::npos) << part << " in: " << r.result.message;
  // The estimate is the sample count of the path (PTP exact; LIN before any slow-down): the cap at the
  // default path's own count lets it run, far below refuses it.
  const std::size_t n = result_->samples.size();
  cell = task::defaultWeldCell();
  cell.max_samples = n;
  EXPECT_TRUE(task::runWeldJob(*chain_, task::paperProgram(), cell).solved());
  cell.max_samples = n / 2;
  EXPECT_EQ(task::runWeldJob(*chain_, task::paperProgram(), cell).result.where, "cell.max_samples");
}

TEST_F(WeldJob, AnUnreachablePointStillReportsEveryFrameAndErratum) {
  task::WeldCell far = task::defaultWeldCell();
  far.placement.p = KDL::Vector(3, 0, 0);
  const task::WeldResult r = task::runWeldJob(*chain_, task::paperProgram(), far);
  EXPECT_FALSE(r.result.ok());
  ASSERT_EQ(r.points.size(), 11u);
  for (const task::WeldPoint& p : r.points) {
    EXPECT_EQ(p.paper.errata.empty(), p.index <= 5) << "point " << p.index;
    EXPECT_EQ(p.q.rows(), 0u);
  }
  EXPECT_NE(r.result.message.find("point 11 (line "), std::string::npos) << r.result.message;
}

TEST_F(WeldJob, TheDefaultPlacementIsTheBestOfItsGridNeighbourhood) {
  // docs/welding.md's full grid (kuka-kdl weld --search-placement) picks the default; here
  // the grid around it, one step each way in X, Y, Z and A, must pick it too, with the same margins.
  task::PlacementGrid g;
  g.x_min = 700, g.x_max = 800, g.y_min = -1800, g.y_max = -1700, g.z_min = -900, g.z_max = -800;
  g.a_min = 30, g.a_max = 60;
  const task::PlacementSearchResult s =
      task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g);
  ASSERT_TRUE(s.found());
  EXPECT_TRUE(s.result.ok());
  EXPECT_EQ(s.evaluated, 81);
  const KDL::Frame expected = task::defaultWeldCell().placement;
  EXPECT_LT(test::translationError(s.placement, expected), 1e-9);
  EXPECT_LT(test::rotationError(s.placement, expected), 1e-9);
  EXPECT_NEAR(s.score, std::min(s.job.min_limit_margin_deg, s.job.min_abs_a5_deg), 1e-12);
  EXPECT_LE(s.job.max_reach_ratio, g.max_reach_ratio);
  // An impossible acceptance limit finds nothing.
  g.max_reach_ratio = 0.1;
  const task::PlacementSearchResult none =
      task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g);
  EXPECT_FALSE(none.found());
  EXPECT_EQ(none.result.outcome, core::Outcome::no_solution);
  g.step = 0;
  EXPECT_EQ(task::searchPlacement(*chain_, task::paperProgram(), task::defaultWeldCell(), g).result.where, "grid.step");
}

TEST(WeldJobKr6, TheSameProgramRunsOnTheKr6) {
  const RobotModel m = RobotModel::fromFile(test::urdfPath("kr6.urdf"));
  const task::WeldResult r =
      task::runWeldJob(m.chain("base_link", "flange"), task::paperProgram(), task::defaultWeldCell());
  EXPECT_TRUE(r.result.ok()) << r.result.message;
  EXPECT_EQ(r.points.size(), 11u);
}

TEST_F(WeldJob, ProgressIsToldAlongThePathAndAnExceptionStopsTheJob) {
  // Told between the moves, within them, and along the evaluation of the samples; an exception from the
  // callback (Python's Ctrl-C) stops the job where it is and comes out of runWeldJob.
  task::WeldCell cell = task::defaultWeldCell();
  cell.dt = 0.001;  // ~10^4 samples: calls within the moves and the evaluation too
  test::expectProgressAndStop(
      [&](const std::function<void(std::size_t, std::size_t)>& callback) {
        const task::WeldResult r = task::runWeldJob(*chain_, task::paperProgram(), cell, callback);
        EXPECT_TRUE(r.solved()) << r.result.message;
      },
      2 * 12 + 10000 / 256);
}

}  // namespace
}  // namespace kuka_kdl
