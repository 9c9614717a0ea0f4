// The trajectory study: the path is followed exactly, velocities by J⁻¹ agree with differentiated IK
// positions, RNE and Lagrange–Euler agree along it, the default path respects the speed limits, and
// the resolved-rate control converges.
#include <kuka_kdl/task/assumptions.hpp>
#include <kuka_kdl/task/trajectory_report.hpp>
#include <kuka_kdl/task/trajectory_study.hpp>

#include "support/test_support.hpp"
#include "task/progress_probe.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <stdexcept>

namespace kuka_kdl {
namespace {

class Study : public ::testing::TestWithParam<std::string> {};

TEST_P(Study, DefaultObliquePath) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath(GetParam() + ".urdf")).chain("base_link", "flange");
  const task::StudyOptions o;
  const task::StudyResult r = task::runTrajectoryStudy(kc, o);
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  ASSERT_GT(r.samples.size(), 2000u);
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const auto& s = r.samples[k];
    KDL::Frame f;
    fk.JntToCart(s.q, f);
    ASSERT_LT(test::translationError(f, s.desired), 1e-9) << k;
    ASSERT_LT(test::rotationError(f, s.desired), 1e-9) << k;
    if (k > 0 && k + 1 < r.samples.size()) {
      // q̇ = J⁻¹·ẋ against central differences of the IK positions: O(dt²) apart.
      const auto& a = r.samples[k - 1];
      const auto& b = r.samples[k + 1];
      for (unsigned i = 0; i < 6; ++i) ASSERT_NEAR(s.qd(i), (b.q(i) - a.q(i)) / (b.t - a.t), 1e-3) << k << " " << i;
    }
  }
  EXPECT_LT(r.max_rel_diff_le, 1e-10);
  for (unsigned i = 0; i < 6; ++i) EXPECT_LT(r.max_abs_qd[i], r.velocity_limit[i]) << r.joint_names[i];
  EXPECT_GT(r.max_abs_qd[0], 0.7 * r.velocity_limit[0]);  // close to the shoulder singularity
  EXPECT_LT(r.min_manipulability, 0.06);
  EXPECT_NEAR(r.samples.front().control_error, o.initial_error, 1e-6);
  EXPECT_LT(r.final_control_error, 1e-4);
  // Gravity dominates A2: its largest torque is the largest of all.
  EXPECT_EQ(std::max_element(r.max_abs_tau.begin(), r.max_abs_tau.end()) - r.max_abs_tau.begin(), 1);
}

INSTANTIATE_TEST_SUITE_P(Models, Study, ::testing::Values("kr16ks", "kr6"));

TEST(StudyAssumptions, TheShippedModelsEffortLimitsAndTheDefaultPayloadAreAssumed) {
  EXPECT_TRUE(task::effortLimitsAssumed("kr16ks"));
  EXPECT_TRUE(task::effortLimitsAssumed("kr6"));
  for (const char* other : {"", "kr16", "KR6", "kuka_kr6r900_2", "kr6 "})
    EXPECT_FALSE(task::effortLimitsAssumed(other));
  EXPECT_EQ(task::effortLimitsAssumption("abb_irb2400"), "");
  EXPECT_NE(task::effortLimitsAssumption("kr6").find("urdf/README.md"), std::string::npos);
  EXPECT_NE(task::accelerationLimitsAssumption(0.5).find("speed limit / 0.5 s"), std::string::npos);
  EXPECT_EQ(task::payloadAssumption(0, KDL::Vector::Zero(), "the flange frame", "nothing"), "");

  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "flange");
  task::StudyOptions o;
  o.dt = 0.02;
  const task::StudyResult r = task::runTrajectoryStudy(kc, o);
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  for (unsigned i = 0; i < 6; ++i) EXPECT_EQ(r.effort_limit[i], kc.joints[i].limits.effort);
  const auto json = [&](const std::string& robot, const task::StudyOptions& opt) {
    return nlohmann::json::parse(task::trajectoryJson({"m.urdf", robot, "base_link", "flange"}, opt, r, "t.csv"));
  };
  const auto j = json("kr6", o);
  EXPECT_EQ(j["effort_limit"][1].get<double>(), 1300.0);  // urdf/README.md
  ASSERT_EQ(j["assumed"].size(), 2u) << j["assumed"];
  EXPECT_EQ(j["assumed"]["effort_limits"], task::effortLimitsAssumption("kr6"));
  EXPECT_NE(j["assumed"]["payload"].get<std::string>().find("16 kg at (0, 0, 0.1) m"), std::string::npos);
  // Another robot's limits are its own; a payload other than the default (mass or centre) is the user's.
  task::StudyOptions own = o;
  own.payload_cog = KDL::Vector(0, 0, 0.2);
  EXPECT_EQ(json("abb_irb2400", own)["assumed"], nlohmann::json::object());
  own = o;
  own.payload = 5;
  EXPECT_EQ(json("kr6", own)["assumed"].size(), 1u);
  EXPECT_TRUE(task::trajectoryAssumptions({"", "kr6", "", ""}, own).payload.empty());
  const auto entries = task::trajectoryAssumptions({"", "kr6", "", ""}, o).entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].first, "effort_limits");
  EXPECT_EQ(entries[1].first, "payload");
}

