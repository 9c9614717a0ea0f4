// A `weld --out DIR` run killed (SIGKILL, the whole process group) at seeded random moments leaves DIR
// holding either the complete set it held before or the complete new set: never a mix of two runs,
// a 0-byte or truncated file under a final name, or a temporary inside DIR; the temporaries that the
// killed runs leave beside DIR are gone after the next complete run.
#include "cli/cli_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <thread>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using Files = std::map<std::string, std::string>;

bool completePng(const std::string& s) {
  static const std::string head("\x89PNG\r\n\x1a\n", 8), tail("IEND\xae\x42\x60\x82", 8);
  return s.size() > 100 && s.compare(0, head.size(), head) == 0 &&
         s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The same names, the text files byte for byte, the plots complete PNGs.
bool sameSet(const Files& got, const Files& ref) {
  if (got.size() != ref.size()) return false;
  for (const auto& [name, content] : ref) {
    const auto it = got.find(name);
    if (it == got.end()) return false;
    const bool png = name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0;
    if (png ? !completePng(it->second) : it->second != content) return false;
  }
  return true;
}

std::string describe(const Files& f) {
  std::string s;
  for (const auto& [name, content] : f) s += " " + name + " (" + std::to_string(content.size()) + " B)";
  return s.empty() ? " (nothing)" : s;
}

TEST(WeldKill, RandomKillsLeaveTheOldOrTheNewCompleteSet) {
  SCOPED_TRACE(test::seedTrace());
  std::mt19937_64 rng(test::testSeed());
  const fs::path d = fs::temp_directory_path() / ("kuka_kdl_kill_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d / "io");
  const fs::path dir = d / "weld";
  // Two runs that differ in every file: another sample period and KRL module name.
  const std::vector<std::vector<std::string>> variants = {{"weld", "--dt", "0.05", "--krl-name", "set_a", "--out"},
                                                          {"weld", "--dt", "0.03", "--krl-name", "set_b", "--out"}};
  const auto runTo = [&](std::size_t v, const fs::path& out) {
    CliRun r;
    r.args = variants[v];
    r.args.push_back(out.string());
    r.out_dir = (d / "io").string();
    r.timeout = 300;
    return r;
  };
  std::vector<Files> ref;
  std::vector<double> seconds;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const test::CliResult r = test::runCli(runTo(v, d / ("ref" + std::to_string(v))));
    ASSERT_EQ(r.code, 0) << r.err;
    ref.push_back(test::snapshot(d / ("ref" + std::to_string(v))));
    ASSERT_EQ(ref.back().size(), 10u) << describe(ref.back());  // with weld_cell.html (kuka-kdl view)
    seconds.push_back(r.seconds);
  }
  ASSERT_FALSE(sameSet(ref[0], ref[1]));

  Files state;  // DIR does not exist yet
  int killed = 0;
  const int rounds = test::testSamples(12);
  for (int k = 0; k < rounds; ++k) {
    const std::size_t v = static_cast<std::size_t>(k) % 2;
    const double delay = std::uniform_real_distribution<double>(0, 1.1 * seconds[v])(rng);
    const CliRun run = runTo(v, dir);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = test::startCli(run);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(-pid, SIGKILL);
    const test::CliResult r = test::waitCli(pid, run, start);
    killed += r.signal == SIGKILL;
    const Files now = test::snapshot(dir);
    SCOPED_TRACE("round " + std::to_string(k) + ", killed after " + std::to_string(delay) + " s (" +
                 (r.signal ? "by SIGKILL" : "had finished, exit " + std::to_string(r.code)) + ")");
    const bool old_set = state.empty() ? now.empty() : sameSet(now, state);
    const bool new_set = sameSet(now, ref[v]);
    ASSERT_TRUE(old_set || new_set) << "DIR holds a mix or a partial file:" << describe(now);
    if (new_set) state = ref[v];
    if (r.signal == 0) EXPECT_TRUE(new_set) << "a run that finished must leave its set";
  }
  EXPECT_GE(killed, rounds / 3) << "too few runs were killed before they finished to test anything";
  // A complete run afterwards: its set, and no temporary of the killed runs left beside DIR.
  const test::CliResult last = test::runCli(runTo(0, dir));
  ASSERT_EQ(last.code, 0) << last.err;
  EXPECT_TRUE(sameSet(test::snapshot(dir), ref[0])) << describe(test::snapshot(dir));
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".kuka-kdl-tmp."), std::string::npos) << e.path();
  fs::remove_all(d);
}

// `ik --batch --out FILE` killed while it streams into its temporary beside FILE: the next run for FILE
// removes that temporary (its process is gone) and leaves only FILE.
TEST(IkBatchKill, TheNextRunRemovesTheKilledRunsTemporary) {
  const fs::path d = fs::temp_directory_path() / ("kuka_kdl_kill_batch_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d / "io");
  {
    std::ofstream big(d / "big.txt");
    for (int k = 0; k < 400000; ++k) big << 1000 + k % 200 << ",0," << 1000 + k % 300 << ",0,90,0\n";
    std::ofstream(d / "one.txt") << "1000,0,1000,0,90,0\n";
  }
  const auto batch = [&](const char* input) {
    CliRun r;
    r.args = {"ik", "kr6",     "--pose-format",      "kuka",  "--threads",
              "1",  "--batch", (d / input).string(), "--out", (d / "res.csv").string()};
    r.out_dir = (d / "io").string();
    return r;
  };
  const auto temporaries = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(d)) n += e.path().filename().string().rfind(".res.csv.", 0) == 0;
    return n;
  };
  const CliRun big = batch("big.txt");
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = test::startCli(big);
  while (temporaries() == 0 && std::chrono::steady_clock::now() - start < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(-pid, SIGKILL);
  const test::CliResult killed = test::waitCli(pid, big, start);
  ASSERT_EQ(killed.signal, SIGKILL) << "the run finished before it was killed: nothing to test";
  ASSERT_EQ(temporaries(), 1) << "the killed run left no temporary";
  EXPECT_FALSE(fs::exists(d / "res.csv")) << "a killed run must not leave FILE";
  const test::CliResult next = test::runCli(batch("one.txt"));
  ASSERT_EQ(next.code, 0) << next.err;
  EXPECT_EQ(temporaries(), 0) << "the killed run's temporary is still there";
  EXPECT_TRUE(fs::exists(d / "res.csv"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace kuka_kdl
