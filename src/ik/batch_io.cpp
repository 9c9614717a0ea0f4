// Batch IK files (kuka_kdl/ik/batch_io.hpp): the reader of `ik --batch` inputs (its messages those the CLI
// has always given, with the line and field; the lines found on the calling thread, parsed on the library's
// pool), one solve per block, and the CSV / JSON Lines text of the results, formatted in parts on the pool
// and handed over in input order.
#include <kuka_kdl/conventions/kuka_pose.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/read_file.hpp>
#include <kuka_kdl/ik/batch_io.hpp>

#include "../core/json_text.hpp"
#include "../core/parallel_for.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <system_error>

namespace kuka_kdl::ik {

namespace {

constexpr std::size_t kReadBuffer = 1 << 20;    // bytes read at a time
constexpr std::size_t kMaxLineBytes = 1 << 16;  // a longer line is refused: no line of numbers is that long
constexpr const char* kTooLong = ": longer than 65,536 bytes (not a target line)";
static_assert(kMaxLineBytes == 65536, "kTooLong names the limit");

}  // namespace

std::string frameRowsProblem(const double* v) {
  if (std::abs(v[12]) + std::abs(v[13]) + std::abs(v[14]) + std::abs(v[15] - 1) > 1e-9)
    return "the last row must be 0,0,0,1";
  // The solvers' own rule (checkRotation: orthonormal within 1e-6, det +1), said with the target's name.
  const RotationCheck check = checkRotation(KDL::Rotation(v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10]));
  if (!(check.orthonormality_error <= Tolerances().target))
    return "the rotation part is not orthonormal (largest error of RᵀR − I is " +
           core::general(check.orthonormality_error, 3) + ", tolerance 1e-6)";
  if (!(check.det > 0))
    return "the rotation part has determinant " + core::fixedNoNegativeZero(check.det, 3) +
           ": a mirror frame, not a proper rotation (no arm reaches it)";
  return {};
}

// The lines of the input, kReadBuffer bytes at a time.
class detail::BatchLines {
 public:
  explicit BatchLines(const std::string& path) : label_(path == "-" ? "stdin" : core::shownText(path, 200)) {
    if (path != "-") {
      if (const std::string why = core::nonRegularReason(path); !why.empty())
        throw BatchInputError(label_ + ": " + why + "; give a regular file (or '-' for stdin)", 0);
      // O_NONBLOCK: a FIFO put there after the check does not block the open; refused just below.
      fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
      if (fd_ < 0) throw BatchInputError(label_ + ": " + (errno == ENOENT ? "no such file" : std::strerror(errno)), 0);
      own_ = true;
    }
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode)) size_ = static_cast<std::uint64_t>(st.st_size);
    if (own_ && !S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw BatchInputError(label_ + ": not a regular file; give a regular file (or '-' for stdin)", 0);
    }
    buf_.resize(kReadBuffer);
  }
  ~BatchLines() {
    if (own_) ::close(fd_);
  }
  BatchLines(const BatchLines&) = delete;
  BatchLines& operator=(const BatchLines&) = delete;

  // The next line without its end ("\n" or "\r\n"); false at the end. \p line lives until the next call.
  bool next(std::string_view& line) {
    for (;;) {
      const char* b = buf_.data() + begin_;
      if (const void* nl = std::memchr(b, '\n', end_ - begin_))
        return take(line, static_cast<std::size_t>(static_cast<const char*>(nl) - b), 1);
      if (eof_) return begin_ < end_ && take(line, end_ - begin_, 0);
      if (end_ - begin_ > kMaxLineBytes) throw BatchInputError(where(line_ + 1) + kTooLong, line_ + 1);
      fill();
    }
  }
  std::string where(std::size_t line) const { return label_ + ":" + std::to_string(line); }
  const std::string& label() const noexcept { return label_; }
  std::size_t lineNumber() const noexcept { return line_; }
  std::uint64_t bytesRead() const noexcept { return bytes_ - (end_ - begin_); }
  std::uint64_t size() const noexcept { return size_; }

 private:
  bool take(std::string_view& line, std::size_t len, std::size_t skip) {
    if (len > kMaxLineBytes) throw BatchInputError(where(line_ + 1) + kTooLong, line_ + 1);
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
      if (n < 0) throw BatchInputError(label_ + ": read error (" + std::strerror(errno) + ")", 0);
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

 public:
  // The target lines of the block being read, as text (BatchReader::read): line k is
  // text[ends[k - 1] .. ends[k]) (ends[-1] = 0), parsed on the workers.
  std::string text;
  std::vector<std::size_t> ends;
};

