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
#include <kuka_kdl/report/ik_report.hpp>

#include <kuka_kdl/ik/batch_io.hpp>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string_view>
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

// The frame of 16 row-major numbers \p v (ik::frameRowsProblem's rule); \p what names the argument.
KDL::Frame checkedFrame(const double* v, const std::string& what) {
  if (const std::string why = ik::frameRowsProblem(v); !why.empty()) throw UsageError(what + ": " + why);
  return ik::frameFromRows(v);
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

// The report's fields of every answer: the model, the chain, the solver and the target.
report::IkReport reportOf(const IkArgs& a, const LoadedChain& loaded, const KDL::Frame& target) {
  report::IkReport r;
  r.model = loaded.path, r.robot = loaded.model->name(), r.base = loaded.chain.base, r.tip = loaded.chain.tip;
  r.solver = a.solver;
  r.joint_names = loaded.chain.jointNames();
  r.target = target;
  return r;
}

void print(const IkArgs& a, const report::IkReport& r) {
  std::cout << (a.json ? report::ikJson(r) : report::ikText(r));
}

// The chain is not one the solver can serve (not OPW-class, no joints): exit 1 with the code and the
// reason, as JSON too, so that a script can tell it from a usage error.
int refused(const IkArgs& a, const LoadedChain& loaded, const KDL::Frame& target, const IkSolverHandle& handle) {
  report::IkReport r = reportOf(a, loaded, target);
  r.error_code = handle.code;
  r.message = handle.error;
  r.property = handle.property;
  print(a, r);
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

// The KUKA Status of \p q: the branch of the closed form that this q is (mod 2π); -1 without one.
int classify(ChainIkSolverPos_Analytic* opw, const KDL::Frame& target, const KDL::JntArray& q) {
  if (!opw || q.rows() != 6) return -1;  // (a seed of another size: CartToJntAll has no branch either)
  ik::IkSolutionSet set;
  opw->CartToJntAll(target, set, &q);
  const int branch = ik::branchOf(set, q.data.data());
  return branch < 0 ? -1 : set.solutions[static_cast<std::size_t>(branch)].status;
}

// The code and the solutions of the target into \p out.
void solve(const IkArgs& a, const KinematicChain& kc, const IkSolvers& s, const KDL::Frame& target,
           const KDL::JntArray& seed, report::IkReport& out) {
  const unsigned n = kc.dof();
  if (a.all) {
    ik::IkSolutionSet set;
    out.error_code = s.opw->CartToJntAll(target, set, a.seed.empty() ? nullptr : &seed);
    for (const auto& sol : set.solutions)
      if (sol.valid)
        out.solutions.push_back(
            {std::vector<double>(sol.q.begin(), sol.q.begin() + n), sol.status, sol.turn, sol.in_limits, sol.branch});
    return;
  }
  KDL::JntArray q(n);
  out.error_code = a.status >= 0 ? s.opw->CartToJntStatusTurn(target, static_cast<std::uint8_t>(a.status),
                                                              static_cast<std::uint8_t>(a.turn), q)
                                 : s.handle.solver->CartToJnt(seed, target, q);
  if (out.error_code < 0) return;
  const KDL::JntArray lo = kc.lowerLimits(), hi = kc.upperLimits();
  bool in_limits = true;
  for (unsigned i = 0; i < n && in_limits; ++i) in_limits = !(q(i) < lo(i) || q(i) > hi(i));
  out.solutions.push_back({std::vector<double>(q.data.data(), q.data.data() + n), classify(s.opw, target, q),
                           n == 6 ? conventions::kukaTurn(q.data.data()) : -1, in_limits, -1});
}

// ---------------------------------------------------------------------------------------------------
// ik --batch: targets streamed from a file or stdin in blocks (ik::BatchReader: the lines found here, parsed
// on the workers), each block solved once on all cores (ik::solveBatchBlock) and its CSV or JSON Lines text
// (ik::BatchWriter, formatted on the workers) written here, then the next.

std::string grouped(std::uint64_t v) {  // 1234567 -> "1,234,567"
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

// Where the results go: stdout (no --out, or --out -), or --out FILE through an AtomicFile that replaces
// FILE only when every block is written (streamed: bounded memory).
class BatchOutput {
 public:
  explicit BatchOutput(const std::string& path) {
    if (!path.empty() && path != "-") file_.emplace(path, "--out " + printable(path));
  }
  void write(std::string_view text) {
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
  void update(std::uint64_t done, std::uint64_t failed, const ik::BatchReader& in, bool final) {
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

// \p read() with the reader's message as a usage error (the input's own prefixed with --batch).
template <typename Read>
auto batchInput(Read read) {
  try {
    return read();
  } catch (const ik::BatchInputError& e) {
    throw UsageError(e.line() ? std::string(e.what()) : "--batch " + std::string(e.what()));
  }
}

ik::BatchTextOptions textOptions(const IkArgs& a, const LoadedChain& loaded) {
  ik::BatchTextOptions o;
  o.json = a.json;
  o.model = loaded.path, o.robot = loaded.model->name(), o.base = loaded.chain.base, o.tip = loaded.chain.tip;
  o.solver = a.solver;
  for (const auto& j : loaded.chain.joints) o.joint_names.push_back(a.json ? j.name : safeFileName(j.name));
  o.threads = a.threads < 0 ? 0u : static_cast<unsigned>(a.threads);
  return o;
}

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
  const unsigned threads = a.threads < 0 ? 0u : static_cast<unsigned>(a.threads);
  const auto in = batchInput([&a, threads] {
    return std::make_unique<ik::BatchReader>(
        a.batch, a.pose_format == "kuka" ? ik::PoseFormat::kuka : ik::PoseFormat::frame, threads);
  });
  BatchOutput out(a.out);
  ik::BatchWriter writer(opw, textOptions(a, loaded));
  BatchProgress progress(a.progress);
  ik::BatchOptions options;
  options.threads = threads;
  out.write(writer.header(a.all));
  ik::BatchBlock block;
  std::uint64_t done = 0, failed = 0, far = 0;  // far: targets (m) beyond twice the reach
  while (batchInput([&] { return in->read(block); })) {
    if (a.pose_format != "kuka")
      for (std::size_t i = 0; i < block.size(); ++i) {
        const double* m = block.rows.data() + 16 * i;
        far += !units.targetPlausible(KDL::Vector(m[3], m[7], m[11]));
      }
    // Solved once: the nearest call gives the Status and Turn as well.
    ik::solveBatchBlock(opw, a.all, a.all && a.seed.empty() ? nullptr : seed.data.data(), options, block);
    failed += writer.format(block, [&out](std::string_view text) { out.write(text); });
    done += block.size();
    progress.update(done, failed, *in, false);
  }
  out.commit();
  progress.update(done, failed, *in, true);
  if (far > 0)
    std::cerr << "kuka-kdl ik: warning: --batch: " << grouped(far) << " of " << grouped(done)
              << " targets are farther from the base than twice the arm's reach (2 x "
              << core::general(units.reach(), 4) << " m): millimetres given as metres?\n";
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
  report::IkReport r = reportOf(a, loaded, target);
  solve(a, loaded.chain, solvers, target, seed, r);
  r.solved = r.error_code >= 0 && !r.solutions.empty();
  r.message = solvers.handle.solver->strError(r.error_code);
  print(a, r);
  return r.solved ? kOk : kFindings;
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
