// Our allowed-collision matrix of a third-party arm against the one its ROS-Industrial MoveIt configuration
// ships: the FANUC M-10iA of tests/data/third_party/collision (its collision meshes and the SRDF's disabled
// pairs, written by tools/scripts/write_collision_corpus.py; sources and findings in that folder's README.md).
// Both ways: every pair the SRDF disables is disabled by us for a compatible reason, and every pair we disable
// is in the SRDF, unless it is one of the documented differences below. The sampled verdicts are then checked
// on fresh states: a "Never" pair keeps a positive distance, a pair left enabled does collide.
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <random>

namespace kuka_kdl::collision {
namespace {

const char* const kArm = "fanuc_m10ia";

/// A pair on which our matrix and the shipped SRDF are known to differ, and why (verified, see README.md).
struct ExpectedDifference {
  std::string link1, link2;  ///< link1 < link2
  std::string srdf;          ///< the SRDF's reason, "" if the SRDF leaves the pair enabled
  std::string ours;          ///< our reason, "" if we leave the pair enabled
  std::string why;
};

// The M-10iA: none. All ten SRDF pairs come out the same (6 Adjacent, 4 Never) and we disable no other pair;
// the README's findings give the margins (the Never pairs' least distance, the enabled pairs' collision share).
const std::vector<ExpectedDifference> kExpectedDifferences = {};

std::string folder() {
  return test::dataPath(std::string("third_party/collision/") + kArm);
}

const CollisionModel& arm() {
  static const CollisionModel m = [] {
    MeshOptions o;
    o.ros_package_path = false;  // the meshes are beside the URDF; no package root may stand in for them
    return CollisionModel::fromModel(RobotModel::fromFile(folder() + "/" + kArm + ".urdf"), o);
  }();
  return m;
}

/// Our matrix with the Setup Assistant's default sampling density (10,000 states, as the SRDF was computed
/// with) and \p seed; computed once per seed.
const AllowedCollisionMatrix& ours(std::uint64_t seed) {
  static std::map<std::uint64_t, AllowedCollisionMatrix> cache;
  auto it = cache.find(seed);
  if (it == cache.end()) {
    AcmOptions o;
    o.samples = 10000;
    o.seed = seed;
    it = cache.emplace(seed, computeAcm(arm(), o)).first;
  }
  return it->second;
}

/// srdf_disabled.csv as a matrix (link1,link2,reason rows after the header), every link a group of the model
/// and every reason one of MoveIt's four.
AllowedCollisionMatrix shipped() {
  const std::vector<std::string> g = arm().groups();
  AllowedCollisionMatrix acm;
  const auto rows = test::readTable(folder() + "/srdf_disabled.csv");
  EXPECT_GE(rows.size(), 2u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    EXPECT_EQ(r.size(), 3u) << "row " << i;
    if (r.size() != 3) continue;
    EXPECT_NE(std::find(g.begin(), g.end(), r[0]), g.end()) << r[0] << " is not a link with collision geometry";
    EXPECT_NE(std::find(g.begin(), g.end(), r[1]), g.end()) << r[1] << " is not a link with collision geometry";
    EXPECT_NE(acmReasonFromString(r[2]), AcmReason::user) << "row " << i << ": reason " << r[2];
    EXPECT_FALSE(acm.allowed(r[0], r[1])) << "row " << i << ": pair listed twice";
    acm.disable(r[0], r[1], acmReasonFromString(r[2]));
  }
  return acm;
}

std::string reasonText(const AllowedCollisionMatrix& acm, const std::string& a, const std::string& b) {
  const auto r = acm.reason(a, b);
  return r ? toString(*r) : "";
}

/// Whether our reason for a pair agrees with the SRDF's: the same, or (for an SRDF "Never") "Adjacent", which
/// the Setup Assistant would have given first had its connection graph joined the two.
bool compatible(const std::string& srdf, const std::string& ours) {
  return srdf == ours || (srdf == "Never" && ours == "Adjacent");
}

/// The listed difference of pair (\p a, \p b), printed with its reason, or nullptr.
const ExpectedDifference* expected(const std::string& a, const std::string& b) {
  for (const ExpectedDifference& d : kExpectedDifferences)
    if (d.link1 == std::min(a, b) && d.link2 == std::max(a, b)) {
      std::printf("[   info   ] %s-%s: expected difference (SRDF %s, ours %s): %s\n", a.c_str(), b.c_str(),
                  d.srdf.empty() ? "enabled" : d.srdf.c_str(), d.ours.empty() ? "enabled" : d.ours.c_str(),
                  d.why.c_str());
      return &d;
    }
  return nullptr;
}

/// The matrix that disables every pair of groups but (\p a, \p b): a check of that pair alone.
AllowedCollisionMatrix onlyPair(const std::string& a, const std::string& b) {
  const std::vector<std::string> g = arm().groups();
  AllowedCollisionMatrix acm;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) acm.disable(g[i], g[j], AcmReason::user);
  acm.enable(a, b);
  return acm;
}

/// \p n fresh random states (uniform in the limits), of a seed other than the matrix's \p seed.
std::vector<KDL::JntArray> freshStates(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x5eedf00dULL);
  const auto& lim = arm().jointLimits();
  std::vector<KDL::JntArray> s(n, KDL::JntArray(static_cast<unsigned>(lim.size())));
  for (KDL::JntArray& q : s)
    for (unsigned i = 0; i < q.rows(); ++i)
      q(i) = std::uniform_real_distribution<double>(lim[i].first, lim[i].second)(rng);
  return s;
}

