// Running kuka-kdl from the CLI tests: argv passed as bytes (no shell), stdin from a file, a working
// folder, extra environment, a time bound (the process group is killed past it), and the files of a
// folder as a snapshot (name -> content) to compare before and after a run.
#pragma once

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace kuka_kdl::test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct CliResult {
  int code = -1;   ///< exit code; -1 if it did not exit normally
  int signal = 0;  ///< the signal that ended it (SIGABRT for an abort)
  bool timed_out = false;
  double seconds = 0;
  std::string out, err;
};

struct CliRun {
  std::vector<std::string> args;  ///< after the program name
  std::string stdin_path = "/dev/null";
  std::string cwd;               ///< empty: the test's own
  std::vector<std::string> env;  ///< NAME=VALUE, added to the environment
  double timeout = 60;           ///< seconds
  std::string out_dir;           ///< where stdout and stderr go (files)
};

/// Starts kuka-kdl in its own process group; returns its pid.
inline pid_t startCli(const CliRun& r) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  ::setpgid(0, 0);
  const int in = ::open(r.stdin_path.c_str(), O_RDONLY);
  const int out = ::open((r.out_dir + "/stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = ::open((r.out_dir + "/stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || err < 0) ::_exit(120);
  ::dup2(in, 0);
  ::dup2(out, 1);
  ::dup2(err, 2);
  if (!r.cwd.empty() && ::chdir(r.cwd.c_str()) != 0) ::_exit(121);
  for (const std::string& e : r.env) ::putenv(const_cast<char*>(e.c_str()));
  std::vector<char*> argv{const_cast<char*>(KUKA_KDL_CLI)};
  for (const std::string& a : r.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(KUKA_KDL_CLI, argv.data());
  ::_exit(122);
}

/// Waits for \p pid at most \p timeout seconds; past it, kills its process group.
inline CliResult waitCli(pid_t pid, const CliRun& r, std::chrono::steady_clock::time_point start) {
  CliResult res;
  int status = 0;
  while (true) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > r.timeout) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      res.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(-pid, SIGKILL);  // anything it left behind (a plot subprocess)
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) res.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) res.signal = WTERMSIG(status);
  res.out = slurp(r.out_dir + "/stdout");
  res.err = slurp(r.out_dir + "/stderr");
  return res;
}

inline CliResult runCli(const CliRun& r) {
  const auto start = std::chrono::steady_clock::now();
  return waitCli(startCli(r), r, start);
}

/// Every regular file under \p dir (relative name -> content); empty if \p dir does not exist.
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    files[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : std::string("<not a file>");
  return files;
}

/// What `kuka-kdl ARGS` printed through the shell, and its exit code (-1: it did not exit normally).
struct ShellRun {
  int code;
  std::string out, err;
};

#ifdef KUKA_KDL_CLI
/// A test with a temporary folder of its own (removed after it) that runs `KUKA_KDL_CLI ARGS` through the
/// shell, standard input from a string, standard output and error into that folder.
class ShellCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kuka_kdl_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_suite()->name() + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  ShellRun run(const std::string& args, const std::string& stdin_text = "") const {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr", in = dir_ / "stdin";
    std::ofstream(in) << stdin_text;
    const std::string cmd =
        std::string(KUKA_KDL_CLI) + " " + args + " <" + in.string() + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }

  fs::path dir_;
};
#endif

}  // namespace kuka_kdl::test
