// kuka-kdl ik --batch: every target gives what `kuka-kdl ik` gives for it alone, in both line formats,
// CSV and JSON Lines; failures counted (exit 1), malformed lines named (exit 2), threads change nothing.
#include "support/test_support.hpp"

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string out, err;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> splitCsv(const std::string& row) {
  std::vector<std::string> f;
  std::size_t b = 0;
  for (std::size_t c; (c = row.find(',', b)) != std::string::npos; b = c + 1) f.push_back(row.substr(b, c - b));
  f.push_back(row.substr(b));
  return f;
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

class CliBatch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kuka_kdl_cli_batch_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args, const std::string& stdin_text = "") const {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr", in = dir_ / "stdin";
    std::ofstream(in, std::ios::binary) << stdin_text;
    const std::string cmd =
        std::string(KUKA_KDL_CLI) + " " + args + " <" + in.string() + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readAll(out), readAll(err)};
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }

  fs::path dir_;
};

// Seeded flange frames of the KR 16 KS: \p n from joint values inside the limits, then three out of
// reach, one at the wrist singularity (A5 = 0) and one near it.
std::vector<KDL::Frame> targets(int n) {
  const KinematicChain kc = RobotModel::fromFile(test::urdfPath("kr16ks.urdf")).chain("base_link", "flange");
  KDL::ChainFkSolverPos_recursive fk(kc.chain);
  std::mt19937_64 rng(test::testSeed());
  std::vector<KDL::Frame> out;
  const auto add = [&](KDL::JntArray q) {
    KDL::Frame f;
    fk.JntToCart(q, f);
    out.push_back(f);
  };
  for (int i = 0; i < n; ++i) {
    KDL::JntArray q(6);
    for (unsigned j = 0; j < 6; ++j)
      q(j) = std::uniform_real_distribution<double>(kc.joints[j].limits.lower, kc.joints[j].limits.upper)(rng);
    add(q);
  }
  for (double x : {3.0, -4.0, 10.0})
    out.push_back(KDL::Frame(KDL::Rotation::RPY(0.1, 0.2, 0.3), KDL::Vector(x, 0.5, 1)));
  KDL::JntArray s(6);
  s(1) = -1.2, s(2) = 1.1, s(3) = 0.4, s(5) = -0.3;
  add(s);
  s(4) = 1e-9;
  add(s);
  return out;
}

std::string frameLine(const KDL::Frame& f, const char* sep) {
  std::string s;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const double v = r == 3 ? (c == 3 ? 1.0 : 0.0) : (c == 3 ? f.p(r) : f.M(r, c));
      s += (s.empty() ? "" : sep) + num(v);
    }
  return s;
}

std::string kukaLine(const KDL::Frame& f, const char* sep) {
  const conventions::KukaXyzAbc k = conventions::toKukaXyzAbc(f);
  std::string s;
  for (double v : {k.x, k.y, k.z, k.a, k.b, k.c}) s += (s.empty() ? "" : sep) + num(v);
  return s;
}

// The solutions of two `ik --json` objects agree: the same codes, messages, Status, Turn, limits and
// branches, joint values within 1e-12 rad (the batch kernel's guarantee).
void expectSameResult(const nlohmann::json& batch, const nlohmann::json& single) {
  EXPECT_EQ(batch["error_code"], single["error_code"]);
  EXPECT_EQ(batch["message"], single["message"]);
  ASSERT_EQ(batch["solutions"].size(), single["solutions"].size());
  for (std::size_t k = 0; k < single["solutions"].size(); ++k) {
    const auto &b = batch["solutions"][k], &s = single["solutions"][k];
    EXPECT_EQ(b["status"], s["status"]);
    EXPECT_EQ(b["turn"], s["turn"]);
    EXPECT_EQ(b["in_limits"], s["in_limits"]);
    EXPECT_EQ(b.contains("branch"), s.contains("branch"));
    if (s.contains("branch")) EXPECT_EQ(b["branch"], s["branch"]);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(b["q"][j].get<double>(), s["q"][j].get<double>(), 1e-12) << "joint " << j;
  }
}

