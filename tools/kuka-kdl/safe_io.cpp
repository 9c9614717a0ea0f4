#include "safe_io.hpp"

#include "data_dirs.hpp"

#include "cli_common.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <random>
#include <thread>

namespace kuka_kdl::cli {

namespace fs = std::filesystem;

namespace {

std::string errnoText(int e) {
  return std::strerror(e);
}

// The file's directory and name, for temporaries beside it.
std::string dirOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}
std::string nameOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

mode_t currentUmask() {
  const mode_t m = ::umask(0);
  ::umask(m);
  return m;
}

std::string randomSuffix() {
  static std::mt19937_64 rng(std::random_device{}() ^ static_cast<std::uint64_t>(::getpid()));
  char buf[24];
  std::snprintf(buf, sizeof buf, "%08llx", static_cast<unsigned long long>(rng() & 0xffffffffULL));
  return buf;
}

// Whether \p name is a temporary "<prefix>PID.<rest>" whose process is gone (a killed run's).
bool leftByAGoneProcess(const std::string& name, const std::string& prefix) {
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  const std::string pid_text = name.substr(prefix.size(), name.find('.', prefix.size()) - prefix.size());
  char* end = nullptr;
  const long pid = std::strtol(pid_text.c_str(), &end, 10);
  if (end == pid_text.c_str() || pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

constexpr const char* kStagingTag = ".kuka-kdl-tmp.";

}  // namespace

std::string readInput(const std::string& path, std::size_t cap, const std::string& what) {
  std::string data;
  const core::Result r = core::readFile(path, data, cap, what, /*dash_is_stdin=*/true);
  if (!r) throw UsageError(r.message);
  return data;
}

std::string printable(const std::string& text, std::size_t max_bytes) {
  return core::shownText(text, max_bytes);
}

class PrintableStdout::Filter : public std::streambuf {
 public:
  explicit Filter(std::streambuf* sink) : sink_(sink) { setp(buf_, buf_ + sizeof buf_); }
  bool drain(bool complete) {  // what is buffered, escaped, to the sink; an incomplete UTF-8 tail kept
    const std::string_view pending(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    std::string out;
    const std::size_t used = core::appendPrintable(out, pending, core::Lines::kept, complete);
    const std::size_t rest = pending.size() - used;
    std::memmove(buf_, pbase() + used, rest);
    setp(buf_, buf_ + sizeof buf_);
    pbump(static_cast<int>(rest));
    return sink_->sputn(out.data(), static_cast<std::streamsize>(out.size())) ==
           static_cast<std::streamsize>(out.size());
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain(false)) return traits_type::eof();
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
    return ch;
  }
  int sync() override { return drain(false) && sink_->pubsync() == 0 ? 0 : -1; }

 private:
  std::streambuf* sink_;
  char buf_[1 << 14];
};

PrintableStdout::PrintableStdout()
    : filter_(std::make_unique<Filter>(std::cout.rdbuf())), previous_(std::cout.rdbuf(filter_.get())) {}

PrintableStdout::~PrintableStdout() {
  filter_->drain(true);
  std::cout.rdbuf(previous_);
  std::cout.flush();
}

namespace {

// Temporaries of \p target beside it that no run is writing any more: ours (".NAME.kuka-kdl-tmp.PID.*")
// whose process is gone, and those of versions before 0.7 (".NAME.tmp.XXXXXX") untouched for an hour.
void removeStaleTemporaries(const std::string& target) {
  const std::string name = "." + nameOf(target).substr(0, 180);
  const std::string ours = name + kStagingTag, old = name + ".tmp.";
  std::error_code ec;
  const auto hour_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (fs::directory_iterator it(dirOf(target), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    std::error_code e;
    bool stale = false;
    if (n.compare(0, ours.size(), ours) == 0) {
      stale = leftByAGoneProcess(n, ours);
    } else if (n.size() == old.size() + 6 && n.compare(0, old.size(), old) == 0) {
      stale = it->is_regular_file(e) && it->last_write_time(e) < hour_ago && !e;
    }
    if (stale && it->is_regular_file(e)) fs::remove(it->path(), e);
  }
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path, std::string label) : label_(std::move(label)) {
  if (path.empty()) throw UsageError(label_ + ": empty file name");
  target_ = path;
  struct stat lst {};
  if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {  // write through the link
    char* real = ::realpath(path.c_str(), nullptr);
    if (!real) throw UsageError(label_ + ": cannot follow the symbolic link (" + errnoText(errno) + ")");
    target_ = real;
    std::free(real);
  }
  existed_ = ::stat(target_.c_str(), &st_) == 0;
  if (existed_ && !S_ISREG(st_.st_mode))
    throw UsageError(label_ + ": " + core::nonRegularReason(target_) + ", not replaced");
  removeStaleTemporaries(target_);
  tmp_ = dirOf(target_) + "/." + nameOf(target_).substr(0, 180) + kStagingTag + std::to_string(::getpid()) + ".XXXXXX";
  fd_ = ::mkostemp(tmp_.data(), O_CLOEXEC);
  if (fd_ < 0) {
    tmp_.clear();
    throw UsageError(label_ + ": cannot write (" + errnoText(errno) + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty() && !committed_) ::unlink(tmp_.c_str());
}

void AtomicFile::write(std::string_view text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw UsageError(label_ + ": write failed (" + errnoText(n < 0 ? errno : ENOSPC) + ")");
    done += static_cast<std::size_t>(n);
  }
}

void AtomicFile::commit() {
  // mkostemp makes 0600: an existing file keeps its mode (and owner, where allowed); a new one gets
  // 0666 less the umask, as any other new file.
  const mode_t mode = existed_ ? (st_.st_mode & 07777) : (0666 & ~currentUmask());
  if (existed_ && (st_.st_uid != ::geteuid() || st_.st_gid != ::getegid())) {
    [[maybe_unused]] const int ignored = ::fchown(fd_, st_.st_uid, st_.st_gid);  // only root or a member may
  }
  if (::fchmod(fd_, mode) != 0) throw UsageError(label_ + ": cannot set the mode (" + errnoText(errno) + ")");
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) throw UsageError(label_ + ": write failed (" + errnoText(errno) + ")");
  if (::rename(tmp_.c_str(), target_.c_str()) != 0)
    throw UsageError(label_ + ": cannot replace the file (" + errnoText(errno) + ")");
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile file(path, path);
  file.write(content);
  file.commit();
}

OutputDir::OutputDir(const std::string& dir, std::string option, std::function<bool(const std::string&)> ours)
    : shown_(dir), option_(std::move(option)) {
  const std::string label = option_ + " " + printable(shown_);
  if (dir.empty()) throw UsageError(option_ + ": empty folder name");
  if (dir == "-") throw UsageError(label + ": the output is a folder of files, not a stream: give a folder name");
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(dir), ec).lexically_normal();
  if (ec) throw UsageError(label + ": " + ec.message());
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();  // "a/b/"
  struct stat lst {};
  if (::lstat(p.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {  // a link to a folder: the folder is replaced
    p = fs::canonical(p, ec);
    if (ec) throw UsageError(label + ": cannot follow the symbolic link (" + ec.message() + ")");
  }
  if (p == p.root_path() || p.filename() == "." || p.filename() == "..")
    throw UsageError(label + ": not a folder that a run can replace");
  target_ = p.string();
  const fs::file_status status = fs::status(p, ec);
  existed_ = fs::exists(status);
  if (existed_) {
    if (!fs::is_directory(status)) throw UsageError(label + ": exists and is not a folder");
    for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      // Our outputs, and the temporaries that versions before 0.2.1 left beside them.
      const std::size_t tmp = name.find(".tmp.");
      const bool ours_name = ours(name) || (tmp != std::string::npos && ours(name.substr(0, tmp)));
      if (!ours_name || !it->is_regular_file(ec))
        throw UsageError(label + ": the folder holds '" + printable(name) +
                         "', which kuka-kdl does not write; a run replaces the whole folder, so give a new or "
                         "empty folder, or one that a previous run wrote");
    }
    if (ec) throw UsageError(label + ": cannot list the folder (" + ec.message() + ")");
  }
  const fs::path parent = p.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw UsageError(label + ": cannot create " + printable(parent.string()) + " (" + ec.message() + ")");
  // Temporaries of runs that were killed (their process is gone) are removed; others are left alone.
  const std::string prefix = "." + p.filename().string().substr(0, 100) + kStagingTag;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (leftByAGoneProcess(name, prefix)) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
  staging_ = (parent / (prefix + std::to_string(::getpid()) + "." + randomSuffix())).string();
  if (::mkdir(staging_.c_str(), 0777) != 0)
    throw UsageError(label + ": cannot create a folder beside it (" + errnoText(errno) + ")");
  struct stat st {};
  if (existed_ && ::stat(target_.c_str(), &st) == 0) ::chmod(staging_.c_str(), st.st_mode & 07777);
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void OutputDir::write(const std::string& name, const std::string& content) {
  writeFileAtomically(staging_ + "/" + name, content);
  names_.push_back(name);
}

void OutputDir::commit() {
  const std::string label = option_ + " " + printable(shown_);
  if (::rename(staging_.c_str(), target_.c_str()) == 0) {  // DIR did not exist, or was empty
    committed_ = true;
    return;
  }
  const int first = errno;
  if (first != EEXIST && first != ENOTEMPTY)
    throw UsageError(label + ": cannot move the new files in (" + errnoText(first) + ")");
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
    const int e = errno;
    if (e != EINVAL && e != ENOSYS) throw UsageError(label + ": cannot swap the new files in (" + errnoText(e) + ")");
    // A file system without RENAME_EXCHANGE: the old set aside, the new one in (two renames).
    const std::string aside = staging_ + ".old";
    if (::rename(target_.c_str(), aside.c_str()) != 0)
      throw UsageError(label + ": cannot move the previous files aside (" + errnoText(errno) + ")");
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int e2 = errno;
      ::rename(aside.c_str(), target_.c_str());
      throw UsageError(label + ": cannot move the new files in (" + errnoText(e2) + ")");
    }
    committed_ = true;
    std::error_code ignored;
    fs::remove_all(aside, ignored);
    return;
  }
  committed_ = true;  // the staging name now holds the previous set
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

std::vector<std::string> OutputDir::written() const {
  std::vector<std::string> out;
  if (!committed_) return out;
  const std::string base = shown_.size() > 1 && shown_.back() == '/' ? shown_.substr(0, shown_.size() - 1) : shown_;
  for (const std::string& n : names_) out.push_back(base + "/" + n);
  return out;
}

std::string OutputDir::keptMessage() const {
  return option_ + " " + printable(shown_) + ": left as it was (" +
         (existed_ ? "the previous run's files" : "not created") + "); nothing of this run was written";
}

namespace {

// The plot script, in the scripts/ folder of the tool's data. \throws UsageError when it is not there.
std::string findPlotScript(const std::string& script) {
  if (const std::optional<std::string> path = findDataFile("scripts/" + script)) return *path;
  throw UsageError("plots: " + script + " not found (in the scripts/ folder of " + dataDirsText() + ")");
}

// $KUKA_KDL_PLOT_TIMEOUT (seconds) or 120.
double plotTimeout() {
  double timeout = 120;
  if (const char* env = std::getenv("KUKA_KDL_PLOT_TIMEOUT")) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end == env || *end != '\0' || !(v > 0) || !std::isfinite(v))
      throw UsageError("KUKA_KDL_PLOT_TIMEOUT '" + printable(env) + "': not a number of seconds > 0");
    timeout = v;
  }
  return timeout;
}

// Starts `python path dir` with stdout and stderr into a pipe; returns its pid, \p read_end the pipe.
pid_t startPlot(const std::string& python, const std::string& path, const std::string& dir, const std::string& script,
                int& read_end) {
  int pipefd[2];
  if (::pipe2(pipefd, O_CLOEXEC) != 0)
    throw UsageError("plots: cannot start " + script + " (" + errnoText(errno) + ")");
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipefd[0]);
    ::close(pipefd[1]);
    throw UsageError("plots: cannot start " + script + " (" + errnoText(errno) + ")");
  }
  if (pid == 0) {  // the child: dies with kuka-kdl; stdout and stderr into the pipe; no stdin
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::dup2(pipefd[1], 1);
    ::dup2(pipefd[1], 2);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    const char* argv[] = {python.c_str(), path.c_str(), dir.c_str(), nullptr};
    ::execvp(argv[0], const_cast<char* const*>(argv));
    const std::string msg = "cannot run " + python + ": " + errnoText(errno) + "\n";
    [[maybe_unused]] const ssize_t ignored = ::write(2, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(pipefd[1]);
  read_end = pipefd[0];
  return pid;
}

// The plot's deadline: now + a timeout in (fractional) seconds.
using Deadline = decltype(std::chrono::steady_clock::now() + std::chrono::duration<double>(1));

// Reads the script's messages (their last 64 KiB) until the pipe closes or the deadline passes (then
// true: timed out). Closes \p fd.
bool readPlotOutput(int fd, Deadline deadline, std::string& output) {
  bool timed_out = false;
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count() + 1, 1000)));
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;
    char buf[4096];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    output.append(buf, static_cast<std::size_t>(n));
    if (output.size() > 65536) output.erase(0, output.size() - 65536);
  }
  ::close(fd);
  return timed_out;
}

