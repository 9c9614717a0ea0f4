// Stage 6 of the weld job: the default job is collision-free with its clearance reported; a path through an
// object, a torch mounted the wrong way round (into the forearm) and bad cell declarations are found with the
// right pair, sample and move.
#include "support/test_support.hpp"

#include <kuka_kdl/task/placement_search.hpp>
#include <kuka_kdl/task/weld_job.hpp>
#include <kuka_kdl/task/weld_stages.hpp>

#include <gtest/gtest.h>

namespace kuka_kdl {
namespace {

struct Kr16 {
  RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  KinematicChain chain = model.chain("base_link", "flange");
  task::WeldCell cell() const {
    task::WeldCell c = task::defaultWeldCell();
    c.collision = std::make_shared<collision::CollisionModel>(collision::CollisionModel::fromModel(model));
    return c;
  }
};

const Kr16& kr16() {
  static const Kr16 k;  // NOLINT
  return k;
}

// The paper program with \p from replaced by \p to (each must occur).
task::WeldProgram edited(const std::string& from, const std::string& to) {
  std::string text = task::paperProgramText();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return task::parseProgram(text, "edited.weld");
}

TEST(WeldCollisions, TheDefaultJobIsCollisionFreeWithItsClearance) {
  const task::WeldResult r = task::runWeldJob(kr16().chain, task::paperProgram(), kr16().cell());
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  const task::PathCollisions& c = r.collisions;
  EXPECT_TRUE(c.checked);
  EXPECT_EQ(c.samples, r.samples.size());
  EXPECT_EQ(c.colliding, 0u);
  EXPECT_FALSE(c.first);
  ASSERT_TRUE(c.clearance);
  EXPECT_GT(c.clearance->distance, 0.01);
  EXPECT_EQ(c.objects, (std::vector<std::string>{"floor", "table", "fixture"}));
  EXPECT_EQ(c.tool, (std::vector<std::string>{"torch_body", "torch_neck"}));
  // Without the collision model nothing is checked, and everything else is the same.
  const task::WeldResult plain = task::runWeldJob(kr16().chain, task::paperProgram(), task::defaultWeldCell());
  EXPECT_FALSE(plain.collisions.checked);
  EXPECT_EQ(plain.samples.size(), r.samples.size());
  EXPECT_EQ(plain.min_limit_margin_deg, r.min_limit_margin_deg);
}

TEST(WeldCollisions, APathThroughAnObjectIsFoundOnItsMove) {
  // A 10 cm block around point 3, the end of the first seam (LIN P2 -> P3, move 3).
  const task::WeldProgram p =
      edited("object: fixture", "object: block box 0.1 0.1 0.1 frame=workpiece x=-0.109 y=0.87 z=0.8\nobject: fixture");
  const task::WeldResult r = task::runWeldJob(kr16().chain, p, kr16().cell());
  EXPECT_EQ(r.result.outcome, core::Outcome::limits_exceeded) << r.result.message;
  ASSERT_TRUE(r.collisions.first);
  const task::PathContact& c = *r.collisions.first;
  EXPECT_EQ(c.group_a, "block");
  EXPECT_EQ(c.group_b.rfind("torch_", 0), 0u) << c.group_b;
  EXPECT_EQ(c.segment, 2);  // move 3
  const task::WeldSegment& move = r.segments[2];
  EXPECT_EQ(move.from, 2);
  EXPECT_EQ(move.to, 3);
  EXPECT_EQ(r.samples[c.sample].segment, 2);
  EXPECT_GE(c.t, move.start_time);
  ASSERT_FALSE(r.violations.empty());
  EXPECT_EQ(r.violations.back().rfind("collision: block - torch_", 0), 0u) << r.violations.back();
  EXPECT_LT(r.collisions.clearance->distance, 0);
  // The sample before the first collision is free, the first one is not.
  ASSERT_GT(c.sample, 0u);
}

TEST(WeldCollisions, ATorchMountedBackwardsRunsIntoTheForearm) {
  // The torch body declared along -x of the flange, 1 m long: through the wrist into link 3 at HOME.
  const task::WeldProgram p = edited("tool_shape: torch_body cylinder 0.025 0.30 x=0.15 b=90",
                                     "tool_shape: torch_body cylinder 0.025 1.0 x=-0.5 b=90");
  const task::WeldResult r = task::runWeldJob(kr16().chain, p, kr16().cell());
  ASSERT_TRUE(r.collisions.first) << r.result.message;
  EXPECT_EQ(r.collisions.first->sample, 0u);
  EXPECT_EQ(r.collisions.first->group_a, "link_3");
  EXPECT_EQ(r.collisions.first->group_b, "torch_body");
  EXPECT_EQ(r.collisions.colliding, r.samples.size());
}

TEST(WeldCollisions, ThePlacementSearchRejectsPlacementsThatCollide) {
  // A 0.3 m block fixed in the robot's frame where the default placement puts the seams.
  const task::WeldProgram p =
      edited("object: fixture", "object: block box 0.3 0.3 0.3 x=0.05 y=-1.2 z=-0.05\nobject: fixture");
  task::PlacementGrid g;
  g.step = 200;
  g.a_step = 45;
  const task::PlacementSearchResult with = task::searchPlacement(kr16().chain, p, kr16().cell(), g);
  const task::PlacementSearchResult without = task::searchPlacement(kr16().chain, p, task::defaultWeldCell(), g);
  ASSERT_TRUE(with.found()) << with.result.message;
  ASSERT_TRUE(without.found());
  const auto count = [](const task::PlacementSearchResult& s, const std::string& why) {
    for (const auto& [name, n] : s.rejected)
      if (name == why) return n;
    return -1L;
  };
  EXPECT_GT(count(with, "collision"), 0);
  EXPECT_EQ(count(without, "collision"), 0);
  for (const task::PlacementSearchResult* s : {&with, &without}) {
    long sum = s->accepted;
    for (const auto& [name, n] : s->rejected) sum += n;
    EXPECT_EQ(sum, s->evaluated);
  }
  EXPECT_EQ(with.accepted + count(with, "collision"), without.accepted);
  EXPECT_FALSE(with.job.collisions.first);
  EXPECT_TRUE(with.job.collisions.checked);
  EXPECT_LE(with.score, without.score);
  // Without the collision model the best placement drives the torch through the block.
  task::WeldCell c = kr16().cell();
  c.placement = without.placement;
  EXPECT_TRUE(task::runWeldJob(kr16().chain, p, c).collisions.first);
}

TEST(WeldCollisions, BadCellDeclarationsAreNamed) {
  task::WeldResult r = task::runWeldJob(
      kr16().chain, edited("object: fixture", "allow_collision: floor elbow\nobject: fixture"), kr16().cell());
  EXPECT_EQ(r.result.outcome, core::Outcome::invalid_input);
  EXPECT_NE(r.result.message.find("'elbow'"), std::string::npos) << r.result.message;
  r = task::runWeldJob(kr16().chain, edited("object: fixture", "object: m mesh missing.stl\nobject: fixture"),
                       kr16().cell());
  EXPECT_EQ(r.result.outcome, core::Outcome::invalid_input);
  EXPECT_NE(r.result.message.find("missing.stl"), std::string::npos) << r.result.message;
  EXPECT_NE(r.result.where.find("edited.weld:"), std::string::npos) << r.result.where;
  r = task::runWeldJob(kr16().chain, edited("object: fixture", "object: link_2 sphere 0.1\nobject: fixture"),
                       kr16().cell());
  EXPECT_EQ(r.result.outcome, core::Outcome::invalid_input);
  for (const char* bad : {"object: t box 0 1 1", "object: t box 1 1", "object: t cone 1",
                          "object: t sphere 1 frame=moon", "tool_shape: t half_space", "object: t sphere 1 q=1",
                          "object: t sphere 1 x=nan", "allow_collision: a", "object: floor sphere 1"})
    EXPECT_THROW(task::parseProgram(std::string(task::paperProgramText()) + bad + "\n", "bad.weld"), task::ProgramError)
        << bad;
}

}  // namespace
}  // namespace kuka_kdl
