// The batch I/O unit (kuka_kdl/ik/batch_io.hpp): the reader's targets and messages (line, field), blocks,
// one solve per block (the nearest call's Status equal to the classification by CartToJntAll), and the CSV
// and JSON Lines text: the same whatever the thread count, every JSON line the fields of `ik --json`.
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/ik/batch_io.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;
using ik::BatchBlock;
using ik::BatchInputError;
using ik::BatchReader;
using ik::PoseFormat;

// A file of \p text in a fresh folder of the test's own.
class BatchIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kuka_kdl_batch_io_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const fs::path p = dir_ / "t.txt";
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // The message of the first error reading \p text, "" if none.
  std::string errorOf(const std::string& text, PoseFormat format, std::size_t* line = nullptr) {
    BatchReader in(write(text), format);
    BatchBlock b;
    try {
      while (in.read(b, 2)) {
      }
    } catch (const BatchInputError& e) {
      if (line) *line = e.line();
      return e.what();
    }
    return {};
  }
  fs::path dir_;
};

std::string frameText(const KDL::Frame& f) {
  std::ostringstream s;
  s.precision(17);
  for (int r = 0; r < 3; ++r) s << f.M(r, 0) << "," << f.M(r, 1) << "," << f.M(r, 2) << "," << f.p(r) << ",";
  s << "0,0,0,1";
  return s.str();
}

TEST_F(BatchIo, ReadsFramesAndKukaPosesSkippingBlanksAndComments) {
  const KDL::Frame f(KDL::Rotation::RPY(0.1, 0.2, 0.3), KDL::Vector(0.5, -0.2, 0.9));
  BatchReader in(write("# targets\n\n" + frameText(f) + "  # one\r\n \t\n" + frameText(f)), PoseFormat::frame);
  BatchBlock b;
  ASSERT_TRUE(in.read(b));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.lines, (std::vector<std::size_t>{3, 5}));
  for (int r = 0; r < 3; ++r) EXPECT_EQ(b.rows[16 + 4 * r + 3], f.p(r));
  EXPECT_EQ(b.rows[15], 1.0);
  EXPECT_FALSE(in.read(b));
  EXPECT_EQ(in.bytesRead(), in.size());

  BatchReader kuka(write("1000 0 1200 10 20 30\n1000,0,1200,10,20,30\n1000, 0 ,1200,10,20,30\n"), PoseFormat::kuka);
  ASSERT_TRUE(kuka.read(b, 2));
  EXPECT_EQ(b.size(), 2u);
  const KDL::Frame k = conventions::fromKukaXyzAbc({1000, 0, 1200, 10, 20, 30});
  EXPECT_EQ(b.rows[3], k.p.x());
  EXPECT_EQ(b.rows[1], k.M(0, 1));
  ASSERT_TRUE(kuka.read(b, 2));
  EXPECT_EQ(b.lines, std::vector<std::size_t>{3});
  EXPECT_FALSE(kuka.read(b, 2));
}

TEST_F(BatchIo, MalformedLinesNameTheLineAndTheField) {
  const std::string k = "1000,0,1000,0,0,0\n";
  struct Case {
    std::string input;
    PoseFormat format;
    std::size_t line;
    std::string message;
  };
  const std::string t = dir_.string() + "/t.txt";
  const std::vector<Case> cases = {
      {k + k + "1000,0,,0,0,0\n", PoseFormat::kuka, 3, t + ":3: field 3 is empty"},
      {k + "1000 0 1000 0 0 0,\n", PoseFormat::kuka, 2, t + ":2: field 7 is empty"},
      {k + "1000 0 1000 0 0\n", PoseFormat::kuka, 2, t + ":2: expected 6 numbers X,Y,Z,A,B,C (mm, deg), got 5"},
      {k, PoseFormat::frame, 1, t + ":1: expected 16 numbers (the 4x4 frame row-major, m), got 6"},
      {"1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1\n", PoseFormat::frame, 1, t + ":1: the last row must be 0,0,0,1"},
      {"1,0,0,0, 0,2,0,0, 0,0,1,0, 0,0,0,1\n", PoseFormat::frame, 1,
       t + ":1: the rotation part is not orthonormal (largest error of RᵀR − I is 3, tolerance 1e-6)"},
      {"1,0,0,0, 0,1,0,0, 0,0,-1,0, 0,0,0,1\n", PoseFormat::frame, 1,
       t + ":1: the rotation part has determinant -1.000: a mirror frame, not a proper rotation (no arm reaches it)"},
      {k + "1000,0,1000,0,nan,0\n", PoseFormat::kuka, 2, t + ":2: field 5: 'nan' is not a finite number"},
      {k + "1000,0,0x10,0,1,0\n", PoseFormat::kuka, 2, t + ":2: field 3: '0x10' is not a finite number"},
      {k + "1000,0,1e999,0,0,0\n", PoseFormat::kuka, 2, t + ":2: field 3: '1e999' is out of range (beyond 1.8e308)"},
      {std::string(70000, '1') + "\n", PoseFormat::kuka, 1, t + ":1: longer than 65,536 bytes (not a target line)"},
  };
  for (const Case& c : cases) {
    std::size_t line = 99;
    EXPECT_EQ(errorOf(c.input, c.format, &line), c.message);
    EXPECT_EQ(line, c.line) << c.message;
  }
  // Numbers std::from_chars does not take but the CLI's rules do: a plus sign, an underflow to zero.
  EXPECT_EQ(errorOf("+1000,0,1000,0,1e-400,0\n", PoseFormat::kuka), "");
}