namespace {

// The line being parsed, for the messages ("LABEL:LINE").
struct LineRef {
  const std::string& label;
  std::size_t line;
  std::string where() const { return label + ":" + std::to_string(line); }
};

// A field std::from_chars did not take, by the rules of the CLI's numbers (core::finiteNumber).
double slowNumber(std::string_view f, const std::string& what, std::size_t line) {
  std::string problem;
  const std::optional<double> v = core::finiteNumber(f, problem);
  if (!v) throw BatchInputError(what + ": " + problem, line);
  return *v;
}

double fieldNumber(std::string_view f, const LineRef& at, int field) {
  double v = 0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (r.ec == std::errc() && r.ptr == f.data() + f.size() && std::isfinite(v)) return v;
  return slowNumber(f, at.where() + ": field " + std::to_string(field), at.line);
}

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r';
}

// Whether \p line holds no target: blanks only, or blanks and a comment ('#' to the end of the line).
bool holdsNoTarget(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && isBlank(line[i])) ++i;
  return i == line.size() || line[i] == '#';
}

[[noreturn]] void emptyField(const LineRef& at, int field) {
  throw BatchInputError(at.where() + ": field " + std::to_string(field) + " is empty", at.line);
}

// The numbers of \p line (separated by a comma, blanks, or both) into v[0 .. max): their count (the
// ones beyond max are only counted), or -1 for a blank line or a comment ('#' to the end of the line).
int splitNumbers(std::string_view line, const LineRef& at, double* v, int max) {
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
    if (b == i) emptyField(at, count + 1);
    if (count < max) v[count] = fieldNumber(line.substr(b, i - b), at, count + 1);
    ++count;
    skip();
    if (i == n) return count;
    if (line[i] == ',') {
      ++i;
      skip();
      if (i == n) emptyField(at, count + 1);
    }
  }
}

// The target of one line into \p m (16 row-major numbers): as given, or from KUKA X,Y,Z,A,B,C (mm, deg).
bool parseTargetLine(std::string_view line, const LineRef& at, PoseFormat format, double* m) {
  double v[16];
  const bool kuka = format == PoseFormat::kuka;
  const int want = kuka ? 6 : 16;
  const int got = splitNumbers(line, at, v, want);
  if (got < 0) return false;
  if (got != want)
    throw BatchInputError(at.where() + ": expected " +
                              (kuka ? "6 numbers X,Y,Z,A,B,C (mm, deg)" : "16 numbers (the 4x4 frame row-major, m)") +
                              ", got " + std::to_string(got),
                          at.line);
  if (!kuka) {
    if (const std::string why = frameRowsProblem(v); !why.empty())
      throw BatchInputError(at.where() + ": " + why, at.line);
    std::copy(v, v + 16, m);
    return true;
  }
  const KDL::Frame f = conventions::fromKukaXyzAbc({v[0], v[1], v[2], v[3], v[4], v[5]});
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[4 * r + c] = f.M(r, c);
    m[4 * r + 3] = f.p(r);
  }
  m[12] = m[13] = m[14] = 0.0, m[15] = 1.0;
  return true;
}

// The first (in input order) of the lines' problems found by the workers.
class FirstProblem {
 public:
  // Whether target \p i comes after the first problem found so far (its line need not be parsed).
  bool after(std::size_t i) const noexcept { return i > first_.load(std::memory_order_relaxed); }
  void found(std::size_t i, std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (i < first_.load(std::memory_order_relaxed)) first_.store(i, std::memory_order_relaxed), problem_ = std::move(e);
  }
  void rethrow() const {
    if (problem_) std::rethrow_exception(problem_);
  }

 private:
  std::atomic<std::size_t> first_{~std::size_t{0}};
  std::mutex mutex_;
  std::exception_ptr problem_;
};

constexpr std::size_t kParseTask = 256;  // lines a worker parses at a time (~0.1 ms)

}  // namespace

BatchReader::BatchReader(const std::string& path, PoseFormat format, unsigned threads)
    : in_(std::make_unique<detail::BatchLines>(path)), format_(format), threads_(threads) {}
BatchReader::~BatchReader() = default;
std::uint64_t BatchReader::bytesRead() const noexcept {
  return in_->bytesRead();
}
std::uint64_t BatchReader::size() const noexcept {
  return in_->size();
}