TEST(StudyErrors, UnreachablePathAndBadOptions) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "flange");
  task::StudyOptions o;
  o.to = KDL::Vector(3, 0, 1);
  const task::StudyResult r = task::runTrajectoryStudy(kc, o);
  EXPECT_FALSE(r.result.ok());
  EXPECT_EQ(r.result.outcome, core::Outcome::no_solution);
  EXPECT_EQ(r.result.where.rfind("sample ", 0), 0u) << r.result.where;
  EXPECT_NE(r.result.message.find("out of reach"), std::string::npos) << r.result.message;
  o = task::StudyOptions();
  o.speed = 0;
  EXPECT_FALSE(task::runTrajectoryStudy(kc, o).result.ok());
  EXPECT_EQ(task::runTrajectoryStudy(kc, o).result.where, "options.path");
  EXPECT_EQ(task::validateStudyOptions(o).outcome, core::Outcome::invalid_input);
  EXPECT_TRUE(task::validateStudyOptions(task::StudyOptions()).ok());
  o = task::StudyOptions();
  o.dt = 1e-12;  // 10^12 samples
  EXPECT_EQ(task::validateStudyOptions(o).where, "options.max_samples");
  o.dt = 10;  // 2 samples
  EXPECT_EQ(task::validateStudyOptions(o).where, "options.dt");
  o = task::StudyOptions();
  o.payload = -1;
  EXPECT_EQ(task::validateStudyOptions(o).where, "options.payload");
  const KinematicChain short_chain = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "link_3");
  EXPECT_FALSE(task::runTrajectoryStudy(short_chain).result.ok());
  EXPECT_EQ(task::runTrajectoryStudy(short_chain).result.where, "chain");
}

TEST(StudyProgress, ToldAlongEveryStageAndStoppedByAnException) {
  // The samples count once in each stage (IK, torques, control): a callback every 256 of them; one that
  // throws stops the study at once (Python's Ctrl-C), in whichever stage it is.
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "flange");
  std::size_t samples = 0;
  test::expectProgressAndStop(
      [&](const std::function<void(std::size_t, std::size_t)>& callback) {
        task::StudyOptions o;
        o.progress = callback;
        samples = task::runTrajectoryStudy(kc, o).samples.size();
      },
      3 * 2000 / 256);
  EXPECT_GT(samples, 2000u);
}

TEST(StudyErrors, TooManySamplesAreRefusedAtOnceWithTheEstimate) {
  // Issue 23: dt = 3 µs (2 million samples) took 4.4 GB; the allowed 10 million would have needed ~22 GB.
  // The cap (StudyOptions::max_samples) is checked before any work, the message with the estimate.
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "flange");
  task::StudyOptions o;
  o.dt = 0.000003;
  // "At once" without a clock: any report before the study's last one would throw out of it.
  o.progress = [](std::size_t done, std::size_t total) {
    if (done != total) throw std::logic_error("work began");
  };
  const task::StudyResult r = task::runTrajectoryStudy(kc, o);
  EXPECT_EQ(r.result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(r.result.where, "options.max_samples");
  EXPECT_TRUE(r.samples.empty());
  for (const char* part : {"1.99e+06 samples", " GB and ", "the cap is 800000", "max_samples", "--max-samples N"})
    EXPECT_NE(r.result.message.find(part), std::string::npos) << part << " in: " << r.result.message;
  // The cap at the exact count of a path lets it run, one below refuses it.
  o = task::StudyOptions();
  o.dt = 0.02;
  const std::size_t n = task::runTrajectoryStudy(kc, o).samples.size();
  ASSERT_GT(n, 2u);
  o.max_samples = n;
  EXPECT_TRUE(task::validateStudyOptions(o).ok());
  o.max_samples = n - 1;
  EXPECT_EQ(task::validateStudyOptions(o).where, "options.max_samples");
}

}  // namespace
}  // namespace kuka_kdl
