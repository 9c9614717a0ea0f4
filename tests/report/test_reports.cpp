// kuka_kdl::report: the results of `kuka-kdl fk`, `dynamics` and `inertia` equal KDL's and the models',
// their JSON holds the documented fields in order, their text the documented lines, bad inputs an
// outcome (the CLI's byte-for-byte output is the snapshot's, tools/scripts/cli_snapshot.py).
#include "support/test_support.hpp"

#include <kuka_kdl/report/dynamics_report.hpp>
#include <kuka_kdl/report/fk_report.hpp>
#include <kuka_kdl/report/inertia_report.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace kuka_kdl {
namespace {

using json = nlohmann::ordered_json;  // the order of the fields is part of the format

std::vector<std::string> keys(const json& j) {
  std::vector<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.push_back(it.key());
  return k;
}

const task::ReportHeader kHeader{"kr16ks.urdf", "kr16ks", "base_link", "tool0"};

TEST(FkReport, TheFrameIsKdlsAndTheJsonHoldsItThreeWays) {
  const KinematicChain kc = test::chainOf("kr16ks");
  KDL::JntArray q(6);
  for (unsigned i = 0; i < 6; ++i) q(i) = 0.1 * (i + 1);
  const report::FkResult fk = report::forwardKinematics(kc, q);
  ASSERT_TRUE(fk.result.ok()) << fk.result.message;
  EXPECT_TRUE(KDL::Equal(fk.frame, test::fk(kc.chain, q), 1e-15));
  EXPECT_TRUE(fk.joints_outside_limits.empty());
  const json j = json::parse(report::fkJson(kHeader, kc, fk));
  EXPECT_EQ(keys(j), (std::vector<std::string>{"model", "robot", "base", "tip", "joint_names", "q", "in_limits",
                                               "joints_outside_limits", "frame", "position", "quaternion", "rpy",
                                               "kuka_xyzabc"}));
  EXPECT_EQ(j["model"], "kr16ks.urdf");
  EXPECT_EQ(j["frame"][0][3].get<double>(), fk.frame.p.x());
  EXPECT_EQ(j["position"][2].get<double>(), fk.frame.p.z());
  EXPECT_NEAR(j["kuka_xyzabc"]["x"].get<double>(), 1000 * fk.frame.p.x(), 1e-9);
  const std::string text = report::fkText(kHeader, kc, fk);
  EXPECT_EQ(text.rfind("model      kr16ks.urdf (robot 'kr16ks')\nchain      base_link -> tool0, 6 joints\n", 0), 0u)
      << text;
  EXPECT_NE(text.find("\nKUKA       X "), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
}

TEST(FkReport, JointsOutsideTheirLimitsAreNamedAndBadInputIsAnOutcome) {
  const KinematicChain kc = test::chainOf("kr16ks");
  KDL::JntArray q(6);
  q(1) = 10;  // rad: far beyond a2's limits
  const report::FkResult fk = report::forwardKinematics(kc, q);
  ASSERT_TRUE(fk.result.ok());
  EXPECT_EQ(fk.joints_outside_limits, std::vector<std::string>{kc.joints[1].name});
  EXPECT_EQ(json::parse(report::fkJson(kHeader, kc, fk))["in_limits"], false);
  const report::FkResult bad = report::forwardKinematics(kc, KDL::JntArray(5));
  EXPECT_EQ(bad.result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(bad.result.where, "q");
}

report::DynamicsInput state(unsigned n, double scale) {
  report::DynamicsInput in{KDL::JntArray(n), KDL::JntArray(n), KDL::JntArray(n)};
  for (unsigned i = 0; i < n; ++i) {
    in.q(i) = 0.2 * i - 0.3;
    in.qd(i) = scale * 0.1 * (i + 1);
    in.qdd(i) = scale * 0.05 * (6.0 - i);
  }
  in.payload = KDL::RigidBodyInertia(5, KDL::Vector(0, 0, 0.1));
  return in;
}

TEST(DynamicsReport, RneEqualsLagrangeEulerAndTheJsonHoldsEveryTerm) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "flange");
  const report::DynamicsResult r = report::computeDynamics(kc, state(6, 1));
  ASSERT_TRUE(r.result.ok()) << r.result.message;
  EXPECT_LT(r.max_rel_diff, 1e-9);
  EXPECT_EQ(r.payload_kg, 5);
  EXPECT_EQ(r.mass_matrix.rows(), 6);
  const json j = json::parse(report::dynamicsJson(kHeader, kc, r));
  EXPECT_EQ(keys(j),
            (std::vector<std::string>{"model", "robot", "base", "tip", "joint_names", "payload_kg", "tau_rne",
                                      "tau_lagrange", "max_rel_diff", "mass_matrix", "coriolis", "gravity", "kdl"}));
  for (unsigned i = 0; i < 6; ++i) {
    EXPECT_EQ(j["tau_rne"][i].get<double>(), r.tau_rne(i));
    EXPECT_EQ(j["mass_matrix"][i][5 - i].get<double>(), r.mass_matrix(i, 5 - i));
  }
  const std::string text = report::dynamicsText(kc, r);
  EXPECT_EQ(text.rfind("joint    tau RNE [Nm]   tau L-E [Nm]       coriolis        gravity\n", 0), 0u) << text;
  EXPECT_NE(text.find("\nmax relative difference RNE vs Lagrange-Euler: "), std::string::npos);
}

TEST(DynamicsReport, TermsThatAreNotFiniteAndBadStatesAreOutcomes) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr6.urdf")).chain("base_link", "flange");
  const report::DynamicsResult huge = report::computeDynamics(kc, state(6, 1e200));
  EXPECT_EQ(huge.result.outcome, core::Outcome::no_solution);
  EXPECT_EQ(huge.result.message.rfind("joint '", 0), 0u) << huge.result.message;
  EXPECT_NE(huge.result.message.find("(the inputs are too large)"), std::string::npos);
  const report::DynamicsResult bad = report::computeDynamics(kc, state(5, 1));
  EXPECT_EQ(bad.result.outcome, core::Outcome::invalid_input);
  EXPECT_EQ(bad.result.where, "q");
}