TEST(CollisionAcmThirdParty, TheArmHasItsSevenMeshedLinks) {
  const std::vector<std::string> want = {"base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6"};
  EXPECT_EQ(arm().groups(), want);
  EXPECT_EQ(arm().bodies().size(), want.size());
  EXPECT_TRUE(arm().linksWithoutCollision().empty());
  EXPECT_EQ(arm().jointNames().size(), 6u);
}

TEST(CollisionAcmThirdParty, EveryPairTheSrdfDisablesIsDisabledByUsOrExplained) {
  const std::uint64_t seed = test::testSeed();
  SCOPED_TRACE(test::seedTrace());
  const AllowedCollisionMatrix srdf = shipped();
  ASSERT_GT(srdf.count(AcmReason::adjacent), 0u);
  ASSERT_GT(srdf.count(AcmReason::never), 0u);
  std::size_t same = 0;
  for (const DisabledPair& p : srdf.pairs()) {
    const std::string theirs = toString(p.reason), mine = reasonText(ours(seed), p.link1, p.link2);
    const ExpectedDifference* d = expected(p.link1, p.link2);
    if (d != nullptr) {
      EXPECT_EQ(d->srdf, theirs) << p.link1 << "-" << p.link2 << ": the listed difference is stale";
      EXPECT_EQ(d->ours, mine) << p.link1 << "-" << p.link2 << ": the listed difference is stale";
      continue;
    }
    EXPECT_TRUE(compatible(theirs, mine)) << p.link1 << "-" << p.link2 << ": the SRDF says " << theirs << ", we say "
                                          << (mine.empty() ? "enabled" : mine);
    same += compatible(theirs, mine) ? 1 : 0;
  }
  std::printf("[   info   ] %s: %zu of the SRDF's %zu disabled pairs disabled by us for a compatible reason\n", kArm,
              same, srdf.size());
}

TEST(CollisionAcmThirdParty, EveryPairWeDisableIsInTheSrdfOrExplained) {
  const std::uint64_t seed = test::testSeed();
  SCOPED_TRACE(test::seedTrace());
  const AllowedCollisionMatrix srdf = shipped();
  for (const DisabledPair& p : ours(seed).pairs()) {
    if (srdf.allowed(p.link1, p.link2)) continue;  // compared in the test above
    const ExpectedDifference* d = expected(p.link1, p.link2);
    if (d != nullptr) {
      EXPECT_EQ(d->ours, toString(p.reason)) << p.link1 << "-" << p.link2 << ": the listed difference is stale";
      EXPECT_EQ(d->srdf, "") << p.link1 << "-" << p.link2 << ": the listed difference is stale";
      continue;
    }
    ADD_FAILURE() << p.link1 << "-" << p.link2 << ": we disable it (" << toString(p.reason)
                  << "), the SRDF leaves it enabled";
  }
  // A listed difference is stale too if neither side disables the pair or if the two reasons agree.
  for (const ExpectedDifference& d : kExpectedDifferences) {
    EXPECT_TRUE(srdf.allowed(d.link1, d.link2) || ours(seed).allowed(d.link1, d.link2)) << d.link1 << "-" << d.link2;
    EXPECT_FALSE(compatible(d.srdf, d.ours)) << d.link1 << "-" << d.link2 << ": not a difference";
  }
}

TEST(CollisionAcmThirdParty, TheSrdfsNeverPairsStayApartOnFreshStates) {
  // Independently of our sampling: over fresh states each pair the SRDF calls "Never" keeps a positive
  // distance (the README gives the margins: 10 mm and more).
  const std::uint64_t seed = test::testSeed();
  SCOPED_TRACE(test::seedTrace());
  const std::vector<KDL::JntArray> states = freshStates(static_cast<std::size_t>(test::testSamples(1000)), seed);
  for (const DisabledPair& p : shipped().pairs()) {
    if (p.reason != AcmReason::never) continue;
    double least = std::numeric_limits<double>::infinity();
    for (const StateCheck& c : arm().checkMany(states, onlyPair(p.link1, p.link2), Query::distance))
      least = std::min(least, c.min_distance);
    EXPECT_GT(least, 0.0) << p.link1 << "-" << p.link2;
    std::printf("[   info   ] %s-%s (Never): least distance %.4f m over %zu fresh states\n", p.link1.c_str(),
                p.link2.c_str(), least, states.size());
  }
}

TEST(CollisionAcmThirdParty, ThePairsTheSrdfLeavesEnabledDoCollide) {
  // The other side of the same check: a pair the SRDF leaves enabled is in collision in some fresh states, so
  // leaving it enabled (as we do) is right.
  const std::uint64_t seed = test::testSeed();
  SCOPED_TRACE(test::seedTrace());
  const AllowedCollisionMatrix srdf = shipped();
  // As many states as the matrix samples: a pair in collision in 1 % of the states has odds e^-100 of none.
  const std::vector<KDL::JntArray> states = freshStates(10000, seed);
  const std::vector<std::string> g = arm().groups();
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) {
      if (srdf.allowed(g[i], g[j])) continue;
      std::size_t hits = 0;
      for (const StateCheck& c : arm().checkMany(states, onlyPair(g[i], g[j]), Query::collision))
        hits += c.in_collision ? 1 : 0;
      EXPECT_GT(hits, 0u) << g[i] << "-" << g[j] << " never collides in " << states.size() << " fresh states";
      std::printf("[   info   ] %s-%s (enabled): in collision in %.2f%% of %zu fresh states\n", g[i].c_str(),
                  g[j].c_str(), 100.0 * static_cast<double>(hits) / static_cast<double>(states.size()), states.size());
    }
}

}  // namespace
}  // namespace kuka_kdl::collision
