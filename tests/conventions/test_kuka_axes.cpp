// Whether a chain's joint values are KUKA axis angles (conventions::kukaAxisProblem): the shipped models and
// every KUKA arm of the third-party corpus are; the FANUC, ABB, Staubli and UR arms are not, with the joint named.
#include "support/test_support.hpp"

#include <kuka_kdl/conventions/kuka_axes.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace kuka_kdl {
namespace {

KDL::Chain corpusChain(const std::string& file, const std::string& base = "base_link",
                       const std::string& tip = "tool0") {
  return RobotModel::fromFile(test::dataPath("third_party/" + file)).chain(base, tip).chain;
}

TEST(KukaAxes, TheShippedModelsFollowKukaConvention) {
  for (const char* m : {"kr16ks", "kr6"}) {
    SCOPED_TRACE(m);
    EXPECT_EQ(conventions::kukaAxisProblem(test::chainOf(m).chain), "");
  }
}

// The manifest's rows split at commas (its model names hold spaces).
std::vector<std::vector<std::string>> manifest() {
  std::ifstream in(test::dataPath("third_party/manifest.csv"));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::istringstream fields(line);
    std::string f;
    while (std::getline(fields, f, ',')) row.push_back(f);
    if (row.size() > 5) rows.push_back(row);
  }
  return rows;
}

TEST(KukaAxes, TheCorpusKukaArmsDoAndTheOthersDoNot) {
  const auto rows = manifest();
  ASSERT_GT(rows.size(), 20u);
  int kuka = 0, other = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string& file = rows[i][0];
    const std::string& vendor = rows[i][1];
    SCOPED_TRACE(file);
    const std::string problem = conventions::kukaAxisProblem(corpusChain(file, rows[i][4], rows[i][5]));
    if (vendor == "KUKA" && rows[i][3] == "yes") {
      EXPECT_EQ(problem, "");
      ++kuka;
    } else if (rows[i][3] == "yes") {
      // FANUC, ABB, Staubli: A1 turns about +z.
      EXPECT_NE(problem.find("turns about (0, 0, 1) in the zero pose, KUKA's A1 about (0, 0, -1)"), std::string::npos)
          << problem;
      ++other;
    } else {
      EXPECT_NE(problem, "");  // the iiwa (7 joints) and the UR5
    }
  }
  EXPECT_EQ(kuka, 5);
  EXPECT_GE(other, 15);
}

TEST(KukaAxes, AFlippedAxisIsNamed) {
  // The KR 16 KS with A4 turned about +x: the joint and both directions are in the message.
  KDL::Chain c;
  const KDL::Vector axes[6] = {{0, 0, -1}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  for (int i = 0; i < 6; ++i)
    c.addSegment(
        KDL::Segment(KDL::Joint("a" + std::to_string(i + 1), KDL::Vector::Zero(), axes[i], KDL::Joint::RotAxis),
                     KDL::Frame(KDL::Vector(0.1, 0, 0))));
  EXPECT_EQ(conventions::kukaAxisProblem(c),
            "joint 'a4' turns about (1, 0, 0) in the zero pose, KUKA's A4 about (-1, 0, 0)");
  KDL::Chain seven = c;
  seven.addSegment(KDL::Segment(KDL::Joint("a7", KDL::Joint::RotZ)));
  EXPECT_EQ(conventions::kukaAxisProblem(seven), "the chain has 7 joints, a KUKA arm 6");
}

}  // namespace
}  // namespace kuka_kdl
