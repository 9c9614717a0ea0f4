#include "cli_common.hpp"

#include "data_dirs.hpp"

#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/validation/validate.hpp>

#include <sys/stat.h>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace kuka_kdl::cli {

namespace {
bool isFile(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
}  // namespace

std::string resolveModel(const std::string& arg) {
  if (arg == "-" || isFile(arg)) return arg;
  const bool bare_name = arg.find('/') == std::string::npos;
  if (bare_name) {
    const std::string file = arg.size() > 5 && arg.compare(arg.size() - 5, 5, ".urdf") == 0 ? arg : arg + ".urdf";
    if (const char* env = std::getenv("KUKA_KDL_URDF_DIR"); env != nullptr && *env != '\0')
      if (isFile(std::string(env) + "/" + file)) return std::string(env) + "/" + file;
    if (const std::optional<std::string> shipped = findDataFile("urdf/" + file)) return *shipped;
  }
  const std::string kind = nonRegularReason(arg);
  if (!kind.empty()) throw UsageError("MODEL '" + arg + "': " + kind + "; give a URDF file, '-' or kr16ks, kr6");
  throw UsageError("MODEL '" + arg + "': no such file" +
                   (bare_name ? " (nor a built-in model: kr16ks, kr6)" : std::string()));
}

namespace {

LoadedChain loadChainOf(const std::string& model_arg, const std::string& base, const std::string& tip, bool tool) {
  LoadedChain l;
  l.path = resolveModel(model_arg);
  const std::string text = readInput(l.path, kUrdfCap, "MODEL");
  try {
    l.model = std::make_unique<RobotModel>(RobotModel::fromString(text, l.path));
    l.chain = l.model->defaultChain(base, tool ? l.model->toolChainEnds(base, tip).tip : tip);
  } catch (const ModelError& e) {
    throw UsageError(e.what());
  }
  return l;
}

}  // namespace

LoadedChain loadChain(const std::string& model_arg, const std::string& base, const std::string& tip) {
  return loadChainOf(model_arg, base, tip, false);
}

LoadedChain loadToolChain(const std::string& model_arg, const std::string& base, const std::string& tip) {
  return loadChainOf(model_arg, base, tip, true);
}

void refuseBadCollisionInput(const std::string& path) {
  validation::Options quick;
  quick.chain_checks = false;
  quick.states = 0;
  const validation::Report r = validation::validateString(readInput(path, kUrdfCap, "MODEL"), path, quick);
  for (const validation::Finding& f : r.findings)
    if (f.severity == validation::Severity::error &&
        (f.code == "xml.non_finite" || f.code == "collision.mesh_unreadable" || f.code == "collision.bad_shape"))
      throw UsageError(path + (f.line > 0 ? ":" + std::to_string(f.line) : "") + ": " +
                       (f.element.empty() ? "" : f.element + ": ") + f.message);
}

std::shared_ptr<collision::CollisionModel> loadCollisionModel(const LoadedChain& loaded,
                                                              const std::vector<std::string>& package_paths,
                                                              const std::string& acm_file,
                                                              collision::AllowedCollisionMatrix& acm) {
  if (loaded.path != "-") refuseBadCollisionInput(loaded.path);
  collision::MeshOptions meshes;
  meshes.urdf_path = loaded.path;
  meshes.package_paths = package_paths;
  try {
    auto model =
        std::make_shared<collision::CollisionModel>(collision::CollisionModel::fromModel(*loaded.model, meshes));
    if (!acm_file.empty()) acm = collision::readSrdf(acm_file, *model);
    return model;
  } catch (const collision::CollisionError& e) {
    throw UsageError((acm_file.empty() ? "" : "--acm / ") + std::string(e.what()));
  }
}

task::ReportHeader reportHeader(const LoadedChain& loaded) {
  return {loaded.path, loaded.model->name(), loaded.chain.base, loaded.chain.tip};
}

double parseNumber(const std::string& text, const std::string& what) {
  std::string problem;
  const std::optional<double> v = core::finiteNumber(text, problem);
  if (!v) throw UsageError(what + ": " + problem);
  return *v;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    out.push_back(parseNumber(text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos), what));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

KDL::JntArray parseJointValues(const std::string& text, const std::string& what, unsigned n, bool degrees) {
  KDL::JntArray a(n);
  if (text.empty()) return a;
  const auto v = parseNumberList(text, what);
  if (v.size() != n)
    throw UsageError(what + ": " + std::to_string(v.size()) + " values for " + std::to_string(n) + " joints");
  for (unsigned i = 0; i < n; ++i) a(i) = degrees ? v[i] * core::kPi / 180 : v[i];
  return a;
}

void warnJointUnits(const std::string& who, const std::string& what, const model::UnitCheck& check,
                    const KDL::JntArray& q, bool degrees) {
  if (q.rows() != check.dof() || check.jointsPlausible(q.data.data())) return;
  for (const model::UnitHint& h : check.joints(q.data.data()))
    std::cerr << who << ": warning: " << what << ": " << printable(h.message)
              << (degrees ? " (they were read as degrees: --deg)" : " (--deg takes degrees)") << "\n";
}

void warnTargetUnits(const std::string& who, const std::string& what, const model::UnitCheck& check,
                     const KDL::Frame& target) {
  if (const auto h = check.target(target)) std::cerr << who << ": warning: " << what << ": " << h->message << "\n";
}

namespace {
struct DeprecatedAlias {
  CLI::App* sub;
  CLI::Option* option;
  CLI::Option* current;
  std::string old_name, new_name;
};
std::vector<DeprecatedAlias>& deprecatedAliases() {
  static std::vector<DeprecatedAlias> aliases;
  return aliases;
}
}  // namespace

void addDeprecatedAlias(CLI::App* sub, const std::string& old_name, CLI::Option* current, std::string& target) {
  CLI::Option* old = sub->add_option(old_name, target, "deprecated: " + current->get_name())->group("");
  deprecatedAliases().push_back({sub, old, current, old_name, current->get_name()});
}

bool printDeprecationNotes() {
  for (const DeprecatedAlias& a : deprecatedAliases()) {
    if (!a.sub->parsed() || a.option->count() == 0) continue;
    const std::string who = "kuka-kdl " + a.sub->get_name() + ": ";
    if (a.current->count() > 0) {
      std::cerr << who << a.old_name << " is the deprecated spelling of " << a.new_name << ": give one of them\n";
      return false;
    }
    std::cerr << who << "note: " << a.old_name << " is deprecated, use " << a.new_name << "\n";
  }
  return true;
}

CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          parseNumber(text, "value");
        } catch (const UsageError& e) {
          return std::string(e.what()).substr(7);  // without "value: "
        }
        return std::string();
      },
      "NUMBER");
}

std::string asciiLower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

}  // namespace kuka_kdl::cli
