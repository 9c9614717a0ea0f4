// The command line against hostile arguments and inputs, one table: every subcommand with devices,
// directories, FIFOs, endless input, binary and non-UTF-8 bytes, bad numbers, hostile output folders.
// Each case: the exit code, stderr naming the culprit (escaped: no raw control or invalid bytes), no
// signal (no abort), a time bound, JSON on stdout that a strict parser accepts, and the --out folder
// of a previous good run byte for byte intact after a failure.
#include "cli/cli_runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>

#include <functional>

namespace kuka_kdl {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::CliRun;

struct Hostile {
  std::string name;
  std::vector<std::string> args;  // "@D" is the case's folder, "@WELD" / "@TRAJ" a good earlier --out folder
  int code;
  std::vector<std::string> culprits;  // stderr must contain each
  std::string stdin_path = "/dev/null";
  bool json = false;  // stdout must be strict JSON
  std::vector<std::string> env = {};
  std::function<void(const fs::path&, const CliResult&)> extra = {};  // more checks, given @D
};

void PrintTo(const Hostile& h, std::ostream* os) {
  *os << h.name;
}  // CTest names, not bytes

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

void write(const fs::path& p, const std::string& content) {
  std::ofstream(p, std::ios::binary) << content;
}

// The fixtures every case may use, in a fresh folder per case.
void makeFixtures(const fs::path& d) {
  fs::create_directories(d / "dir");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  const std::string kr6 = test::slurp(test::urdfPath("kr6.urdf"));
  write(d / "bad_name.urdf", replaced(replaced(kr6, "<robot name=\"kr6\">", "<robot name=\"kr6\xff\xfe\">"),
                                      "<joint name=\"a1\"", "<joint name=\"a1\xc3\x28\""));
  write(d / "escape.urdf", replaced(kr6, "<robot name=\"kr6\">", "<robot name=\"/../../escaped\">"));
  write(d / "r\xff.urdf", kr6);
  write(d / "binary.weld",
        std::string("point 1 ptp start x=0\x01\x02\xff\x1b[31mred\x07") + std::string(3, '\0') + "\n");
  write(d / "nonutf8.weld", "program: seam \xff\xfe\npoint 1 ptp start x=0 y=1 z=1.3\npoint 2 lin cartesian x=-0.1\n");
  fs::create_directories(d / "foreign");
  write(d / "foreign" / "notes.txt", "mine\n");
  write(d / "afile", "a file\n");
  // Terminal controls (ESC: retitle, clear; BEL; BS) in the program's name and a point's description.
  std::string paper = test::slurp(fs::path(KUKA_KDL_SOURCE_DIR) / "programs" / "kr16ks_welding_paper.weld");
  paper = replaced(paper, "program: KR-16KS", "program: \x1b]0;owned\x07\x1b[2J\x08\x08KR-16KS");
  const std::size_t desc = paper.find("\n  description: ");
  paper.insert(desc + 16, "\x1b[31m\x7f");
  write(d / "controls.weld", paper);
}

// No raw control byte (but newline and tab) and no invalid UTF-8 byte in \p text.
void expectPrintable(const std::string& text, const std::string& what) {
  for (const unsigned char c : text) {
    ASSERT_TRUE(c >= 0x20 || c == '\n' || c == '\t') << "raw control byte " << int(c) << " in " << what;
    ASSERT_TRUE(c != 0x7f && c != 0xff && c != 0xfe) << "raw byte " << int(c) << " in " << what;
  }
}

class Robust : public ::testing::TestWithParam<Hostile> {
 protected:
  void SetUp() override {
    d_ = fs::temp_directory_path() / ("kuka_kdl_robust_" + std::to_string(::getpid()) + "_" + GetParam().name);
    fs::remove_all(d_);
    fs::create_directories(d_ / "io");
    makeFixtures(d_);
  }
  void TearDown() override { fs::remove_all(d_); }

  CliResult run(const std::vector<std::string>& args, const std::string& stdin_path = "/dev/null",
                const std::vector<std::string>& env = {}) const {
    CliRun r;
    for (const std::string& a : args) r.args.push_back(replaced(a, "@D", d_.string()));
    r.stdin_path = replaced(stdin_path, "@D", d_.string());
    r.cwd = d_.string();
    r.env = env;
    r.out_dir = (d_ / "io").string();
    r.timeout = 120;
    return test::runCli(r);
  }