namespace {

// The block's target lines as text into in.text, their numbers into \p lines: only finding the lines' ends
// (and leaving out blank and comment lines) is done here, on the calling thread. A problem of the input
// (a line too long, a read error) ends the block early and is returned, to be thrown unless a line
// before it is not a target (that one's message comes first, as when the lines were read one by one).
std::exception_ptr readLines(detail::BatchLines& in, std::size_t max_targets, std::vector<std::size_t>& lines) {
  in.text.clear();
  in.ends.clear();
  std::string_view line;
  try {
    while (lines.size() < max_targets && in.next(line)) {
      if (holdsNoTarget(line)) continue;
      in.text += line;
      in.ends.push_back(in.text.size());
      lines.push_back(in.lineNumber());
    }
  } catch (const BatchInputError&) {
    return std::current_exception();
  }
  return nullptr;
}

}  // namespace

bool BatchReader::read(BatchBlock& block, std::size_t max_targets) {
  block.rows.clear();
  block.lines.clear();
  const std::exception_ptr input_problem = readLines(*in_, max_targets, block.lines);
  const std::size_t n = block.lines.size();
  block.rows.resize(16 * n);
  FirstProblem problem;
  const detail::BatchLines& in = *in_;
  core::detail::parallelFor(n, threads_, kParseTask, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t i = begin; i < end && !problem.after(i); ++i) {
      const std::size_t b = i ? in.ends[i - 1] : 0;
      try {
        parseTargetLine(std::string_view(in.text).substr(b, in.ends[i] - b), {in.label(), block.lines[i]}, format_,
                        block.rows.data() + 16 * i);
      } catch (const BatchInputError&) {
        problem.found(i, std::current_exception());
        return;
      }
    }
  });
  problem.rethrow();
  if (input_problem) std::rethrow_exception(input_problem);
  return n > 0;
}

BatchSummary solveBatchBlock(const ChainIkSolverPos_Analytic& solver, bool all, const double* seed,
                             const BatchOptions& options, BatchBlock& b) {
  const std::size_t n = b.size();
  const FrameRows rows{b.rows.data(), 16};
  b.all = all;
  b.codes.resize(n);
  if (all) {
    b.q.resize(48 * n), b.valid.resize(8 * n), b.in_limits.resize(8 * n), b.branch_status.resize(8 * n),
        b.turn.resize(8 * n);
    BranchArrays out;
    out.q = b.q.data(), out.codes = b.codes.data(), out.status = b.branch_status.data(), out.turn = b.turn.data();
    out.valid = reinterpret_cast<bool*>(b.valid.data()), out.in_limits = reinterpret_cast<bool*>(b.in_limits.data());
    return solveAllBatch(solver, rows, n, out, {seed, seed ? 1u : 0u}, options);
  }
  static const double kZero[6] = {};
  b.q.assign(6 * n, 0.0), b.status.resize(n), b.turn.resize(n), b.in_limits.resize(n);
  const NearestArrays out{b.q.data(), b.codes.data(), b.status.data(),
                          nullptr,    b.turn.data(),  reinterpret_cast<bool*>(b.in_limits.data())};
  return solveNearestBatch(solver, rows, n, {seed ? seed : kZero, 1}, out, options);
}