// Waits for \p pid until the deadline (then true: timed out); \p status its wait status.
bool waitPlot(pid_t pid, Deadline deadline, bool timed_out, int& status) {
  // The pipe closed: the script is done, or about to be (it may still be running: the same deadline).
  while (!timed_out) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid || (w < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() >= deadline)
      timed_out = true;
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return timed_out;
}

}  // namespace

void runPlotScript(const std::string& script, const std::string& dir) {
  const std::string path = findPlotScript(script);
  const double timeout = plotTimeout();
  // Debian's interpreter before whatever python3 is first on PATH (pyenv's has no matplotlib).
  struct stat st {};
  const std::string python = ::stat("/usr/bin/python3", &st) == 0 ? "/usr/bin/python3" : "python3";
  int read_end = -1;
  const pid_t pid = startPlot(python, path, dir, script, read_end);
  std::string output;  // the script's messages, its last 64 KiB
  const Deadline deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  int status = 0;
  const bool timed_out = waitPlot(pid, deadline, readPlotOutput(read_end, deadline, output), status);
  if (timed_out) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    char t[32];
    std::snprintf(t, sizeof t, "%g", timeout);
    throw UsageError("plots: " + script + " did not finish within " + t +
                     " s and was stopped ($KUKA_KDL_PLOT_TIMEOUT sets the limit)");
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    if (!output.empty()) std::fputs(printable(output).c_str(), stderr);  // warnings
    return;
  }
  while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
  const std::string last = output.substr(output.rfind('\n') == std::string::npos ? 0 : output.rfind('\n') + 1);
  const std::string how = WIFEXITED(status) ? "exited with code " + std::to_string(WEXITSTATUS(status))
                                            : "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                                                  ::strsignal(WTERMSIG(status)) + ")";
  throw UsageError("plots: " + python + " " + script + " " + how + (last.empty() ? "" : ": " + printable(last, 1000)));
}

std::string safeFileName(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (out.size() >= 64) break;
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || (c == '.' && !out.empty());
    out += keep ? c : '_';
  }
  if (out.find_first_not_of('_') == std::string::npos) return "unnamed";
  return out;
}

}  // namespace kuka_kdl::cli