TEST_F(CliBatch, FramesGiveWhatIkGivesPerTargetAsJsonLines) {
  const std::vector<KDL::Frame> t = targets(12);
  std::string input = "# KR 16 KS flange frames\n";
  for (std::size_t i = 0; i < t.size(); ++i) input += frameLine(t[i], i % 2 ? ", " : " ") + "\n";
  const fs::path file = write("frames.txt", input);
  for (const char* all : {"", " --all"}) {
    SCOPED_TRACE(all);
    // The seed matters at the singular targets (the free joints) and for the nearest solution.
    const std::string common = std::string("ik kr16ks --tip flange --json --seed 0.2,-1.4,1.3,0.1,0.5,-0.1") + all;
    const CliRun r = run(common + " --batch " + file.string());
    ASSERT_EQ(r.code, 1) << r.err;  // three targets out of reach
    EXPECT_NE(r.err.find("3 of " + std::to_string(t.size()) + " targets have no solution"), std::string::npos) << r.err;
    const std::vector<std::string> lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      SCOPED_TRACE("target " + std::to_string(i));
      const auto b = nlohmann::ordered_json::parse(lines[i]);
      EXPECT_EQ(b["line"], i + 2);  // after the comment line
      const CliRun single = run(common + " --frame " + frameLine(t[i], ","));
      const bool unreachable = i >= t.size() - 5 && i < t.size() - 2;
      ASSERT_EQ(single.code, unreachable ? 1 : 0) << single.err;
      const auto s = nlohmann::ordered_json::parse(single.out);
      // The same fields in the same order, "line" first.
      std::vector<std::string> keys_b, keys_s{"line"};
      for (const auto& [k, v] : b.items()) keys_b.push_back(k);
      for (const auto& [k, v] : s.items()) keys_s.push_back(k);
      EXPECT_EQ(keys_b, keys_s);
      for (const char* k : {"model", "robot", "base", "tip", "solver", "joint_names"}) EXPECT_EQ(b[k], s[k]) << k;
      for (int row = 0; row < 4; ++row)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(b["target"][row][c].get<double>(), s["target"][row][c].get<double>());
      expectSameResult(b, s);
      if (*all)
        EXPECT_EQ(s["solutions"].empty(), s["error_code"].get<int>() < 0);
      else
        EXPECT_EQ(s["solutions"].size(), s["error_code"].get<int>() >= 0 ? 1u : 0u);
    }
  }
}

TEST_F(CliBatch, KukaPosesWithAllAsCsv) {
  const std::vector<KDL::Frame> t = targets(6);
  std::string input;
  std::vector<std::size_t> line_of;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i == 2) input += "\n   \n";     // blank lines
    if (i == 4) input += "  # note\n";  // a comment
    input += kukaLine(t[i], i % 2 ? "\t" : ",") + (i == 1 ? "  # a trailing comment\r\n" : "\n");
    line_of.push_back(static_cast<std::size_t>(std::count(input.begin(), input.end(), '\n')));
  }
  const CliRun r = run("ik kr16ks --tip flange --all --batch - --pose-format kuka --threads 1", input);
  ASSERT_EQ(r.code, 1) << r.err;
  const std::vector<std::string> rows = splitLines(r.out);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], "line,error_code,branch,q_a1,q_a2,q_a3,q_a4,q_a5,q_a6,status,turn,in_limits");
  std::size_t row = 1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    SCOPED_TRACE("target " + std::to_string(i));
    const CliRun single = run("ik kr16ks --tip flange --all --json --pose " + kukaLine(t[i], ","));
    const auto s = nlohmann::json::parse(single.out);
    const std::size_t n = s["solutions"].size();
    if (n == 0) {  // one row: the code, then empty fields
      ASSERT_LT(row, rows.size());
      EXPECT_EQ(rows[row++],
                std::to_string(line_of[i]) + "," + std::to_string(s["error_code"].get<int>()) + std::string(10, ','));
      continue;
    }
    for (std::size_t k = 0; k < n; ++k, ++row) {
      ASSERT_LT(row, rows.size());
      const std::vector<std::string> f = splitCsv(rows[row]);
      ASSERT_EQ(f.size(), 12u) << rows[row];
      const auto& sol = s["solutions"][k];
      EXPECT_EQ(std::stoul(f[0]), line_of[i]);
      EXPECT_EQ(std::stoi(f[1]), s["error_code"].get<int>());
      EXPECT_EQ(std::stoi(f[2]), sol["branch"].get<int>());
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(std::stod(f[3 + j]), sol["q"][j].get<double>(), 1e-12);
      EXPECT_EQ(std::stoi(f[9]), sol["status"].get<int>());
      EXPECT_EQ(std::stoi(f[10]), sol["turn"].get<int>());
      EXPECT_EQ(f[11], sol["in_limits"].get<bool>() ? "1" : "0");
    }
  }
  EXPECT_EQ(row, rows.size());
}

