// The broken-URDF corpus (tests/data/urdf_broken/manifest.csv): every fixture gives its exit code and
// names its culprit, through the library API and through the CLI; nothing crashes or throws.
#include <kuka_kdl/validation/codes.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include "read_file.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kuka_kdl::validation {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  std::string file;
  int exit_code;
  std::string code;
  std::string culprit;
};

void PrintTo(const Fixture& f, std::ostream* os) {  // test names show the file, not the bytes
  *os << f.file;
}

std::vector<Fixture> manifest() {
  std::vector<Fixture> rows;
  for (const auto& r : test::readTable(test::dataPath("urdf_broken/manifest.csv"))) {
    std::string culprit = r.at(3);
    std::replace(culprit.begin(), culprit.end(), '~', ' ');
    rows.push_back({r.at(0), std::stoi(r.at(1)), r.at(2), culprit});
  }
  return rows;
}

// generated/big_50mb.urdf: a 50 MB chain of ~160,000 links. The loader refuses trees deeper than
// RobotModel::kMaxTreeDepth; the point is that reading, checking and refusing it does not crash (a
// recursive walk or teardown of a tree this deep overflows the stack).
void writeBigChain(const fs::path& path) {
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << "<?xml version=\"1.0\"?>\n<robot name=\"big\">\n<link name=\"base_link\"/>\n";
    std::string parent = "base_link";
    char buf[512];
    std::size_t bytes = 0;
    for (int i = 1; bytes < 50u * 1024 * 1024; ++i) {
      const std::string link = "link_" + std::to_string(i);
      const int n = std::snprintf(
          buf, sizeof buf,
          "<link name=\"%s\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" "
          "iyz=\"0\" izz=\"0.1\"/></inertial></link>\n<joint name=\"j_%d\" type=\"revolute\"><parent link=\"%s\"/>"
          "<child link=\"%s\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" "
          "velocity=\"1\" effort=\"1\"/></joint>\n",
          link.c_str(), i, parent.c_str(), link.c_str());
      out.write(buf, n);
      bytes += static_cast<std::size_t>(n);
      parent = link;
    }
    out << "</robot>\n";
  }
  fs::rename(tmp, path);  // atomic: tests running in parallel never read a partial file
}

std::string fixturePath(const std::string& file) {
  const std::string generated = "generated/";
  if (file.compare(0, generated.size(), generated) != 0) return test::dataPath("urdf_broken/" + file);
  const fs::path path = fs::path(KUKA_KDL_TEST_BUILD_DIR) / file;
  if (!fs::exists(path)) {
    fs::create_directories(path.parent_path());
    writeBigChain(path);
  }
  return path.string();
}

Options quick() {
  Options o;
  o.states = 20;  // the sampled checks are not what the corpus is about
  return o;
}

std::string name(const ::testing::TestParamInfo<Fixture>& info) {
  std::string n = fs::path(info.param.file).stem().string();
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

class Corpus : public ::testing::TestWithParam<Fixture> {};

TEST(CorpusManifest, HasAtLeastThirtyFixturesEachOnDisk) {
  const auto rows = manifest();
  EXPECT_GE(rows.size(), 30u);
  for (const auto& r : rows) {
    if (r.file.rfind("generated/", 0) != 0) EXPECT_TRUE(fs::exists(fixturePath(r.file))) << r.file;
    EXPECT_NE(findCode(r.code), nullptr) << r.file << ": " << r.code << " is not in the code table";
  }
  // ... and every fixture on disk is in the manifest.
  for (const auto& e : fs::directory_iterator(test::dataPath("urdf_broken"))) {
    if (e.path().extension() != ".urdf") continue;
    EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [&](const Fixture& f) { return f.file == e.path().filename(); }))
        << e.path();
  }
}

TEST_P(Corpus, LibraryReportsTheCulprit) {
  const Fixture& f = GetParam();
  Report r;
  ASSERT_NO_THROW(r = validateFile(fixturePath(f.file), quick()));
  const int exit_code = r.io_error ? 2 : r.valid() ? 0 : 1;
  EXPECT_EQ(exit_code, f.exit_code) << r.toJson();
  bool named = false;
  for (const Finding& x : r.findings) {
    const CodeInfo* info = findCode(x.code);
    ASSERT_NE(info, nullptr) << x.code << " is not in the code table";
    EXPECT_EQ(x.severity, info->severity) << x.code;
    EXPECT_FALSE(x.message.empty()) << x.code;
    EXPECT_GE(x.line, 0);
    if (x.code == f.code && (x.element + " " + x.message).find(f.culprit) != std::string::npos) named = true;
  }
  EXPECT_TRUE(named) << f.file << ": no " << f.code << " finding naming '" << f.culprit << "'\n" << r.toJson();
  EXPECT_NO_THROW(nlohmann::json::parse(r.toJson()));  // valid JSON even for binary input
}

