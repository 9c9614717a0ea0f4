// kuka-kdl ik: inverse kinematics by any of the library's solvers; exit 0 solved, 1 no solution. With
// --batch, many targets streamed through the batch API (exit 1 if any has no solution).
#include "cli_common.hpp"
#include "commands.hpp"

#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/conventions/status_turn.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/ik/factory.hpp>
#include <kuka_kdl/ik/solver_registry.hpp>
#include <kuka_kdl/model/robot_model.hpp>

#include <kuka_kdl/ik/batch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

namespace kuka_kdl::cli {

namespace {

namespace fs = std::filesystem;

struct IkArgs {
  std::string model;
  std::string pose, frame, xyz_rpy;
  std::string base, tip;  // empty: the defaults of loadChain
  std::string solver = "opw";
  std::vector<std::string> plugins;  // --plugin LIB.so, loaded before the solver is made
  std::string seed;
  std::string metric = "l2";
  int status = -1, turn = -1;
  bool all = false;
  bool degrees = false;
  bool json = false;
  std::string batch;        // --batch FILE|-
  std::string pose_format;  // --batch lines: "" or "frame" (16 numbers), "kuka" (X,Y,Z,A,B,C)
  int threads = -1;         // -1: not given (all cores)
  std::string out;          // --batch results into this file instead of stdout
  bool progress = false;
};

// The frame of 16 row-major numbers \p v; \p what names the argument or line in the messages.
KDL::Frame checkedFrame(const double* v, const std::string& what) {
  if (std::abs(v[12]) + std::abs(v[13]) + std::abs(v[14]) + std::abs(v[15] - 1) > 1e-9)
    throw UsageError(what + ": the last row must be 0,0,0,1");
  KDL::Rotation r(v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10]);
  // The solvers' own rule (ik::checkRotation: orthonormal within 1e-6, det +1), said here with the
  // argument's name.
  const ik::RotationCheck check = ik::checkRotation(r);
  if (!(check.orthonormality_error <= ik::Tolerances().target))
    throw UsageError(what + ": the rotation part is not orthonormal (largest error of RᵀR − I is " +
                     core::general(check.orthonormality_error, 3) + ", tolerance 1e-6)");
  if (!(check.det > 0))
    throw UsageError(what + ": the rotation part has determinant " + fixed(check.det, 3) +
                     ": a mirror frame, not a proper rotation (no arm reaches it)");
  return KDL::Frame(r, KDL::Vector(v[3], v[7], v[11]));
}

KDL::Frame parseTarget(const IkArgs& a) {
  const int given = !a.pose.empty() + !a.frame.empty() + !a.xyz_rpy.empty();
  if (given != 1) throw UsageError("give exactly one of --pose, --frame, --xyz-rpy");
  if (!a.pose.empty()) {
    const auto v = parseNumberList(a.pose, "--pose");
    if (v.size() != 6)
      throw UsageError("--pose: expected X,Y,Z,A,B,C (mm, deg), got " + std::to_string(v.size()) + " values");
    return conventions::fromKukaXyzAbc({v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  if (!a.xyz_rpy.empty()) {
    const auto v = parseNumberList(a.xyz_rpy, "--xyz-rpy");
    if (v.size() != 6)
      throw UsageError("--xyz-rpy: expected x,y,z,roll,pitch,yaw (m, rad), got " + std::to_string(v.size()) +
                       " values");
    return KDL::Frame(KDL::Rotation::RPY(v[3], v[4], v[5]), KDL::Vector(v[0], v[1], v[2]));
  }
  const auto v = parseNumberList(a.frame, "--frame");
  if (v.size() != 16) throw UsageError("--frame: expected 16 row-major numbers, got " + std::to_string(v.size()));
  return checkedFrame(v.data(), "--frame");
}

ik::DistanceMetric parseMetric(const std::string& m) {
  if (m == "l2") return ik::DistanceMetric::l2;
  if (m == "max-abs") return ik::DistanceMetric::max_abs;
  if (m == "time") return ik::DistanceMetric::time;
  throw UsageError("--metric: '" + m + "' is not one of l2, max-abs, time");
}

// The chain is not one the solver can serve (not OPW-class, no joints): exit 1 with the code and the
// reason, as JSON too, so that a script can tell it from a usage error.
int refused(const IkArgs& a, const LoadedChain& loaded, const KDL::Frame& target, const IkSolverHandle& handle) {
  if (a.json) {
    nlohmann::ordered_json j = jsonHeader(loaded);
    j["solver"] = a.solver;
    j["joint_names"] = loaded.chain.jointNames();
    j["target"] = frameToJson(target);
    j["error_code"] = handle.code;
    j["message"] = handle.error;
    if (!handle.property.empty()) j["property"] = handle.property;
    j["solutions"] = nlohmann::ordered_json::array();
    std::cout << jsonText(j);
  } else {
    std::cout << "solver " << a.solver << ": " << handle.error << " (code " << handle.code << ")\n";
  }
  return kFindings;
}

// The solver asked for, and the closed form that gives Status and Turn (the solver itself when it is
// analytic, else an "opw" classifier); checks the options that need one.
struct IkSolvers {
  IkSolverHandle handle, classifier;
  ChainIkSolverPos_Analytic* opw = nullptr;
};

// Loads every --plugin (ik::loadSolverPlugin: loading one twice is harmless). \throws UsageError naming the file.
void loadPlugins(const std::vector<std::string>& plugins) {
  for (const std::string& p : plugins)
    if (const ik::PluginLoad r = ik::loadSolverPlugin(p); !r) throw UsageError("--plugin: " + r.error);
}

// `--solver list`: the names --solver accepts with these --plugin libraries, one a line; exit 0.
[[noreturn]] void listSolvers(const std::vector<std::string>& plugins) {
  for (const std::string& p : plugins)  // parsing is not over: a CLI11 error, exit 2 with the message
    if (const ik::PluginLoad r = ik::loadSolverPlugin(p); !r) throw CLI::ValidationError(r.error);
  for (const std::string& name : ik::ikSolverNames()) std::cout << name << "\n";
  throw CLI::Success();
}

void makeSolvers(const IkArgs& a, const KinematicChain& kc, IkSolvers& s) {
  loadPlugins(a.plugins);
  ik::SolverOptions options;
  options.metric = parseMetric(a.metric);
  s.handle = makeIkSolver(a.solver, kc, options);
  if (!s.handle && s.handle.code == 0) throw UsageError("--solver " + a.solver + ": " + s.handle.error);
  if (!s.handle) return;  // a chain the solver cannot serve: the caller reports it as a finding
  // Status and Turn need the closed form; for numeric solvers it classifies their result.
  if (!s.handle.analytic()) s.classifier = makeIkSolver("opw", kc);
  s.opw = s.handle.analytic() ? s.handle.analytic() : s.classifier.analytic();
  if ((a.all || a.status >= 0 || a.turn >= 0) && !s.handle.analytic())
    throw UsageError("--all, --status and --turn need an analytic solver (opw, paul, quadratic)");
  if ((a.status >= 0) != (a.turn >= 0)) throw UsageError("--status and --turn go together");
  if (a.status > 7 || a.turn > 63) throw UsageError("--status takes 0..7 and --turn 0..63 (KUKA S and T bits)");
}

KDL::JntArray parseSeed(const IkArgs& a, unsigned n) {
  return parseJointValues(a.seed, "--seed", n, a.degrees);
}

// The solutions found, as JSON objects (q, status, turn, in_limits, branch with --all), and the code.
struct IkOutcome {
  nlohmann::ordered_json solutions = nlohmann::ordered_json::array();
  int code = 0;
  void add(const double* q, unsigned n, bool in_limits, int status, int turn, int branch) {
    nlohmann::ordered_json s;
    s["q"] = std::vector<double>(q, q + n);
    s["status"] = status;
    s["turn"] = turn;
    s["in_limits"] = in_limits;
    if (branch >= 0) s["branch"] = branch;
    solutions.push_back(s);
  }
};

// The KUKA Status of \p q: the branch of the closed form that this q is (mod 2π); -1 without one.
int classify(ChainIkSolverPos_Analytic* opw, const KDL::Frame& target, const KDL::JntArray& q) {
  int status = -1;
  if (!opw) return status;
  ik::IkSolutionSet set;
  opw->CartToJntAll(target, set, &q);
  for (const auto& s : set.solutions) {
    bool same = s.valid;
    for (unsigned i = 0; i < q.rows() && same; ++i) same = std::abs(std::remainder(s.q[i] - q(i), core::kTwoPi)) < 1e-6;
    if (same) status = s.status;
  }
  return status;
}

IkOutcome solve(const IkArgs& a, const KinematicChain& kc, const IkSolvers& s, const KDL::Frame& target,
                const KDL::JntArray& seed) {
  const unsigned n = kc.dof();
  IkOutcome out;
  if (a.all) {
    ik::IkSolutionSet set;
    out.code = s.opw->CartToJntAll(target, set, a.seed.empty() ? nullptr : &seed);
    for (const auto& sol : set.solutions)
      if (sol.valid) out.add(sol.q.data(), n, sol.in_limits, sol.status, sol.turn, sol.branch);
    return out;
  }
  KDL::JntArray q(n);
  out.code = a.status >= 0 ? s.opw->CartToJntStatusTurn(target, static_cast<std::uint8_t>(a.status),
                                                        static_cast<std::uint8_t>(a.turn), q)
                           : s.handle.solver->CartToJnt(seed, target, q);
  if (out.code < 0) return out;
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  bool in_limits = true;
  for (unsigned i = 0; i < n && in_limits; ++i) in_limits = !(q(i) < lo(i) || q(i) > hi(i));
  out.add(q.data.data(), n, in_limits, classify(s.opw, target, q), n == 6 ? conventions::kukaTurn(q.data.data()) : -1,
          -1);
  return out;
}

void printOutcome(const IkArgs& a, const LoadedChain& loaded, const KDL::Frame& target, const IkOutcome& out,
                  bool solved, const std::string& message) {
  const KinematicChain& kc = loaded.chain;
  if (a.json) {
    nlohmann::ordered_json j = jsonHeader(loaded);
    j["solver"] = a.solver;
    j["joint_names"] = kc.jointNames();
    j["target"] = frameToJson(target);
    j["error_code"] = out.code;
    j["message"] = message;
    j["solutions"] = solved ? out.solutions : nlohmann::ordered_json::array();
    std::cout << jsonText(j);
    return;
  }
  std::cout << "solver " << a.solver << ": " << message << " (code " << out.code << ")\n";
  if (!solved) return;
  for (const auto& s : out.solutions) {
    std::cout << (s.contains("branch") ? "branch " + std::to_string(s["branch"].get<int>()) + "  " : std::string());
    for (unsigned i = 0; i < kc.dof(); ++i)
      std::cout << kc.joints[i].name << "=" << fixed(s["q"][i].get<double>() * 180 / core::kPi, 4) << " ";
    std::cout << "deg  S=" << s["status"].get<int>() << " T=" << s["turn"].get<int>()
              << (s["in_limits"].get<bool>() ? "" : "  OUTSIDE LIMITS") << "\n";
  }
}

// ---------------------------------------------------------------------------------------------------
// ik --batch: targets streamed from a file or stdin in blocks, each block solved by the batch API
// (ik::solveAllBatch / solveNearestBatch on all cores), written as CSV or JSON Lines, then the next.

constexpr std::size_t kBlockTargets = 65536;    // targets solved together (about 34 MB of branch sets)
constexpr std::size_t kReadBuffer = 1 << 20;    // bytes read at a time
constexpr std::size_t kMaxLineBytes = 1 << 16;  // a longer line is refused: no line of numbers is that long

std::string grouped(std::uint64_t v) {  // 1234567 -> "1,234,567"
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

// The lines of a --batch input, read kReadBuffer bytes at a time from a file or stdin: bounded memory
// whatever the size of the input.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : label_(path == "-" ? "stdin" : printable(path, 200)) {
    if (path != "-") {
      if (const std::string why = nonRegularReason(path); !why.empty())
        throw UsageError("--batch " + label_ + ": " + why + "; give a regular file (or '-' for stdin)");
      // O_NONBLOCK: a FIFO put there after the check does not block the open; refused just below.
      fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
      if (fd_ < 0)
        throw UsageError("--batch " + label_ + ": " + (errno == ENOENT ? "no such file" : std::strerror(errno)));
      own_ = true;
    }
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode)) size_ = static_cast<std::uint64_t>(st.st_size);
    if (own_ && !S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw UsageError("--batch " + label_ + ": not a regular file; give a regular file (or '-' for stdin)");
    }
    buf_.resize(kReadBuffer);
  }
  ~LineReader() {
    if (own_) ::close(fd_);
  }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// The next line without its end ("\n" or "\r\n"); false at the end. \p line lives until the next call.
  bool next(std::string_view& line) {
    for (;;) {
      const char* b = buf_.data() + begin_;
      if (const void* nl = std::memchr(b, '\n', end_ - begin_)) {
        return take(line, static_cast<std::size_t>(static_cast<const char*>(nl) - b), 1);
      }
      if (eof_) return begin_ < end_ && take(line, end_ - begin_, 0);
      if (end_ - begin_ > kMaxLineBytes)  // kMaxLineBytes + 1 bytes and no line end: a longer line
        throw UsageError(where(line_ + 1) + ": longer than " + grouped(kMaxLineBytes) + " bytes (not a target line)");
      fill();
    }
  }
  std::string where(std::size_t line) const { return label_ + ":" + std::to_string(line); }
  std::size_t lineNumber() const { return line_; }
  std::uint64_t bytesRead() const { return bytes_ - (end_ - begin_); }  ///< up to the end of the last line taken
  std::uint64_t size() const { return size_; }                          ///< a regular file's size, else 0

 private:
  bool take(std::string_view& line, std::size_t len, std::size_t skip) {
    if (len > kMaxLineBytes)
      throw UsageError(where(line_ + 1) + ": longer than " + grouped(kMaxLineBytes) + " bytes (not a target line)");
    line = std::string_view(buf_.data() + begin_, len);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    begin_ += len + skip;
    ++line_;
    return true;
  }
  void fill() {
    if (begin_ > 0) {
      std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
      end_ -= begin_;
      begin_ = 0;
    }
    for (;;) {
      const ssize_t n = ::read(fd_, buf_.data() + end_, buf_.size() - end_);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw UsageError("--batch " + label_ + ": read error (" + std::strerror(errno) + ")");
      eof_ = n == 0;
      end_ += static_cast<std::size_t>(n);
      bytes_ += static_cast<std::uint64_t>(n);
      return;
    }
  }
  std::string label_;
  int fd_ = 0;  // stdin unless a file was opened
  bool own_ = false;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0, line_ = 0;
  bool eof_ = false;
  std::uint64_t bytes_ = 0, size_ = 0;
};

// One number of a target line: std::from_chars for speed, parseNumber's rules and messages otherwise.
double fieldNumber(std::string_view f, const LineReader& in, int field) {
  double v = 0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (r.ec == std::errc() && r.ptr == f.data() + f.size() && std::isfinite(v)) return v;
  return parseNumber(std::string(f), in.where(in.lineNumber()) + ": field " + std::to_string(field));
}

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r';
}