TEST_F(CliBatch, NearestCsvFailuresAndTheirCount) {
  std::string input;
  for (const KDL::Frame& f : targets(3)) input += frameLine(f, " ") + "\n";
  const CliRun r = run("ik kr16ks --tip flange --batch -", input);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("3 of 8 targets have no solution"), std::string::npos) << r.err;
  const std::vector<std::string> rows = splitLines(r.out);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0], "line,error_code,q_a1,q_a2,q_a3,q_a4,q_a5,q_a6,status,turn,in_limits");
  for (int k = 4; k <= 6; ++k) EXPECT_EQ(rows[k], std::to_string(k) + ",-101" + std::string(9, ',')) << rows[k];
  EXPECT_EQ(splitCsv(rows[1]).size(), 11u);
  EXPECT_EQ(splitCsv(rows[1])[1], "0");
  // All reachable: exit 0, nothing on stderr.
  std::string good;
  const std::vector<KDL::Frame> t = targets(4);
  for (int i = 0; i < 4; ++i) good += frameLine(t[static_cast<std::size_t>(i)], ",") + "\n";
  const CliRun ok = run("ik kr16ks --tip flange --batch -", good);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(ok.err, "");
  EXPECT_EQ(splitLines(ok.out).size(), 5u);
}

TEST_F(CliBatch, MalformedLinesNameTheLineAndTheField) {
  const std::string good = frameLine(targets(1)[0], ",");
  const std::string k = "1000,0,1000,0,0,0\n";
  struct Case {
    std::string input, args, message;
  };
  const std::vector<Case> cases = {
      {good + "\n#\n" + good.substr(0, good.rfind(',')) + ",x\n", "", "t.txt:3: field 16: 'x' is not a finite number"},
      {k + k + "1000,0,,0,0,0\n", "--pose-format kuka", "t.txt:3: field 3 is empty"},
      {k + "1000 0 1000 0 0 0,\n", "--pose-format kuka", "t.txt:2: field 7 is empty"},
      {k + "1000 0 1000 0 0\n", "--pose-format kuka", "t.txt:2: expected 6 numbers X,Y,Z,A,B,C (mm, deg), got 5"},
      {k + k, "", "t.txt:1: expected 16 numbers (the 4x4 frame row-major, m), got 6"},
      {"1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1\n", "", "t.txt:1: the last row must be 0,0,0,1"},
      {"1,0,0,0, 0,2,0,0, 0,0,1,0, 0,0,0,1\n", "", "t.txt:1: the rotation part is not orthonormal"},
      {k + "1000,0,1000,0,nan,0\n", "--pose-format kuka", "t.txt:2: field 5: 'nan' is not a finite number"},
      {k + "1000,0,1e999,0,0,0\n", "--pose-format kuka", "t.txt:2: field 3: '1e999' is out of range"},
      {std::string(70000, '1') + "\n", "--pose-format kuka", "t.txt:1: longer than 65,536 bytes"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.message);
    const fs::path file = write("t.txt", c.input);
    const CliRun r = run("ik kr16ks --batch " + file.string() + " " + c.args);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
  // --out: a run that stops at a malformed line leaves no file, and an existing one as it was.
  const fs::path file = write("t.txt", k + "1000,0,1000,0\n");
  const fs::path out = dir_ / "out.csv";
  EXPECT_EQ(run("ik kr16ks --pose-format kuka --batch " + file.string() + " --out " + out.string()).code, 2);
  EXPECT_FALSE(fs::exists(out));
  write("out.csv", "before");
  EXPECT_EQ(run("ik kr16ks --pose-format kuka --batch " + file.string() + " --out " + out.string()).code, 2);
  EXPECT_EQ(readAll(out), "before");
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST_F(CliBatch, ThreadsOneAndTwoWriteTheSameAndOutFileEqualsStdout) {
  // 3,000 targets: more than the batch API's task of 256, so that two threads share the work.
  std::string input;
  for (const KDL::Frame& f : targets(2995)) input += frameLine(f, " ") + "\n";
  const fs::path file = write("many.txt", input);
  for (const char* mode : {"", " --all", " --json", " --all --json --seed 0.1,-1,1,0,0.5,0"}) {
    SCOPED_TRACE(mode);
    const std::string args = std::string("ik kr16ks --tip flange --batch ") + file.string() + mode;
    const CliRun one = run(args + " --threads 1"), two = run(args + " --threads 2");
    EXPECT_EQ(one.code, 1);
    EXPECT_EQ(two.code, 1);
    EXPECT_EQ(one.out, two.out);
    EXPECT_GE(splitLines(one.out).size(), 3000u);
    const fs::path out = dir_ / "out.txt";
    const CliRun to_file = run(args + " --threads 0 --out " + out.string());
    EXPECT_EQ(to_file.code, 1);
    EXPECT_EQ(to_file.out, "");
    EXPECT_EQ(readAll(out), one.out);
  }
}

// The longest line taken (65,536 bytes before its end) is the same from a file and from a pipe, which
// hands it over in pieces; one byte more is refused from both.
TEST_F(CliBatch, LongestLineSameFromAFileAndAPipe) {
  const std::string target = "1000,0,1000,0,90,0";
  for (const std::size_t length : {std::size_t{65536}, std::size_t{65537}}) {
    const std::string line = target + std::string(length - target.size(), ' ');
    const fs::path file = dir_ / "long.txt";
    std::ofstream(file, std::ios::binary) << line << "\n" << target << "\n";
    const std::string args = " ik kr6 --pose-format kuka --batch ";
    const CliRun from_file = run(args + file.string());
    const fs::path out = dir_ / "pipe_out", err = dir_ / "pipe_err";
    const std::string cmd =
        "cat " + file.string() + " | " + KUKA_KDL_CLI + args + "- >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    const CliRun from_pipe{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readAll(out), readAll(err)};
    SCOPED_TRACE(std::to_string(length) + " bytes");
    EXPECT_EQ(from_file.code, length == 65536 ? 0 : 2) << from_file.err;
    EXPECT_EQ(from_pipe.code, from_file.code) << from_pipe.err;
    EXPECT_EQ(from_pipe.out, from_file.out);
    if (length == 65536) EXPECT_EQ(std::count(from_file.out.begin(), from_file.out.end(), '\n'), 3);
    if (length > 65536)
      EXPECT_NE(from_pipe.err.find(":1: longer than 65,536 bytes"), std::string::npos) << from_pipe.err;
  }
}

TEST_F(CliBatch, EmptyInputProgressAndUsageErrors) {
  CliRun r = run("ik kr6 --batch -", "");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "line,error_code,q_a1,q_a2,q_a3,q_a4,q_a5,q_a6,status,turn,in_limits\n");
  r = run("ik kr6 --batch - --json", "# only a comment\n\n");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  r = run("ik kr6 --batch - --pose-format kuka --progress", "1000,0,1000,0,90,0\n");
  EXPECT_NE(r.err.find("ik --batch: 1 targets, "), std::string::npos) << r.err;
  EXPECT_EQ(run("ik kr6 --batch - --pose 1000,0,1000,0,0,0").code, 2);  // two sources of targets
  EXPECT_EQ(run("ik kr6 --batch - --solver kdl-lma").code, 2);          // not an analytic solver
  EXPECT_EQ(run("ik kr6 --batch - --status 2 --turn 2").code, 2);
  EXPECT_EQ(run("ik kr6 --batch - --pose-format xyz").code, 2);
  EXPECT_EQ(run("ik kr6 --batch - --threads -1").code, 2);
  EXPECT_EQ(run("ik kr6 --pose 1000,0,1000,0,0,0 --threads 2").code, 2);  // batch options without --batch
  EXPECT_EQ(run("ik kr6 --pose 1000,0,1000,0,0,0 --out x.csv").code, 2);
  r = run("ik kr6 --batch /no/such/targets.txt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/no/such/targets.txt: no such file"), std::string::npos) << r.err;
  r = run("ik kr6 --batch " + dir_.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  r = run("ik kr6 --batch - --seed 1,2", "1000,0,1000,0,0,0\n");
  EXPECT_EQ(r.code, 2);
}

TEST_F(CliBatch, OutWritesThroughALinkAndKeepsTheMode) {
  const std::string input = "1000,0,1000,0,90,0\n";
  const fs::path real = write("real.csv", "old"), link = dir_ / "link.csv";
  fs::permissions(real, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::create_symlink(real, link);
  const CliRun r = run("ik kr6 --pose-format kuka --batch - --out " + link.string(), input);
  ASSERT_LE(r.code, 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(readAll(real), run("ik kr6 --pose-format kuka --batch -", input).out);
  EXPECT_EQ(fs::status(real).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  // A folder is not replaced.
  fs::create_directories(dir_ / "folder");
  EXPECT_EQ(run("ik kr6 --pose-format kuka --batch - --out " + (dir_ / "folder").string(), input).code, 2);
  EXPECT_TRUE(fs::is_directory(dir_ / "folder"));
}

}  // namespace
}  // namespace kuka_kdl
