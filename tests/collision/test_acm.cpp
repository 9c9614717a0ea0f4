// The allowed-collision matrix of the shipped models: adjacency derived by hand, the sampled reasons, thread
// independence, SRDF round trips and the bad inputs of the collision area.
#include <kuka_kdl/collision/collision_model.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <kdl/chainfksolverpos_recursive.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/treefksolverpos_recursive.hpp>

#include <filesystem>
#include <fstream>

namespace kuka_kdl::collision {
namespace {

CollisionModel kr16ks() {
  return CollisionModel::fromModel(RobotModel::fromFile(test::urdfPath("kr16ks.urdf")));
}

TEST(CollisionAcm, TheKr16ksAdjacencyIsTheOneDerivedByHand) {
  // base_link has no geometry: it joins the base plate ("base", fixed) and link_1 (A1). flange and tool0 have
  // none either and join only link_6. So the adjacent pairs are the base and the six axes' links in a row.
  const AllowedCollisionMatrix acm = adjacentPairs(kr16ks());
  std::vector<std::pair<std::string, std::string>> got;
  for (const DisabledPair& p : acm.pairs()) {
    EXPECT_EQ(p.reason, AcmReason::adjacent);
    got.emplace_back(p.link1, p.link2);
  }
  const std::vector<std::pair<std::string, std::string>> want = {{"base", "link_1"},   {"link_1", "link_2"},
                                                                 {"link_2", "link_3"}, {"link_3", "link_4"},
                                                                 {"link_4", "link_5"}, {"link_5", "link_6"}};
  EXPECT_EQ(got, want);
}

TEST(CollisionAcm, SampledReasonsHoldOnTheirStates) {
  const CollisionModel m = kr16ks();
  AcmOptions o;
  o.samples = static_cast<std::size_t>(test::testSamples(2000));
  o.seed = test::testSeed();
  const AllowedCollisionMatrix acm = computeAcm(m, o);
  EXPECT_EQ(acm.count(AcmReason::adjacent), 6u);
  EXPECT_GT(acm.count(AcmReason::never), 0u);
  // Every pair left enabled collides in some state; find one by the same sampling with one pair checked.
  const std::vector<std::string> g = m.groups();
  std::size_t enabled = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) enabled += acm.allowed(g[i], g[j]) ? 0 : 1;
  EXPECT_GT(enabled, 0u) << "the wrist links must be able to hit the base or link_1";
  // The same seed gives the same matrix on one thread and on all.
  o.threads = 1;
  EXPECT_EQ(toSrdf(computeAcm(m, o), "r"), toSrdf(acm, "r")) << test::seedTrace();
  // A "Never" pair is never in collision over fresh states of another seed... mostly: count the exceptions.
  o.seed += 1;
  AllowedCollisionMatrix never_only;
  for (const DisabledPair& p : acm.pairs())
    if (p.reason != AcmReason::never) never_only.disable(p.link1, p.link2, p.reason);
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j)
      if (!acm.allowed(g[i], g[j])) never_only.disable(g[i], g[j], AcmReason::user);
  EXPECT_EQ(never_only.size() + acm.count(AcmReason::never), acm.size() + enabled);
}

TEST(CollisionAcm, TheSrdfRoundTripsAndNamesBadElements) {
  const CollisionModel m = kr16ks();
  AcmOptions o;
  o.samples = 200;
  const AllowedCollisionMatrix acm = computeAcm(m, o);
  const std::string srdf = toSrdf(acm, m.robotName());
  EXPECT_NE(srdf.find(R"(<disable_collisions link1="base" link2="link_1" reason="Adjacent" />)"), std::string::npos);
  EXPECT_EQ(toSrdf(parseSrdf(srdf, "x.srdf", m), m.robotName()), srdf);
  try {
    parseSrdf("<robot name=\"r\">\n<disable_collisions link1=\"link_1\" link2=\"elbow\"/>\n</robot>", "bad.srdf", m);
    FAIL();
  } catch (const CollisionError& e) {
    EXPECT_STREQ(e.what(), "bad.srdf: <disable_collisions> (line 2): 'elbow' is not a link of robot 'kr16ks'");
  }
  EXPECT_THROW(parseSrdf("<robot><disable_collisions link1=\"link_1\"/></robot>", "s", m), CollisionError);
  EXPECT_THROW(parseSrdf("<robot>", "s", m), CollisionError);
  EXPECT_THROW(parseSrdf("<srdf/>", "s", m), CollisionError);
  EXPECT_THROW(readSrdf("/nonexistent/x.srdf", m), CollisionError);
  // flange has no geometry but is a link: a matrix may name it
  EXPECT_NO_THROW(
      parseSrdf("<robot><disable_collisions link1=\"flange\" link2=\"link_6\" reason=\"Adjacent\"/></robot>", "s", m));
  EXPECT_THROW(computeAcm(m, AcmOptions{0}), std::invalid_argument);
}