// The numbers of \p line (separated by a comma, blanks, or both) into v[0 .. max): their count (the
// ones beyond max are only counted), or -1 for a blank line or a comment ('#' to the end of the line).
int splitNumbers(std::string_view line, const LineReader& in, double* v, int max) {
  if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::size_t i = 0;
  const std::size_t n = line.size();
  const auto skip = [&] {
    while (i < n && isBlank(line[i])) ++i;
  };
  skip();
  if (i == n) return -1;
  int count = 0;
  for (;;) {
    const std::size_t b = i;
    while (i < n && !isBlank(line[i]) && line[i] != ',') ++i;
    if (b == i) throw UsageError(in.where(in.lineNumber()) + ": field " + std::to_string(count + 1) + " is empty");
    if (count < max) v[count] = fieldNumber(line.substr(b, i - b), in, count + 1);
    ++count;
    skip();
    if (i == n) return count;
    if (line[i] == ',') {
      ++i;
      skip();
      if (i == n) throw UsageError(in.where(in.lineNumber()) + ": field " + std::to_string(count + 1) + " is empty");
    }
  }
}

// The target of one line: 16 row-major numbers (m), or KUKA X,Y,Z,A,B,C (mm, deg) when \p kuka.
bool parseTargetLine(std::string_view line, const LineReader& in, bool kuka, KDL::Frame& f) {
  double v[16];
  const int want = kuka ? 6 : 16;
  const int got = splitNumbers(line, in, v, want);
  if (got < 0) return false;
  if (got != want)
    throw UsageError(in.where(in.lineNumber()) + ": expected " +
                     (kuka ? "6 numbers X,Y,Z,A,B,C (mm, deg)" : "16 numbers (the 4x4 frame row-major, m)") + ", got " +
                     std::to_string(got));
  f = kuka ? conventions::fromKukaXyzAbc({v[0], v[1], v[2], v[3], v[4], v[5]})
           : checkedFrame(v, in.where(in.lineNumber()));
  return true;
}

