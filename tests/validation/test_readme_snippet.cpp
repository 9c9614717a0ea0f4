// The loadValidated snippet of docs/validator.md, compiled and run; docs/validator.md must show it verbatim.
#include <kuka_kdl/validation/validate.hpp>

#include "read_file.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

// docs/validator.md begin
#include <cstdio>

// Loads the arm only if its model has no error and no warning; prints every finding.
bool loadArm(const std::string& path, kuka_kdl::KinematicChain& arm) {
  const kuka_kdl::validation::ValidatedModel v = kuka_kdl::validation::loadValidated(path);
  for (const auto& f : v.report.findings)
    std::fprintf(stderr, "%s:%d: %s [%s] %s: %s\n", v.report.source.c_str(), f.line,
                 kuka_kdl::validation::toString(f.severity), f.code.c_str(), f.element.c_str(), f.message.c_str());
  if (!v.usable(/*strict=*/true)) return false;  // never throws; no model if it could not be loaded
  arm = v.model->chain("base_link", "tool0");
  return true;
}
// docs/validator.md end

namespace {

TEST(ReadmeSnippet, RefusesABadModelAndLoadsAGoodOne) {
  kuka_kdl::KinematicChain arm;
  EXPECT_FALSE(loadArm(kuka_kdl::test::dataPath("urdf_broken/negative_mass.urdf"), arm));
  EXPECT_FALSE(loadArm("/no/such/file.urdf", arm));
  EXPECT_TRUE(loadArm(kuka_kdl::test::urdfPath("kr6.urdf"), arm));
  EXPECT_EQ(arm.dof(), 6u);
}

TEST(ReadmeSnippet, TheValidatorPageShowsItVerbatim) {
  const std::string self = kuka_kdl::test::readFile(__FILE__);
  const std::string begin = "// docs/validator.md begin\n", end = "// docs/validator.md end";
  const std::size_t a = self.find(begin) + begin.size();
  const std::string snippet = self.substr(a, self.find(end, a) - a);
  EXPECT_NE(kuka_kdl::test::readFile(KUKA_KDL_SOURCE_DIR "/docs/validator.md").find(snippet), std::string::npos)
      << "docs/validator.md must show, verbatim:\n"
      << snippet;
}

}  // namespace