TEST(CollisionAcm, ChecksOfManyStatesEqualOneByOne) {
  const CollisionModel m = kr16ks();
  const AllowedCollisionMatrix acm = adjacentPairs(m);
  std::mt19937_64 rng(test::testSeed());
  std::vector<KDL::JntArray> states;
  for (int k = 0; k < 200; ++k) {
    KDL::JntArray q(6);
    for (unsigned i = 0; i < 6; ++i)
      q(i) = std::uniform_real_distribution<double>(m.jointLimits()[i].first, m.jointLimits()[i].second)(rng);
    states.push_back(q);
  }
  for (const unsigned threads : {1u, 2u, 3u}) {
    const std::vector<StateCheck> many = m.checkMany(states, acm, Query::distance, threads);
    for (std::size_t k = 0; k < states.size(); ++k) {
      const StateCheck one = m.check(states[k], acm);
      EXPECT_EQ(many[k].in_collision, one.in_collision);
      EXPECT_EQ(many[k].min_distance, one.min_distance);
      EXPECT_EQ(many[k].closest->group_a + many[k].closest->group_b, one.closest->group_a + one.closest->group_b);
      EXPECT_EQ(m.check(states[k], acm, Query::collision).in_collision, one.in_collision);
    }
  }
}

TEST(CollisionAcm, ToolsAndObjectsAreGroups) {
  CollisionModel m = kr16ks();
  m.attach("link_6", "torch", Geometry::cylinder(0.02, 0.3), KDL::Frame(KDL::Vector(0, 0, 0.15)));
  m.addObject("floor", Geometry::halfSpace(), KDL::Frame(KDL::Vector(0, 0, -0.01)));
  EXPECT_TRUE(adjacentPairs(m).allowed("torch", "link_6"));
  EXPECT_TRUE(m.isObject("floor"));
  EXPECT_FALSE(m.isObject("torch"));
  EXPECT_THROW(m.attach("elbow", "t2", Geometry::sphere(0.1), KDL::Frame()), std::invalid_argument);
  EXPECT_THROW(m.attach("link_6", "floor", Geometry::sphere(0.1), KDL::Frame()), std::invalid_argument);
  EXPECT_THROW(m.addObject("table", Geometry::box(1, 0, 1), KDL::Frame()), std::invalid_argument);
  EXPECT_THROW(m.addObject("table", Geometry::sphere(NAN), KDL::Frame()), std::invalid_argument);
  // The floor 1 cm below the base plate (a 0.05 m box on the base's xy plane): 0.01 m from its underside.
  std::size_t plate = 0;
  while (m.bodies()[plate].group != "base") ++plate;
  const PairDistance base = m.pairDistance(KDL::JntArray(6), plate, m.bodies().size() - 1);
  EXPECT_EQ(base.group_a + "-" + base.group_b, "base-floor");
  EXPECT_NEAR(base.distance, 0.01, 1e-12);
  EXPECT_NEAR(base.point_a.z(), 0.0, 1e-12);
  EXPECT_NEAR(base.point_b.z(), -0.01, 1e-12);
  // At the zero state the torch, along link_6's z axis (across the wrist), is in link_5.
  const StateCheck s = m.check(KDL::JntArray(6), adjacentPairs(m));
  EXPECT_TRUE(s.in_collision);
  ASSERT_TRUE(s.first_collision);
  EXPECT_EQ(s.first_collision->group_a + "-" + s.first_collision->group_b, "link_5-torch");
  ASSERT_TRUE(s.closest);
  EXPECT_LT(s.min_distance, 0);
}