// Where the results go: stdout (no --out, or --out -), or --out FILE through an AtomicFile that replaces
// FILE only when every block is written (streamed: bounded memory).
class BatchOutput {
 public:
  explicit BatchOutput(const std::string& path) {
    if (!path.empty() && path != "-") file_.emplace(path, "--out " + printable(path));
  }
  void write(const std::string& text) {
    if (file_) return file_->write(text);
    std::cout.flush();  // what went through std::cout first comes first
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(1, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw UsageError(std::string("stdout: write failed (") + std::strerror(errno) + ")");
      done += static_cast<std::size_t>(n);
    }
  }
  void commit() {
    if (file_) file_->commit();
  }

 private:
  std::optional<AtomicFile> file_;
};

// Progress on stderr: a line rewritten in place on a terminal, at most twice a second, and the final count.
class BatchProgress {
 public:
  explicit BatchProgress(bool forced) : tty_(::isatty(2) == 1), on_(forced || tty_), forced_(forced) {}
  void update(std::uint64_t done, std::uint64_t failed, const LineReader& in, bool final) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!final && now - last_ < std::chrono::milliseconds(500)) return;
    if (final && !forced_ && !shown_) return;  // a short run on a terminal: nothing to see
    last_ = now;
    std::string text = "ik --batch: " + grouped(done) + " targets, " + grouped(failed) + " without a solution";
    if (in.size() > 0)
      text += ", " + std::to_string(100 * std::min(in.bytesRead(), in.size()) / in.size()) + " % of the input";
    std::cerr << (tty_ ? "\r" + text + "   " : text + "\n") << (final && tty_ ? "\n" : "") << std::flush;
    shown_ = true;
  }

 private:
  bool tty_, on_, forced_, shown_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Appends \p v as the shortest text that reads back to it, as the JSON writer prints a double ("1.0").