TEST(InertiaReport, EveryLinkOfTheSolidModelIsPhysicalAndReported) {
  const mass::SolidModel model = mass::SolidModel::fromFile(test::urdfPath("solids/kr6.json"));
  const std::vector<report::LinkInertia> links = report::linkInertias(model);
  ASSERT_EQ(links.size(), model.links.size());
  double total = 0;
  for (const report::LinkInertia& l : links) {
    EXPECT_TRUE(l.physical) << l.name;
    EXPECT_LE(l.principal_moments(0), l.principal_moments(2)) << l.name;
    total += l.properties.mass;
  }
  EXPECT_NEAR(total, model.sumOfLinkMasses(), 1e-12);
  const report::InertiaReportInputs files{"kr6.urdf", "solids/kr6.json"};
  const json j = json::parse(report::inertiaJson(files, model, {"", {"link_2"}}));
  EXPECT_EQ(keys(j),
            (std::vector<std::string>{"urdf", "solids", "total_mass", "published_total_mass", "links", "changed"}));
  EXPECT_EQ(j["links"].size(), links.size());
  EXPECT_EQ(j["links"][0]["mass"].get<double>(), links[0].properties.mass);
  EXPECT_EQ(j["changed"], json::array({"link_2"}));
  const std::string text = report::inertiaText(files, model);
  EXPECT_EQ(text.rfind("solid model solids/kr6.json -> kr6.urdf\n", 0), 0u) << text;
  EXPECT_NE(text.find("\ntotal        "), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), static_cast<long>(links.size()) + 3);
}

}  // namespace
}  // namespace kuka_kdl