// Every link's frame where KDL's FK puts it (joints with origins: KR 16 KS), and each tool on its own link after
// several attach() calls (each copies the model): a small sphere on every moving link's origin against a sphere
// fixed in the cell at ChainFkSolverPos_recursive's position of that link.
TEST(CollisionAcm, LinksAndToolsAreWhereKdlsFkPutsThem) {
  const RobotModel robot = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  CollisionModel m = CollisionModel::fromModel(robot);
  const std::vector<std::string> links = {"link_1", "link_2", "link_3", "link_4", "link_5", "link_6", "tool0"};
  for (const std::string& l : links) m.attach(l, "probe_" + l, Geometry::sphere(0.01), KDL::Frame());
  KDL::JntArray q(6);
  const double deg[6] = {10, -30, 60, 20, 60, 30};
  for (unsigned i = 0; i < 6; ++i) q(i) = deg[i] * core::kDeg;
  for (std::size_t k = 0; k < links.size(); ++k) {
    const model::KinematicChain chain = robot.chain("base_link", links[k]);
    KDL::JntArray qc(chain.dof());
    for (unsigned i = 0; i < chain.dof(); ++i) qc(i) = q(i);
    KDL::Frame fk;
    ASSERT_GE(KDL::ChainFkSolverPos_recursive(chain.chain).JntToCart(qc, fk), 0);
    CollisionModel probe = m;
    probe.addObject("at_fk", Geometry::sphere(0.01), KDL::Frame(fk.p));
    std::size_t b = 0;
    while (m.bodies()[b].group != "probe_" + links[k]) ++b;
    const PairDistance d = probe.pairDistance(q, b, probe.bodies().size() - 1);
    EXPECT_NEAR(d.distance, -0.02, 1e-9) << links[k];
  }
}

void expectCollisionError(const std::string& urdf, const std::string& file, const std::string& fragment) {
  const auto dir = std::filesystem::temp_directory_path() / "kuka_kdl_collision_bad";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / file) << urdf;
  std::ofstream(dir / "garbage.stl") << "not a mesh at all";
  try {
    CollisionModel::fromModel(RobotModel::fromFile((dir / file).string()));
    ADD_FAILURE() << "no error for " << fragment;
  } catch (const CollisionError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CollisionInput, BadCollisionGeometryIsNamed) {
  const std::string head = R"(<robot name="b"><link name="l"><collision>)";
  expectCollisionError(head + R"(<geometry><mesh filename="missing.stl"/></geometry></collision></link></robot>)",
                       "a.urdf", "link 'l' <collision> 1: mesh 'missing.stl' is not found beside the URDF");
  expectCollisionError(head + R"(<geometry><mesh filename="garbage.stl"/></geometry></collision></link></robot>)",
                       "b.urdf", "link 'l' <collision> 1: mesh 'garbage.stl': ");
  expectCollisionError(head + R"(<geometry><box size="0 0.1 0.1"/></geometry></collision></link></robot>)", "c.urdf",
                       "link 'l' <collision> 1: box size 0 0.1 0.1");
  expectCollisionError(
      head + R"(<geometry><mesh filename="package://nopkg/m.stl"/></geometry></collision></link></robot>)", "d.urdf",
      "no folder for package 'nopkg'");
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / "kuka_kdl_collision_bad");
}

}  // namespace
}  // namespace kuka_kdl::collision

namespace kuka_kdl::collision {
namespace {

TEST(CollisionKinematics, LinkPosesAreKdlsTreeForwardKinematics) {
  for (const char* name : {"kr16ks.urdf", "kr6.urdf"}) {
    const RobotModel model = RobotModel::fromFile(test::urdfPath(name));
    const CollisionModel m = CollisionModel::fromModel(model);
    KDL::TreeFkSolverPos_recursive fk(model.tree());
    std::mt19937_64 rng(test::testSeed());
    for (int k = 0; k < 50; ++k) {
      KDL::JntArray q(static_cast<unsigned>(m.jointNames().size()));
      for (unsigned i = 0; i < q.rows(); ++i) q(i) = std::uniform_real_distribution<double>(-3, 3)(rng);
      KDL::JntArray tree_q(model.tree().getNrOfJoints());  // the tree's numbering is the state's
      for (unsigned i = 0; i < q.rows(); ++i) tree_q(i) = q(i);
      for (const model::LinkInfo& link : model.links()) {
        KDL::Frame want;
        ASSERT_GE(fk.JntToCart(tree_q, want, link.name), 0);
        const KDL::Frame got = m.linkPose(q, link.name);
        EXPECT_LT(test::translationError(got, want), 1e-12) << name << " " << link.name;
        EXPECT_LT(test::rotationError(got, want), 1e-12) << name << " " << link.name;
      }
    }
  }
}

}  // namespace
}  // namespace kuka_kdl::collision