void appendNumber(std::string& s, double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  const std::string_view t(buf, static_cast<std::size_t>(r.ptr - buf));
  s += t;
  if (t.find_first_of(".eEn") == std::string_view::npos) s += ".0";
}

// One block: the targets with their line numbers, and what the batch gave for them.
struct Block {
  std::vector<KDL::Frame> targets;
  std::vector<std::size_t> lines;
  std::vector<ik::IkSolutionSet> sets;  // --all: the branches; else CartToJntAll seeded with q (Status)
  std::vector<double> q;                // the nearest solution, 6 per target (not --all)
  std::vector<int> codes, set_codes;
};

bool readBlock(LineReader& in, bool kuka, Block& block) {
  block.targets.clear();
  block.lines.clear();
  std::string_view line;
  KDL::Frame f;
  while (block.targets.size() < kBlockTargets && in.next(line)) {
    if (!parseTargetLine(line, in, kuka, f)) continue;
    block.targets.push_back(f);
    block.lines.push_back(in.lineNumber());
  }
  return !block.targets.empty();
}

// Solves a block as `ik` solves one target: --all by CartToJntAll (seeded with --seed if given), else
// CartToJnt from --seed and the Status by CartToJntAll seeded with the solution (classify()).
void solveBlock(const IkArgs& a, ChainIkSolverPos_Analytic& opw, const KDL::JntArray& seed,
                const ik::BatchOptions& options, Block& b) {
  const std::size_t n = b.targets.size();
  b.sets.resize(n);
  b.codes.resize(n);
  if (a.all) {
    const ik::BatchSeeds seeds{seed.data.data(), a.seed.empty() ? 0u : 1u};
    ik::solveAllBatch(opw, b.targets.data(), n, b.sets.data(), b.codes.data(), seeds, options);
    return;
  }
  b.q.assign(6 * n, 0.0);
  b.set_codes.resize(n);
  ik::solveNearestBatch(opw, b.targets.data(), n, {seed.data.data(), 1}, b.q.data(), b.codes.data(), options);
  ik::solveAllBatch(opw, b.targets.data(), n, b.sets.data(), b.set_codes.data(), {b.q.data(), n}, options);
}