namespace {

// Appends \p v as the shortest text that reads back to it, as the JSON writer prints a double ("1.0").
void appendNumber(std::string& s, double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  const std::string_view t(buf, static_cast<std::size_t>(r.ptr - buf));
  s += t;
  if (t.find_first_of(".eEn") == std::string_view::npos) s += ".0";
}

// What is written for one solution: q, Status, Turn, in limits, the branch (-1: none, not --all).
struct Solution {
  const double* q;
  int status, turn;
  bool in_limits;
  int branch;
};

// The solutions of target \p i into \p out (none when it has no solution); true if solved.
bool solutionsOf(const BatchBlock& b, std::size_t i, std::vector<Solution>& out) {
  out.clear();
  if (b.codes[i] < 0) return false;
  if (!b.all) {
    out.push_back({b.q.data() + 6 * i, b.status[i], b.turn[i], b.in_limits[i] != 0, -1});
    return true;
  }
  for (std::size_t k = 8 * i; k < 8 * i + 8; ++k)
    if (b.valid[k])
      out.push_back({b.q.data() + 6 * k, b.branch_status[k], b.turn[k], b.in_limits[k] != 0, static_cast<int>(k % 8)});
  return !out.empty();
}

void appendCsv(bool all, std::size_t line, int code, const std::vector<Solution>& sols, std::string& s) {
  if (sols.empty()) {
    s += std::to_string(line) + "," + std::to_string(code) + std::string(all ? 10 : 9, ',') + "\n";
    return;
  }
  for (const Solution& x : sols) {
    s += std::to_string(line) + "," + std::to_string(code);
    if (all) s += "," + std::to_string(x.branch);
    for (unsigned j = 0; j < 6; ++j) {
      s += ',';
      appendNumber(s, x.q[j]);
    }
    s += "," + std::to_string(x.status) + "," + std::to_string(x.turn) + (x.in_limits ? ",1\n" : ",0\n");
  }
}

// The fields of `ik --json` (in its order) after "line"; \p fixed_fields are the ones every target shares
// (model ... joint_names), \p message the JSON string of the code's message.
void appendJson(const std::string& fixed_fields, std::size_t line, const double* m, int code,
                const std::string& message, const std::vector<Solution>& sols, std::string& s) {
  s += "{\"line\":" + std::to_string(line) + "," + fixed_fields + "\"target\":[";
  for (int r = 0; r < 3; ++r) {
    s += '[';
    for (int c = 0; c < 4; ++c) {
      if (c) s += ',';
      appendNumber(s, m[4 * r + c]);
    }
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

std::string compactJson(const nlohmann::ordered_json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// Parts of a block's text: one per thread, or four per thread when there are several, so that a worker
// held up (by another process on its core) leaves its share to the others rather than keep them waiting.
std::size_t partsFor(unsigned threads) {
  const unsigned workers = core::detail::parallelWorkers(~std::size_t{0}, threads, 1);
  return workers == 1 ? 1 : 4 * workers;
}

}  // namespace

// One part of a block's text (a range of its targets) with its scratch and its cache of the codes'
// messages (as JSON strings), kept from block to block (its memory mapped once).
struct BatchWriter::Impl {
  struct Part {
    std::string text;
    std::vector<Solution> sols;
    std::map<int, std::string> messages;
    std::uint64_t failed = 0;
  };
  const ChainIkSolverPos_Analytic& solver;
  BatchTextOptions o;
  std::string fixed_fields;
  std::vector<Part> parts;

  Impl(const ChainIkSolverPos_Analytic& s, BatchTextOptions options)
      : solver(s), o(std::move(options)), parts(partsFor(o.threads)) {
    nlohmann::ordered_json j = core::detail::headerJson(o.model, o.robot, o.base, o.tip);
    j["solver"] = o.solver;
    j["joint_names"] = o.joint_names;
    const std::string text = compactJson(j);
    fixed_fields = text.substr(1, text.size() - 2) + ",";
  }
  const std::string& message(Part& p, int code) const {
    auto m = p.messages.find(code);
    if (m == p.messages.end()) m = p.messages.emplace(code, compactJson(solver.strError(code))).first;
    return m->second;
  }
  // Targets [begin, end) of the block into part \p p.
  void formatRange(const BatchBlock& b, std::size_t begin, std::size_t end, Part& p) const {
    p.text.clear();
    p.failed = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const bool solved = solutionsOf(b, i, p.sols);
      p.failed += !solved;
      if (!solved) p.sols.clear();
      if (o.json)
        appendJson(fixed_fields, b.lines[i], b.rows.data() + 16 * i, b.codes[i], message(p, b.codes[i]), p.sols,
                   p.text);
      else
        appendCsv(b.all, b.lines[i], b.codes[i], p.sols, p.text);
    }
  }
};

BatchWriter::BatchWriter(const ChainIkSolverPos_Analytic& solver, BatchTextOptions options)
    : impl_(std::make_unique<Impl>(solver, std::move(options))) {}
BatchWriter::~BatchWriter() = default;

std::string BatchWriter::header(bool all) const {
  if (impl_->o.json) return {};
  std::string h = all ? "line,error_code,branch" : "line,error_code";
  for (const std::string& name : impl_->o.joint_names) h += ",q_" + name;
  return h + ",status,turn,in_limits\n";
}

std::uint64_t BatchWriter::format(const BatchBlock& b, const std::function<void(std::string_view)>& write) {
  const std::size_t n = b.size();
  std::vector<Impl::Part>& parts = impl_->parts;
  const std::size_t used = std::min(parts.size(), n / 1024 + 1);  // a small block: fewer parts
  core::detail::parallelFor(used, impl_->o.threads, 1, [&](std::size_t k, std::size_t, unsigned) {
    impl_->formatRange(b, k * n / used, (k + 1) * n / used, parts[k]);
  });
  std::uint64_t failed = 0;
  for (std::size_t k = 0; k < used; ++k) {
    write(parts[k].text);
    failed += parts[k].failed;
  }
  return failed;
}

}  // namespace kuka_kdl::ik