// The lines of a block are parsed on the workers: the same targets and lines, and the same first error (in
// input order, whichever worker finds which), for any thread count.
TEST_F(BatchIo, TheLinesParsedOnWorkersGiveTheSameTargetsAndTheFirstError) {
  std::string good;
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 3000; ++i) {
    if (i % 7 == 3) good += "# comment\n \t\n";
    const KDL::Frame f(KDL::Rotation::RPY(u(rng), u(rng), u(rng)), KDL::Vector(u(rng), u(rng), u(rng)));
    good += frameText(f) + (i % 5 ? "\n" : "\r\n");
  }
  const auto readAll = [&](const std::string& path, unsigned threads, std::vector<double>& rows,
                           std::vector<std::size_t>& lines) -> std::string {
    BatchReader in(path, PoseFormat::frame, threads);
    BatchBlock b;
    try {
      while (in.read(b, 2500)) {  // both errors below in the first block
        rows.insert(rows.end(), b.rows.begin(), b.rows.end());
        lines.insert(lines.end(), b.lines.begin(), b.lines.end());
      }
    } catch (const BatchInputError& e) {
      return std::to_string(e.line()) + " " + e.what();
    }
    return {};
  };
  const std::string path = write(good);
  std::vector<double> rows1;
  std::vector<std::size_t> lines1;
  ASSERT_EQ(readAll(path, 1, rows1, lines1), "");
  ASSERT_EQ(lines1.size(), 3000u);
  for (const unsigned threads : {2u, 3u, 0u}) {
    std::vector<double> rows;
    std::vector<std::size_t> lines;
    EXPECT_EQ(readAll(path, threads, rows, lines), "") << threads;
    EXPECT_EQ(rows, rows1) << threads;
    EXPECT_EQ(lines, lines1) << threads;
  }
  // Two bad lines in one block (the later one in an earlier-parsed part is just as likely), and a bad line
  // before a line too long: the first one's message, whatever the threads.
  const std::string bad = "1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1\n";
  const std::size_t at = good.find('\n', good.size() / 3) + 1, late = good.find('\n', good.size() * 3 / 4) + 1;
  const std::string twice = good.substr(0, at) + bad + good.substr(at, late - at) + "1,2\n" + good.substr(late);
  const std::string too_long = good.substr(0, at) + bad + good.substr(at, late - at) + std::string(70000, '1');
  for (const std::string* input : {&twice, &too_long}) {
    const std::string p = write(*input);
    std::vector<double> rows;
    std::vector<std::size_t> lines;
    const std::string first = readAll(p, 1, rows, lines);
    ASSERT_NE(first.find("the last row must be 0,0,0,1"), std::string::npos) << first;
    for (const unsigned threads : {2u, 3u}) {
      std::vector<double> r;
      std::vector<std::size_t> l;
      EXPECT_EQ(readAll(p, threads, r, l), first) << threads;
      EXPECT_EQ(r, rows) << threads;  // the blocks before the one with the error
    }
  }
  std::vector<double> rows;
  std::vector<std::size_t> lines;
  const std::string tail = good.substr(0, late) + std::string(70000, '1');
  EXPECT_NE(readAll(write(tail), 2, rows, lines).find("longer than 65,536 bytes"), std::string::npos);
}

TEST_F(BatchIo, AnInputThatIsNotAFileIsTheInputsError) {
  try {
    BatchReader in((dir_ / "none.txt").string(), PoseFormat::frame);
    FAIL() << "no error";
  } catch (const BatchInputError& e) {
    EXPECT_EQ(e.line(), 0u);
    EXPECT_EQ(std::string(e.what()), (dir_ / "none.txt").string() + ": no such file");
  }
  EXPECT_THROW(BatchReader(dir_.string(), PoseFormat::frame), BatchInputError);
}

struct Arm {
  RobotModel model = RobotModel::fromFile(test::urdfPath("kr16ks.urdf"));
  KinematicChain kc = model.chain("base_link", "tool0");
  ChainIkSolverPos_OPW solver{kc.chain, kc.lowerLimits(), kc.upperLimits()};
};