// classify() of one target from its CartToJntAll set: the Status of the branch that q is (mod 2π), or -1.
int statusOf(const ik::IkSolutionSet& set, const double* q) {
  int status = -1;
  for (const auto& s : set.solutions) {
    bool same = s.valid;
    for (unsigned i = 0; i < 6 && same; ++i) same = std::abs(std::remainder(s.q[i] - q[i], core::kTwoPi)) < 1e-6;
    if (same) status = s.status;
  }
  return status;
}

// What is written for one solution: q, Status, Turn, in limits, the branch (-1: none, not --all).
struct BatchSolution {
  const double* q;
  int status, turn;
  bool in_limits;
  int branch;
};

// The solutions of target \p i of a block into \p out (none when it has no solution); true if solved.
bool blockSolutions(const IkArgs& a, const Block& b, std::size_t i, const double* lo, const double* hi,
                    std::vector<BatchSolution>& out) {
  out.clear();
  if (b.codes[i] < 0) return false;
  if (a.all) {
    for (const auto& s : b.sets[i].solutions)
      if (s.valid) out.push_back({s.q.data(), s.status, s.turn, s.in_limits, s.branch});
    return !out.empty();
  }
  const double* q = b.q.data() + 6 * i;
  bool in_limits = true;
  for (unsigned j = 0; j < 6 && in_limits; ++j) in_limits = !(q[j] < lo[j] || q[j] > hi[j]);
  out.push_back({q, statusOf(b.sets[i], q), conventions::kukaTurn(q), in_limits, -1});
  return true;
}