  fs::path d_;
};

TEST_P(Robust, ExitCodeCulpritNoAbortNoHangOutputIntact) {
  Hostile h = GetParam();
  // A good earlier run for the cases that write into its folder: it must survive them.
  std::map<std::string, std::map<std::string, std::string>> before;
  for (std::string& a : h.args)
    for (const auto& [tag, folder, cmd] :
         {std::tuple<const char*, const char*, std::vector<std::string>>{
              "@WELD", "weld_good", {"weld", "--no-plot", "--dt", "0.05", "--out"}},
          {"@TRAJ", "traj_good", {"trajectory", "kr6", "--speed", "1", "--dt", "0.01", "--out"}}})
      if (a.find(tag) != std::string::npos) {
        const fs::path good = d_ / folder;
        if (!before.count(good.string())) {
          std::vector<std::string> args = cmd;
          args.push_back(good.string());
          const CliResult g = run(args);
          ASSERT_EQ(g.code, 0) << g.err;
          before[good.string()] = test::snapshot(good);
          ASSERT_FALSE(before[good.string()].empty());
        }
        a = replaced(a, tag, good.string());
      }
  const CliResult r = run(h.args, h.stdin_path, h.env);
  std::string cmd;
  for (const std::string& a : h.args) cmd += " " + a;
  SCOPED_TRACE("kuka-kdl" + cmd + "\nstderr: " + r.err);
  EXPECT_FALSE(r.timed_out) << "no answer within the time bound";
  EXPECT_EQ(r.signal, 0) << "killed by a signal (an abort?)";
  EXPECT_EQ(r.code, h.code);
  for (const std::string& c : h.culprits) EXPECT_NE(r.err.find(c), std::string::npos) << "stderr does not name: " << c;
  expectPrintable(r.err, "stderr");
  expectPrintable(r.out, "stdout");
  if (h.json) EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out.substr(0, 300);
  for (const auto& [folder, files] : before) EXPECT_EQ(test::snapshot(folder), files) << folder << " changed";
  for (const auto& e : fs::directory_iterator(d_))  // no temporary folder left beside the outputs
    EXPECT_EQ(e.path().filename().string().find(".kuka-kdl-tmp."), std::string::npos) << e.path();
  if (h.extra) h.extra(d_, r);
}

const std::string kZero = "/dev/zero";

const auto noEscape = [](const fs::path& d, const CliResult&) {
  EXPECT_FALSE(fs::exists(d.parent_path().parent_path() / "escaped"));
  EXPECT_FALSE(fs::exists(d.parent_path() / "escaped"));
  EXPECT_TRUE(fs::exists(d / "trajectory__.._.._escaped" / "summary.json"));
};
const auto jsonFile = [](const std::string& file) {
  return [file](const fs::path& d, const CliResult&) {
    EXPECT_TRUE(nlohmann::json::accept(test::slurp(d / file))) << file;
  };
};
const auto shortNumbers = [](const fs::path&, const CliResult& r) {
  std::size_t run = 0, longest = 0;
  for (const char c : r.err)
    longest = std::max(longest, run = std::isdigit(static_cast<unsigned char>(c)) ? run + 1 : 0);
  EXPECT_LT(longest, 20u) << "a number of " << longest << " digits";
};

// MODEL: not a regular file, endless stdin, binary and non-UTF-8 names.
std::vector<Hostile> modelCases() {
  return {
      {"fk_model_directory", {"fk", "@D/dir", "-q", "0"}, 2, {"dir'", "is a directory"}},
      {"fk_model_device", {"fk", kZero, "-q", "0"}, 2, {"'/dev/zero'", "is a device"}},
      {"fk_model_fifo", {"fk", "@D/fifo", "-q", "0"}, 2, {"fifo'", "FIFO"}},
      {"fk_model_endless_stdin", {"fk", "-", "-q", "0"}, 2, {"stdin", "larger than 256 MiB"}, kZero},
      {"fk_model_missing", {"fk", "@D/none.urdf", "-q", "0"}, 2, {"none.urdf", "no such file"}},
      {"fk_non_utf8_names_json",
       {"fk", "@D/bad_name.urdf", "-q", "0,0,0,0,0,0", "--tip", "flange", "--json"},
       0,
       {},
       "/dev/null",
       true},
      {"fk_non_utf8_path_json", {"fk", "@D/r\xff.urdf", "-q", "0,0,0,0,0,0", "--json"}, 0, {}, "/dev/null", true},
      {"fk_binary_tip", {"fk", "kr6", "-q", "0,0,0,0,0,0", "--tip", "t\x1b[2J\xff"}, 2, {"t\\x1B[2J\\xFF"}},
      {"fk_joint_nan", {"fk", "kr6", "-q", "0,nan,0,0,0,0"}, 2, {"--joints", "'nan' is not a finite number"}},
      {"fk_joint_overflow", {"fk", "kr6", "-q", "0,1e999,0,0,0,0"}, 2, {"--joints", "'1e999' is out of range"}},
      {"fk_joint_hex", {"fk", "kr6", "-q", "0,0x10,0,0,0,0"}, 2, {"--joints", "'0x10'"}},
      {"fk_joint_subnormal", {"fk", "kr6", "-q", "0,1e-310,0,0,0,0", "--json"}, 0, {}, "/dev/null", true},
      {"fk_joint_long_binary", {"fk", "kr6", "-q", std::string(100000, '\xff')}, 2, {"--joints", "\\xFF"}},
  };
}

// ik and dynamics
std::vector<Hostile> ikAndDynamicsCases() {
  return {
      {"ik_negative_status_turn",
       {"ik", "kr6", "--pose", "1000,0,1000,0,90,0", "--status", "-3", "--turn", "-3"},
       2,
       {"--status"}},
      {"ik_turn_out_of_range",
       {"ik", "kr6", "--pose", "1000,0,1000,0,90,0", "--status", "2", "--turn", "64"},
       2,
       {"--turn"}},
      {"ik_pose_inf", {"ik", "kr6", "--pose", "inf,0,1000,0,90,0"}, 2, {"--pose", "'inf'"}},
      {"ik_non_utf8_json",
       {"ik", "@D/bad_name.urdf", "--pose", "1000,0,1000,0,90,0", "--json"},
       0,
       {},
       "/dev/null",
       true},
      {"ik_model_fifo", {"ik", "@D/fifo", "--pose", "1000,0,1000,0,90,0"}, 2, {"FIFO"}},
      // dynamics
      {"dynamics_huge_velocity",
       {"dynamics", "kr6", "--joints", "0,0,0,0,0,0", "--qd", "1e200,1e200,1e200,1e200,1e200,1e200"},
       1,
       {"joint 'a", "not a finite"}},
      {"dynamics_payload_nan",
       {"dynamics", "kr6", "--joints", "0,0,0,0,0,0", "--payload", "nan"},
       2,
       {"--payload", "'nan'"}},
      {"dynamics_payload_overflow",
       {"dynamics", "kr6", "--joints", "0,0,0,0,0,0", "--payload", "1e999"},
       2,
       {"--payload", "out of range"}},
      {"dynamics_non_utf8_json",
       {"dynamics", "@D/bad_name.urdf", "--joints", "0,0,0,0,0,0", "--json"},
       0,
       {},
       "/dev/null",
       true},
      {"dynamics_model_device", {"dynamics", kZero, "--joints", "0"}, 2, {"is a device"}},
  };
}

// trajectory
std::vector<Hostile> trajectoryCases() {
  return {
      {"trajectory_non_utf8_out",
       {"trajectory", "kr6", "--speed", "1", "--dt", "0.01", "--out", "@D/d\xff", "--json"},
       0,
       {},
       "/dev/null",
       true,
       {},
       jsonFile("d\xff/summary.json")},
      {"trajectory_non_utf8_robot",
       {"trajectory", "@D/bad_name.urdf", "--speed", "1", "--dt", "0.01", "--json"},
       0,
       {},
       "/dev/null",
       true,
       {},
       jsonFile("trajectory_kr6__/summary.json")},
      {"trajectory_escaping_robot_name",
       {"trajectory", "@D/escape.urdf", "--speed", "1", "--dt", "0.01"},
       0,
       {},
       "/dev/null",
       false,
       {},
       noEscape},
      {"trajectory_tiny_dt",
       {"trajectory", "kr6", "--dt", "1e-300", "--out", "@TRAJ"},
       1,
       {"samples", "left as it was"},
       "/dev/null",
       false,
       {},
       shortNumbers},
      {"trajectory_speed_nan", {"trajectory", "kr6", "--speed", "nan", "--out", "@TRAJ"}, 2, {"--speed", "'nan'"}},
      {"trajectory_huge_payload",
       {"trajectory", "kr6", "--speed", "1", "--dt", "0.01", "--payload", "1.7e308", "--out", "@TRAJ"},
       1,
       {"joint a", "not finite", "left as it was"},
       "/dev/null",
       false,
       {},
       shortNumbers},
      {"trajectory_unreachable",
       {"trajectory", "kr6", "--to", "3,0,1", "--out", "@TRAJ"},
       1,
       {"out of reach", "left as it was"}},
      {"trajectory_plot_timeout",
       {"trajectory", "kr6", "--speed", "1", "--dt", "0.01", "--plot", "--out", "@TRAJ"},
       2,
       {"plot_trajectory.py did not finish within 0.001 s", "left as it was"},
       "/dev/null",
       false,
       {"KUKA_KDL_PLOT_TIMEOUT=0.001"}},
      {"trajectory_foreign_folder",
       {"trajectory", "kr6", "--speed", "1", "--dt", "0.01", "--out", "@D/foreign"},
       2,
       {"notes.txt", "which kuka-kdl does not write"},
       "/dev/null",
       false,
       {},
       [](const fs::path& d, const CliResult&) { EXPECT_EQ(test::slurp(d / "foreign" / "notes.txt"), "mine\n"); }},
      {"trajectory_out_is_a_file", {"trajectory", "kr6", "--out", "@D/afile"}, 2, {"afile", "not a folder"}},
      {"trajectory_out_root", {"trajectory", "kr6", "--out", "/"}, 2, {"--out /"}},
  };
}

// validate: I/O errors on stderr, stdout empty
std::vector<Hostile> validateAndInertiaCases() {
  return {
      {"validate_endless_stdin",
       {"validate", "-"},
       2,
       {"stdin", "larger than 256 MiB"},
       kZero,
       false,
       {},
       [](const fs::path&, const CliResult& r) { EXPECT_EQ(r.out, ""); }},
      {"validate_device",
       {"validate", kZero},
       2,
       {"is a device"},
       "/dev/null",
       false,
       {},
       [](const fs::path&, const CliResult& r) { EXPECT_EQ(r.out, ""); }},
      {"validate_directory",
       {"validate", "@D/dir", "--json"},
       2,
       {"is a directory"},
       "/dev/null",
       false,
       {},
       [](const fs::path&, const CliResult& r) { EXPECT_EQ(r.out, ""); }},
      {"validate_fifo", {"validate", "@D/fifo"}, 2, {"FIFO"}},
      {"validate_missing",
       {"validate", "@D/none.urdf"},
       2,
       {"none.urdf", "no such file"},
       "/dev/null",
       false,
       {},
       [](const fs::path&, const CliResult& r) { EXPECT_EQ(r.out, ""); }},
      {"validate_non_utf8_json",
       {"validate", "@D/bad_name.urdf", "--states", "10", "--json"},
       1,
       {},
       "/dev/null",
       true},
      // inertia
      {"inertia_solids_device", {"inertia", "kr6", "--solids", kZero}, 2, {"--solids", "is a device"}},
      {"inertia_solids_directory", {"inertia", "kr6", "--solids", "@D/dir"}, 2, {"--solids", "is a directory"}},
      {"inertia_solids_fifo", {"inertia", "kr6", "--solids", "@D/fifo"}, 2, {"--solids", "FIFO"}},
      {"inertia_urdf_device", {"inertia", kZero}, 2, {"is a device"}},
  };
}

// weld
std::vector<Hostile> weldCases() {
  return {
      {"weld_program_device", {"weld", kZero, "--out", "@WELD"}, 2, {"PROGRAM", "is a device"}},
      {"weld_program_directory", {"weld", "@D/dir"}, 2, {"PROGRAM", "is a directory"}},
      {"weld_program_fifo", {"weld", "@D/fifo", "--out", "@WELD"}, 2, {"PROGRAM", "FIFO"}},
      {"weld_program_endless_stdin", {"weld", "-", "--out", "@WELD"}, 2, {"PROGRAM", "larger than 8 MiB"}, kZero},
      {"weld_program_binary", {"weld", "@D/binary.weld", "--out", "@WELD"}, 2, {"binary.weld:1", "\\x1B[31m", "\\xFF"}},
      {"weld_program_non_utf8_name_json", {"weld", "@D/nonutf8.weld", "--no-plot", "--json"}, 0, {}, "/dev/null", true},
      {"weld_non_utf8_out",
       {"weld", "--no-plot", "--dt", "0.05", "--out", "@D/w\xff", "--json"},
       0,
       {},
       "/dev/null",
       true,
       {},
       jsonFile("w\xff/summary.json")},
      {"weld_payload_nan", {"weld", "--payload", "nan", "--out", "@WELD"}, 2, {"--payload", "'nan'"}},
      {"weld_payload_inf", {"weld", "--payload", "inf"}, 2, {"--payload", "'inf'"}},
      {"weld_payload_negative", {"weld", "--payload", "-1"}, 2, {"--payload"}},
      {"weld_dt_nan", {"weld", "--dt", "nan"}, 2, {"--dt"}},
      {"weld_tiny_dt",
       {"weld", "--dt", "1e-300", "--out", "@WELD"},
       1,
       {"samples", "left as it was"},
       "/dev/null",
       false,
       {},
       shortNumbers},
      {"weld_unsolvable_status", {"weld", "--status", "3", "--no-plot", "--out", "@WELD"}, 1, {"left as it was"}},
      {"weld_unreachable", {"weld", "--placement", "3000,0,0,0,0,0", "--out", "@WELD"}, 1, {"left as it was"}},
      {"weld_status_negative", {"weld", "--status", "-3", "--out", "@WELD"}, 2, {"--status"}},
      {"weld_bad_krl_name", {"weld", "--krl-name", "9lives", "--out", "@WELD"}, 2, {"--krl-name"}},
      {"weld_plot_timeout",
       {"weld", "--dt", "0.05", "--out", "@WELD"},
       2,
       {"plot_weld.py did not finish", "left as it was"},
       "/dev/null",
       false,
       {"KUKA_KDL_PLOT_TIMEOUT=0.001"}},
      {"weld_plot_timeout_env_bad",
       {"weld", "--dt", "0.05", "--out", "@WELD"},
       2,
       {"KUKA_KDL_PLOT_TIMEOUT 'soon'"},
       "/dev/null",
       false,
       {"KUKA_KDL_PLOT_TIMEOUT=soon"}},
      {"weld_foreign_folder",
       {"weld", "--no-plot", "--dt", "0.05", "--out", "@D/foreign"},
       2,
       {"notes.txt"},
       "/dev/null",
       false,
       {},
       [](const fs::path& d, const CliResult&) { EXPECT_EQ(test::slurp(d / "foreign" / "notes.txt"), "mine\n"); }},
      {"weld_huge_payload",
       {"weld", "--no-plot", "--payload", "1e300", "--out", "@D/heavy"},
       1,
       {},
       "/dev/null",
       false,
       {},
       shortNumbers},
  };
}

// terminal controls and invalid UTF-8 from the user's files: escaped in every text output
std::vector<Hostile> terminalCases() {
  return {
      {"fk_non_utf8_names_text", {"fk", "@D/bad_name.urdf", "-q", "0,0,0,0,0,0", "--tip", "flange"}, 0, {}},
      {"validate_non_utf8_names_text", {"validate", "@D/bad_name.urdf", "--states", "10"}, 1, {}},
      {"weld_controls_text", {"weld", "@D/controls.weld", "--no-plot", "--dt", "0.05"}, 0, {}},
      {"weld_controls_out",
       {"weld", "@D/controls.weld", "--no-plot", "--dt", "0.05", "--krl-name", "ctrl", "--out", "@D/ctrl"},
       0,
       {},
       "/dev/null",
       false,
       {},
       [](const fs::path& d, const CliResult& r) {
         for (const char* f : {"summary.txt", "ctrl.src", "ctrl.dat"}) expectPrintable(test::slurp(d / "ctrl" / f), f);
         EXPECT_NE(test::slurp(d / "ctrl" / "summary.txt").find("\\x1B]0;owned\\x07"), std::string::npos);
         EXPECT_NE(test::slurp(d / "ctrl" / "ctrl.src").find("; \\x1B[31m\\x7F"), std::string::npos);
         EXPECT_NE(r.out.find("\\x1B[2J\\x08\\x08KR-16KS"), std::string::npos) << r.out.substr(0, 200);
       }},
      {"trajectory_non_utf8_name_out",
       {"trajectory", "@D/bad_name.urdf", "--speed", "1", "--dt", "0.01", "--out", "@D/tr"},
       0,
       {},
       "/dev/null",
       false,
       {},
       [](const fs::path& d, const CliResult&) {
         expectPrintable(test::slurp(d / "tr" / "summary.txt"), "summary.txt");
       }},
      {"reach_non_utf8_name_out",
       {"reach", "@D/bad_name.urdf", "--resolution", "0.4", "--no-plot", "--out", "@D/rc"},
       0,
       {},
       "/dev/null",
       false,
       {},
       [](const fs::path& d, const CliResult&) {
         expectPrintable(test::slurp(d / "rc" / "summary.txt"), "summary.txt");
       }},
      {"dynamics_non_utf8_names_text", {"dynamics", "@D/bad_name.urdf", "--joints", "0,0,0,0,0,0"}, 0, {}},
  };
}

// --out - : a folder is not a stream
std::vector<Hostile> outDashAndCommandLineCases() {
  return {
      {"weld_out_dash", {"weld", "--no-plot", "--out", "-"}, 2, {"--out -", "not a stream"}},
      {"reach_out_dash", {"reach", "kr6", "--resolution", "0.4", "--out", "-"}, 2, {"--out -", "not a stream"}},
      // the command line itself
      {"unknown_subcommand_binary",
       {"fr\xff\x1b"
        "b"},
       2,
       {"\\xFF\\x1B"}},
      {"unknown_option_binary", {"weld", "--\x01\xfe"}, 2, {"\\x01\\xFE"}},
  };
}

std::vector<Hostile> cases() {
  std::vector<Hostile> all;
  for (auto group : {modelCases, ikAndDynamicsCases, trajectoryCases, validateAndInertiaCases, weldCases, terminalCases,
                     outDashAndCommandLineCases})
    for (Hostile& h : group()) all.push_back(std::move(h));
  return all;
}

INSTANTIATE_TEST_SUITE_P(Cli, Robust, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Hostile>& i) { return i.param.name; });

