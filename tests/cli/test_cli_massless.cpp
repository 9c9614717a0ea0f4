// Dynamics on a massless model (issue 27 part 6): `kuka-kdl dynamics` and `trajectory` say on stderr, one
// line, that the torques leave out links without mass (dynamics::masslessWarning), with the exit code and
// stdout of before; nothing for the shipped models. And the trajectory JSON's "assumed" object.
#include "cli_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

std::size_t countOf(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

class CliMassless : public test::ShellCliTest {
 protected:
  const std::string third_party_ = test::dataPath("third_party/kuka_kr6r900_2.urdf");
  static constexpr const char* kState = " --joints 0.1,-1.2,1.4,0.3,0.6,-0.2 --qd 1,1,1,1,1,1 --json";
  // A reachable short line for the 900 mm arm, few samples.
  static constexpr const char* kLine = " --from 0.5,-0.1,0.5 --to 0.5,0.1,0.5 --dt 0.01 --json --out ";
};

TEST_F(CliMassless, DynamicsOfAUrdfWithoutInertialsWarnsOnceAndPrintsTheZeros) {
  const test::ShellRun r = run("dynamics " + third_party_ + kState);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(countOf(r.err, "kuka-kdl dynamics: warning: "), 1u) << r.err;
  EXPECT_EQ(countOf(r.err, "\n"), 1u) << r.err;  // one line
  EXPECT_NE(r.err.find("no link that a joint moves has mass"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("inertia.kinematics_only"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // stdout is the JSON alone
  for (const auto& t : j["tau_rne"]) EXPECT_EQ(t.get<double>(), 0.0);
  // With a payload the torques are the payload's: still the warning.
  const test::ShellRun p = run("dynamics " + third_party_ + kState + " --payload 5");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(countOf(p.err, "kuka-kdl dynamics: warning: "), 1u) << p.err;
  const auto loaded = nlohmann::json::parse(p.out);
  double sum = 0;
  for (const auto& t : loaded["tau_rne"]) sum += std::abs(t.get<double>());
  EXPECT_GT(sum, 1.0);
}

TEST_F(CliMassless, TheShippedModelsHaveNoWarning) {
  for (const char* m : {"kr16ks", "kr6"}) {
    const test::ShellRun r = run(std::string("dynamics ") + m + kState);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "") << m;
  }
}

TEST_F(CliMassless, SomeMasslessLinksAreNamed) {
  std::string urdf = test::slurp(test::urdfPath("kr6.urdf"));
  const std::size_t begin = urdf.find("<inertial>", urdf.find("<link name=\"link_4\">"));
  urdf.erase(begin, urdf.find("</inertial>", begin) + std::string("</inertial>").size() - begin);
  const fs::path file = dir_ / "kr6_partial.urdf";
  std::ofstream(file) << urdf;
  const test::ShellRun r = run("dynamics " + file.string() + kState);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("kuka-kdl dynamics: warning: 1 of 6 links that a joint moves in the chain base_link -> "
                       "flange have no mass (link_4)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("inertia.massless_moving_link"), std::string::npos) << r.err;
}

TEST_F(CliMassless, TrajectoryWarnsTooAndItsJsonSaysWhatIsAssumed) {
  const test::ShellRun r = run("trajectory " + third_party_ + kLine + (dir_ / "tp").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(countOf(r.err, "kuka-kdl trajectory: warning: no link that a joint moves has mass"), 1u) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j, nlohmann::json::parse(test::slurp(dir_ / "tp" / "summary.json")));
  // A third-party model's effort limits are its author's; the default payload is assumed.
  EXPECT_FALSE(j["assumed"].contains("effort_limits"));
  EXPECT_TRUE(j["assumed"].contains("payload"));
  EXPECT_FALSE(j["assumed"].contains("acceleration_limits"));
  for (const auto& t : j["max_abs_tau"]) EXPECT_GT(t.get<double>(), 0.0);  // the payload's alone

  const test::ShellRun kr6 = run("trajectory kr6 --dt 0.02 --json --out " + (dir_ / "kr6").string());
  ASSERT_EQ(kr6.code, 0) << kr6.err;
  EXPECT_EQ(kr6.err.find("warning"), std::string::npos) << kr6.err;
  const auto k = nlohmann::json::parse(kr6.out);
  EXPECT_NE(k["assumed"]["effort_limits"].get<std::string>().find("kr6"), std::string::npos);
  EXPECT_NE(k["assumed"]["payload"].get<std::string>().find("16 kg"), std::string::npos);
  EXPECT_EQ(k["effort_limit"][0].get<double>(), 1270.0);  // urdf/README.md
  // Another payload is the user's: not assumed.
  const test::ShellRun own = run("trajectory kr6 --dt 0.02 --payload 5 --json --out " + (dir_ / "own").string());
  ASSERT_EQ(own.code, 0) << own.err;
  const auto o = nlohmann::json::parse(own.out)["assumed"];
  EXPECT_TRUE(o.contains("effort_limits"));
  EXPECT_FALSE(o.contains("payload"));
}

}  // namespace
}  // namespace kuka_kdl