std::string csvHeader(const IkArgs& a, const KinematicChain& kc) {
  std::string h = a.all ? "line,error_code,branch" : "line,error_code";
  for (const auto& j : kc.joints) h += ",q_" + safeFileName(j.name);
  return h + ",status,turn,in_limits\n";
}

// CSV: one row per solution (with --all one per branch that reaches the target), one row with the code
// and empty fields for a target without a solution. q in rad.
void appendCsv(const IkArgs& a, std::size_t line, int code, const std::vector<BatchSolution>& sols, std::string& s) {
  if (sols.empty()) {
    s += std::to_string(line) + "," + std::to_string(code) + std::string(a.all ? 10 : 9, ',') + "\n";
    return;
  }
  for (const BatchSolution& x : sols) {
    s += std::to_string(line) + "," + std::to_string(code);
    if (a.all) s += "," + std::to_string(x.branch);
    for (unsigned j = 0; j < 6; ++j) {
      s += ',';
      appendNumber(s, x.q[j]);
    }
    s += "," + std::to_string(x.status) + "," + std::to_string(x.turn) + (x.in_limits ? ",1\n" : ",0\n");
  }
}

// JSON Lines: the fields of `ik --json` (in its order) after "line"; \p fixed_fields are the ones every
// target shares (model ... joint_names), \p message the JSON string of the code's message.
void appendJson(const std::string& fixed_fields, std::size_t line, const KDL::Frame& f, int code,
                const std::string& message, const std::vector<BatchSolution>& sols, std::string& s) {
  s += "{\"line\":" + std::to_string(line) + "," + fixed_fields + "\"target\":[";
  for (int r = 0; r < 3; ++r) {
    s += '[';
    for (int c = 0; c < 3; ++c) {
      appendNumber(s, f.M(r, c));
      s += ',';
    }
    appendNumber(s, f.p(r));
    s += "],";
  }
  s += "[0.0,0.0,0.0,1.0]],\"error_code\":" + std::to_string(code) + ",\"message\":" + message + ",\"solutions\":[";
  for (std::size_t k = 0; k < sols.size(); ++k) {
    s += k ? ",{\"q\":[" : "{\"q\":[";
    for (unsigned j = 0; j < 6; ++j) {
      if (j) s += ',';
      appendNumber(s, sols[k].q[j]);
    }
    s += "],\"status\":" + std::to_string(sols[k].status) + ",\"turn\":" + std::to_string(sols[k].turn) +
         ",\"in_limits\":" + (sols[k].in_limits ? "true" : "false");
    if (sols[k].branch >= 0) s += ",\"branch\":" + std::to_string(sols[k].branch);
    s += '}';
  }
  s += "]}\n";
}

// How a batch run writes its targets: the shared JSON fields and the limits; a block's text is made in
// parts (one per thread, consecutive ranges of targets) and written part after part, in input order.
struct BatchWriter {
  // One thread's share: its text, its scratch and its cache of the codes' messages (as JSON strings).
  struct Part {
    std::string text;  // its memory kept from block to block (no page faults per block)
    std::vector<BatchSolution> sols;
    std::map<int, std::string> messages;
    std::uint64_t failed = 0;
  };
  const IkArgs& a;
  const ChainIkSolverPos_Analytic& opw;
  std::string fixed_fields;
  std::vector<double> lo, hi;
  std::vector<Part> parts;

  BatchWriter(const IkArgs& args, const LoadedChain& loaded, const ChainIkSolverPos_Analytic& solver, unsigned threads)
      : a(args), opw(solver), parts(std::max(1u, threads)) {
    nlohmann::ordered_json j = jsonHeader(loaded);
    j["solver"] = a.solver;
    j["joint_names"] = loaded.chain.jointNames();
    const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    fixed_fields = text.substr(1, text.size() - 2) + ",";
    const KDL::JntArray l = loaded.chain.lowerLimits(), h = loaded.chain.upperLimits();
    lo.assign(l.data.data(), l.data.data() + 6);
    hi.assign(h.data.data(), h.data.data() + 6);
  }