TEST_P(Corpus, CliExitsAndNamesTheCulprit) {
  const Fixture& f = GetParam();
  const fs::path out = fs::temp_directory_path() / ("kuka_kdl_corpus_" + std::to_string(::getpid()) + ".json");
  const std::string cmd = std::string(KUKA_KDL_CLI) + " validate '" + fixturePath(f.file) + "' --states 20 --json >" +
                          out.string() + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "kuka-kdl did not exit normally (signal?) on " << f.file;
  EXPECT_EQ(WEXITSTATUS(status), f.exit_code) << f.file;
  const nlohmann::json j = nlohmann::json::parse(test::readFile(out.string()));
  fs::remove(out);
  bool named = false;
  for (const auto& x : j["findings"])
    if (x["code"] == f.code &&
        (x["element"].get<std::string>() + " " + x["message"].get<std::string>()).find(f.culprit) != std::string::npos)
      named = true;
  EXPECT_TRUE(named) << f.file << "\n" << j.dump(2);
  EXPECT_EQ(j["valid"], f.exit_code == 0);
}

// The loader and the validator share one structure checker and one parse (model/urdf_parse.hpp): the
// loader refuses exactly the fixtures the validator cannot load, with the code of its load.* finding.
TEST_P(Corpus, LoaderRefusesExactlyWhatTheValidatorCannotLoad) {
  const Fixture& f = GetParam();
  const Report r = validateFile(fixturePath(f.file), quick());
  try {
    (void)model::RobotModel::fromFile(fixturePath(f.file));
    EXPECT_TRUE(r.loaded) << f.file;
  } catch (const model::ModelError& e) {
    EXPECT_FALSE(r.loaded) << f.file;
    EXPECT_TRUE(r.has(std::string("load.") + toString(e.code()))) << f.file << ": " << e.what();
  }
}

// The CLI's own contract beyond the corpus: text format with lines, stdin, --strict, --states, I/O.
struct CliRun {
  int code;
  std::string out;
};
CliRun runCli(const std::string& args) {
  const fs::path out = fs::temp_directory_path() / ("kuka_kdl_cli_validate_" + std::to_string(::getpid()));
  const int status = std::system((std::string(KUKA_KDL_CLI) + " " + args + " >" + out.string() + " 2>&1").c_str());
  CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::readFile(out.string())};
  fs::remove(out);
  return r;
}

TEST(CliValidate, TextLinesCarrySourceLineSeverityCodeElement) {
  const std::string f = fixturePath("lower_above_upper.urdf");
  const CliRun r = runCli("validate " + f + " --states 10");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find(f + ":8: error [limits.order] joint 'j1': lower limit 1 is not below upper limit -1"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(f + ": INVALID (1 errors, 0 warnings)"), std::string::npos) << r.out;
}

TEST(CliValidate, StdinGivesTheSameReport) {
  const std::string f = fixturePath("negative_mass.urdf");
  const CliRun file = runCli("validate " + f + " --states 10 --json");
  const CliRun in = runCli("validate - --states 10 --json <" + f);
  EXPECT_EQ(file.code, 1);
  EXPECT_EQ(in.code, 1);
  auto a = nlohmann::json::parse(file.out), b = nlohmann::json::parse(in.out);
  EXPECT_EQ(b["source"], "-");
  a.erase("source");
  b.erase("source");
  EXPECT_EQ(a, b);
}

TEST(CliValidate, StrictTurnsWarningsIntoFindings) {
  const std::string f = fixturePath("root_inertia.urdf");
  EXPECT_EQ(runCli("validate " + f + " --states 10").code, 0);
  EXPECT_EQ(runCli("validate " + f + " --states 10 --strict").code, 1);
}

TEST(CliValidate, UsageAndIoErrorsExitTwo) {
  EXPECT_EQ(runCli("validate kr6 --states -1").code, 2);
  EXPECT_EQ(runCli("validate kr6 --states many").code, 2);
  EXPECT_EQ(runCli("validate /no/such/model.urdf").code, 2);
  EXPECT_EQ(runCli("validate /").code, 2);  // a directory
  const CliRun none = runCli("validate kr6 --states 0 --json");
  EXPECT_EQ(none.code, 0);
  EXPECT_EQ(nlohmann::json::parse(none.out)["metrics"].count("dynamics.max_rel_diff"), 0u);  // skipped
}

INSTANTIATE_TEST_SUITE_P(Broken, Corpus, ::testing::ValuesIn(manifest()), name);

}  // namespace
}  // namespace kuka_kdl::validation