// inertia --write writes through a symbolic link (the target gets the new values) and keeps the mode.
TEST(InertiaWrite, ThroughASymlinkKeepingTheMode) {
  const fs::path d = fs::temp_directory_path() / ("kuka_kdl_inertia_link_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d / "real" / "solids");
  fs::create_directories(d / "link" / "solids");
  fs::copy_file(test::urdfPath("kr16ks.urdf"), d / "real" / "r.urdf");
  std::string solids = test::slurp(test::urdfPath("solids/kr16ks.json"));
  const std::size_t at = solids.find("\"mass\": 20.0");
  ASSERT_NE(at, std::string::npos);
  solids.replace(at, 12, "\"mass\": 21.0");
  write(d / "link" / "solids" / "r.json", solids);
  fs::create_symlink(d / "real" / "r.urdf", d / "link" / "r.urdf");
  ASSERT_EQ(::chmod((d / "real" / "r.urdf").c_str(), 0640), 0);
  CliRun r;
  r.args = {"inertia", (d / "link" / "r.urdf").string(), "--write"};
  r.out_dir = d.string();
  const CliResult res = test::runCli(r);
  ASSERT_EQ(res.code, 0) << res.err;
  EXPECT_TRUE(fs::is_symlink(d / "link" / "r.urdf")) << "the link was replaced by a file";
  EXPECT_NE(test::slurp(d / "real" / "r.urdf").find("<mass value=\"21\"/>"), std::string::npos)
      << "the target kept its old values";
  struct stat st {};
  ASSERT_EQ(::stat((d / "real" / "r.urdf").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  for (const auto& e : fs::directory_iterator(d / "real"))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  fs::remove_all(d);
}

// A process id that no process has any more: a child that has exited and been reaped.
pid_t goneProcessId() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

// The temporaries that killed runs left beside an output file (ik --batch --out FILE, view --out FILE:
// one AtomicFile) are removed by the next run for that file: ours whose process is gone, and those of
// versions before 0.7 (".NAME.tmp.XXXXXX") an hour old; a live run's, a fresh old one and another
// file's are left alone.
TEST(StaleTemporaries, RemovedByTheNextRunForTheSameFile) {
  const fs::path d = fs::temp_directory_path() / ("kuka_kdl_stale_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  write(d / "targets.txt", "1000,0,1000,0,90,0\n");
  const std::string gone = std::to_string(goneProcessId()), alive = std::to_string(::getpid());
  for (const std::string out : {"res.csv", "v.html"}) {
    const std::vector<std::string> stale = {"." + out + ".kuka-kdl-tmp." + gone + ".Ab12Cd", "." + out + ".tmp.Zz9Yy8"};
    const std::vector<std::string> kept = {"." + out + ".kuka-kdl-tmp." + alive + ".Ab12Cd", "." + out + ".tmp.Qq7Ww6",
                                           ".other" + out + ".kuka-kdl-tmp." + gone + ".Ab12Cd"};
    for (const auto& n : stale) write(d / n, std::string(1000, 'x'));
    for (const auto& n : kept) write(d / n, "y");
    const auto two_hours_ago = fs::file_time_type::clock::now() - std::chrono::hours(2);
    fs::last_write_time(d / stale[1], two_hours_ago);
    CliRun r;
    r.args = out == "res.csv" ? std::vector<std::string>{"ik",
                                                         "kr6",
                                                         "--pose-format",
                                                         "kuka",
                                                         "--batch",
                                                         (d / "targets.txt").string(),
                                                         "--out",
                                                         (d / out).string()}
                              : std::vector<std::string>{"view", "kr6", "--out", (d / out).string()};
    r.out_dir = d.string();
    const CliResult res = test::runCli(r);
    ASSERT_EQ(res.code, 0) << res.err;
    EXPECT_TRUE(fs::exists(d / out));
    for (const auto& n : stale) EXPECT_FALSE(fs::exists(d / n)) << n << " (stale) was left";
    for (const auto& n : kept) EXPECT_TRUE(fs::exists(d / n)) << n << " was removed";
  }
  fs::remove_all(d);
}

// `ik --batch --out -` writes to stdout (no file named '-'), as without --out.
TEST(OutDash, IkBatchWritesToStdout) {
  const fs::path d = fs::temp_directory_path() / ("kuka_kdl_out_dash_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d / "io");
  write(d / "targets.txt", "1000,0,1000,0,90,0\n1200,0,900,0,90,0\n");
  const auto batch = [&](std::vector<std::string> extra) {
    CliRun r;
    r.args = {"ik", "kr6", "--pose-format", "kuka", "--batch", (d / "targets.txt").string()};
    r.args.insert(r.args.end(), extra.begin(), extra.end());
    r.cwd = d.string();
    r.out_dir = (d / "io").string();
    return test::runCli(r);
  };
  const CliResult plain = batch({}), dash = batch({"--out", "-"});
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(dash.code, 0) << dash.err;
  EXPECT_EQ(dash.out, plain.out);
  EXPECT_EQ(std::count(plain.out.begin(), plain.out.end(), '\n'), 3);
  EXPECT_FALSE(fs::exists(d / "-"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace kuka_kdl