  // Targets [begin, end) of the block into part \p p.
  void formatRange(const Block& b, std::size_t begin, std::size_t end, Part& p) const {
    p.text.clear();
    p.failed = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const bool solved = blockSolutions(a, b, i, lo.data(), hi.data(), p.sols);
      p.failed += !solved;
      if (!solved) p.sols.clear();
      if (!a.json) {
        appendCsv(a, b.lines[i], b.codes[i], p.sols, p.text);
        continue;
      }
      auto m = p.messages.find(b.codes[i]);
      if (m == p.messages.end())
        m = p.messages
                .emplace(b.codes[i], nlohmann::json(opw.strError(b.codes[i]))
                                         .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))
                .first;
      appendJson(fixed_fields, b.lines[i], b.targets[i], b.codes[i], m->second, p.sols, p.text);
    }
  }

  // Formats the block on the parts' threads (one range each; the calling thread takes the first), writes
  // the parts in order to \p out and adds the block's targets without a solution to \p failed.
  void write(const Block& b, BatchOutput& out, std::uint64_t& failed) {
    const std::size_t n = b.targets.size();
    const std::size_t used = std::min(parts.size(), n / 1024 + 1);  // a small block: one part
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> errors(used);  // a worker's exception (bad_alloc), rethrown here
    const auto range = [this, &b, &errors, n, used](std::size_t k) {
      try {
        formatRange(b, k * n / used, (k + 1) * n / used, parts[k]);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    };
    for (std::size_t k = 1; k < used; ++k) {
      try {
        workers.emplace_back(range, k);
      } catch (...) {  // no thread to be had: this one formats that range too
        range(k);
      }
    }
    range(0);
    for (std::thread& t : workers) t.join();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    for (std::size_t k = 0; k < used; ++k) {
      out.write(parts[k].text);
      failed += parts[k].failed;
    }
  }
};

int runBatch(const IkArgs& a) {
  if (!a.pose.empty() || !a.frame.empty() || !a.xyz_rpy.empty())
    throw UsageError("--batch takes its targets from the file: no --pose, --frame or --xyz-rpy with it");
  if (a.status >= 0 || a.turn >= 0) throw UsageError("--status and --turn do not go with --batch");
  const LoadedChain loaded = loadChain(a.model, a.base, a.tip);
  IkSolvers solvers;
  makeSolvers(a, loaded.chain, solvers);
  if (!solvers.handle) {
    std::cerr << "ik --batch: solver " << a.solver << ": " << solvers.handle.error << " (code " << solvers.handle.code
              << ")\n";
    return kFindings;
  }
  if (!solvers.handle.analytic() || loaded.chain.dof() != 6)
    throw UsageError("--batch needs an analytic solver (opw, paul, quadratic) on a 6-joint chain");
  ChainIkSolverPos_Analytic& opw = *solvers.handle.analytic();
  const KDL::JntArray seed = parseSeed(a, 6);
  const model::UnitCheck units(loaded.chain);
  if (!a.seed.empty()) warnJointUnits("kuka-kdl ik", "--seed", units, seed, a.degrees);
  LineReader in(a.batch);
  BatchOutput out(a.out);
  const unsigned threads = a.threads > 0 ? static_cast<unsigned>(a.threads) : std::thread::hardware_concurrency();
  BatchWriter writer(a, loaded, opw, threads);
  BatchProgress progress(a.progress);
  ik::BatchOptions options;
  options.threads = a.threads < 0 ? 0u : static_cast<unsigned>(a.threads);
  if (!a.json) out.write(csvHeader(a, loaded.chain));
  Block block;
  std::uint64_t done = 0, failed = 0, far = 0;  // far: targets (m) beyond twice the reach
  while (readBlock(in, a.pose_format == "kuka", block)) {
    if (a.pose_format != "kuka")
      for (const KDL::Frame& f : block.targets) far += !units.targetPlausible(f.p);
    solveBlock(a, opw, seed, options, block);
    writer.write(block, out, failed);
    done += block.targets.size();
    progress.update(done, failed, in, false);
  }
  out.commit();
  progress.update(done, failed, in, true);
  if (far > 0)
    std::cerr << "kuka-kdl ik: warning: --batch: " << grouped(far) << " of " << grouped(done)
              << " targets are farther from the base than twice the arm's reach (2 x " << core::general(units.reach(), 4)
              << " m): millimetres given as metres?\n";
  if (failed == 0) return kOk;
  std::cerr << "ik --batch: " << grouped(failed) << " of " << grouped(done) << " targets have no solution\n";
  return kFindings;
}