// \p n targets from FK of random joint values (some out of reach, some at the wrist singularity), as lines.
std::string randomTargets(const Arm& arm, std::size_t n) {
  std::mt19937_64 rng(test::testSeed());
  KDL::ChainFkSolverPos_recursive fk(arm.kc.chain);
  std::string text;
  for (std::size_t k = 0; k < n; ++k) {
    KDL::JntArray q(6);
    for (unsigned j = 0; j < 6; ++j) q(j) = std::uniform_real_distribution<double>(-3, 3)(rng);
    if (k % 11 == 0) q(4) = 0;
    KDL::Frame f;
    fk.JntToCart(q, f);
    if (k % 13 == 0) f.p = f.p * 3.0;
    text += frameText(f) + "\n";
  }
  return text;
}

ik::BatchTextOptions textOptions(const Arm& arm, bool json, unsigned threads) {
  ik::BatchTextOptions o;
  o.json = json, o.model = "m.urdf", o.robot = "kr16ks", o.base = "base_link", o.tip = "tool0", o.solver = "opw";
  o.joint_names = arm.kc.jointNames();
  o.threads = threads;
  return o;
}

// The whole text of \p text's targets solved and formatted, and the targets without a solution.
std::string runText(const Arm& arm, const std::string& path, bool all, bool json, unsigned threads,
                    std::uint64_t* failed = nullptr) {
  BatchReader in(path, PoseFormat::frame);
  ik::BatchWriter writer(arm.solver, textOptions(arm, json, threads));
  ik::BatchOptions o;
  o.threads = threads;
  std::string out = writer.header(all);
  BatchBlock b;
  std::uint64_t f = 0;
  while (in.read(b, 1500)) {
    ik::solveBatchBlock(arm.solver, all, nullptr, o, b);
    f += writer.format(b, [&out](std::string_view part) { out += part; });
  }
  if (failed) *failed = f;
  return out;
}

TEST_F(BatchIo, TheTextDoesNotDependOnTheThreads) {
  const Arm arm;
  const std::string path = write(randomTargets(arm, 5000));
  for (const bool all : {false, true})
    for (const bool json : {false, true}) {
      std::uint64_t f1 = 0, f3 = 0;
      const std::string one = runText(arm, path, all, json, 1, &f1);
      EXPECT_EQ(one, runText(arm, path, all, json, 3, &f3)) << all << json;
      EXPECT_EQ(f1, f3);
      EXPECT_GT(f1, 0u);
      EXPECT_LT(f1, 5000u);
    }
}

TEST_F(BatchIo, NearestLinesAreWhatIkGivesPerTarget) {
  const Arm arm;
  const std::string input = randomTargets(arm, 300);
  const std::string path = write(input);
  std::istringstream json(runText(arm, path, false, true, 2));
  std::istringstream lines(input);
  std::string line, target;
  std::size_t n = 0;
  ChainIkSolverPos_OPW solver(arm.kc.chain, arm.kc.lowerLimits(), arm.kc.upperLimits());
  while (std::getline(json, line) && std::getline(lines, target)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ASSERT_EQ(j["line"], ++n);
    EXPECT_EQ(j["joint_names"], nlohmann::json(arm.kc.jointNames()));
    KDL::Frame f;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) f.M(r, c) = j["target"][r][c].get<double>();
      f.p(r) = j["target"][r][3].get<double>();
    }
    KDL::JntArray seed(6), q(6);
    const int code = solver.CartToJnt(seed, f, q);
    ASSERT_EQ(j["error_code"], code) << n;
    EXPECT_EQ(j["message"], solver.strError(code));
    if (code < 0) {
      EXPECT_TRUE(j["solutions"].empty());
      continue;
    }
    const nlohmann::json& s = j["solutions"][0];
    for (unsigned k = 0; k < 6; ++k) EXPECT_NEAR(s["q"][k].get<double>(), q(k), 1e-12) << n;
    EXPECT_EQ(s["turn"], conventions::kukaTurn(q.data.data()));
    ik::IkSolutionSet set;
    solver.CartToJntAll(f, set, &q);
    const int branch = ik::branchOf(set, q.data.data());
    EXPECT_EQ(s["status"], branch < 0 ? -1 : set.solutions[static_cast<std::size_t>(branch)].status) << n;
  }
  EXPECT_EQ(n, 300u);
}

TEST_F(BatchIo, CsvHeaderAndRows) {
  const Arm arm;
  ik::BatchWriter writer(arm.solver, textOptions(arm, false, 1));
  EXPECT_EQ(writer.header(false), "line,error_code,q_a1,q_a2,q_a3,q_a4,q_a5,q_a6,status,turn,in_limits\n");
  EXPECT_EQ(writer.header(true), "line,error_code,branch,q_a1,q_a2,q_a3,q_a4,q_a5,q_a6,status,turn,in_limits\n");
  const std::string path = write("# far\n1,0,0,9, 0,1,0,0, 0,0,1,0, 0,0,0,1\n");
  std::uint64_t failed = 0;
  EXPECT_EQ(runText(arm, path, false, false, 1, &failed), writer.header(false) + "2,-101,,,,,,,,,\n");
  EXPECT_EQ(failed, 1u);
  EXPECT_EQ(runText(arm, path, true, false, 1), writer.header(true) + "2,-101,,,,,,,,,,\n");
}

}  // namespace
}  // namespace kuka_kdl