int runIk(const IkArgs& a) {
  if (a.batch.empty() && (!a.pose_format.empty() || a.threads >= 0 || !a.out.empty() || a.progress))
    throw UsageError("--pose-format, --threads, --out and --progress go with --batch");
  if (!a.batch.empty()) return runBatch(a);
  const LoadedChain loaded = loadChain(a.model, a.base, a.tip);
  const KDL::Frame target = parseTarget(a);
  IkSolvers solvers;
  makeSolvers(a, loaded.chain, solvers);
  if (!solvers.handle) return refused(a, loaded, target, solvers.handle);
  const KDL::JntArray seed = parseSeed(a, loaded.chain.dof());
  const model::UnitCheck units(loaded.chain);
  if (a.pose.empty()) warnTargetUnits("kuka-kdl ik", a.frame.empty() ? "--xyz-rpy" : "--frame", units, target);
  if (!a.seed.empty()) warnJointUnits("kuka-kdl ik", "--seed", units, seed, a.degrees);
  const IkOutcome out = solve(a, loaded.chain, solvers, target, seed);
  const bool solved = out.code >= 0 && !out.solutions.empty();
  printOutcome(a, loaded, target, out, solved, solvers.handle.solver->strError(out.code));
  return solved ? kOk : kFindings;
}

}  // namespace

Action addIkCommand(CLI::App& app) {
  auto args = std::make_shared<IkArgs>();
  CLI::App* sub = app.add_subcommand("ik", "Inverse kinematics: joint values for a tip frame");
  sub->add_option("MODEL", args->model, "URDF file, '-' for stdin, or a built-in model (kr16ks, kr6)")->required();
  sub->add_option("--pose", args->pose, "target as KUKA X,Y,Z,A,B,C (mm, deg)");
  sub->add_option("--frame", args->frame, "target as 16 row-major numbers of the 4x4 frame (m)");
  sub->add_option("--xyz-rpy", args->xyz_rpy, "target as x,y,z (m), roll,pitch,yaw (rad)");
  sub->add_option("--base", args->base, "base link of the chain (default: base_link, else the root link)");
  sub->add_option("--tip", args->tip, "tip link of the chain (default: tool0, else the end of the serial chain)");
  CLI::Option* plugins = sub->add_option("--plugin", args->plugins,
                                         "solver plugin LIB.so to load, repeatable: its solvers by name (docs/ik.md)")
                             ->allow_extra_args(false);
  sub->add_option("--solver", args->solver,
                  "opw, paul, quadratic, kdl-nr-jl, kdl-lma, or a --plugin's name; 'list' prints them all")
      ->capture_default_str()
      ->each([plugins](const std::string& v) {
        if (v == "list")
          listSolvers(plugins->count() ? plugins->as<std::vector<std::string>>() : std::vector<std::string>{});
      });
  sub->add_option("--seed", args->seed, "seed joint values (rad, or deg with --deg); default all 0");
  sub->add_option("--metric", args->metric, "nearest-to-seed metric of opw: l2, max-abs, time")->capture_default_str();
  sub->add_option("--status", args->status, "KUKA Status S: pick the branch as the controller does (with --turn)")
      ->check(CLI::Range(0, 7));
  sub->add_option("--turn", args->turn, "KUKA Turn T (with --status)")->check(CLI::Range(0, 63));
  sub->add_flag("--all", args->all, "every branch of the closed form");
  sub->add_flag("--deg", args->degrees, "--seed is in degrees");
  sub->add_flag("--json", args->json, "print JSON (with --batch: JSON Lines, one object per target)");
  sub->add_option("--batch", args->batch,
                  "targets from FILE ('-': stdin), one per line: 16 row-major numbers of the 4x4 frame (m), or "
                  "X,Y,Z,A,B,C with --pose-format kuka; output CSV (or JSON Lines with --json)");
  sub->add_option("--pose-format", args->pose_format, "--batch lines: frame (16 numbers, default) or kuka")
      ->check(CLI::IsMember({"frame", "kuka"}));
  sub->add_option("--threads", args->threads, "--batch worker threads; 0 = all cores (default)")
      ->check(CLI::Range(0, 1024));
  sub->add_option("--out", args->out, "--batch results into FILE (replaced when complete); '-' or none: stdout");
  sub->add_flag("--progress", args->progress, "--batch progress on stderr even when it is not a terminal");
  return [args] { return runIk(*args); };
}

}  // namespace kuka_kdl::cli
