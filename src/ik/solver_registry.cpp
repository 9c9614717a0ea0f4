// ik::registerSolver and its registry: names -> factories, behind one reader/writer lock.
#include "solver_registry_internal.hpp"

#include <algorithm>
#include <mutex>
#include <shared_mutex>

namespace kuka_kdl::ik {

namespace {

constexpr std::size_t kMaxNameLength = 64;

struct Entry {
  std::string name;
  std::shared_ptr<const SolverFactory> factory;
  std::string origin;  // "the program", "the plugin FILE"
  std::uint64_t id;
};

struct Registry {
  std::shared_mutex mutex;
  std::vector<Entry> entries;  // in the order of registration
  std::uint64_t next_id = 1;
};

// Never destroyed: a factory may be looked up from a thread or an atexit handler that outlives static
// destruction, and its code (a plugin's) is never unmapped either.
Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

const Entry* findLocked(const Registry& r, const std::string& name) {
  for (const Entry& e : r.entries)
    if (e.name == name) return &e;
  return nullptr;
}

bool nameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
}

core::Result refused(const std::string& name, std::string why) {
  return core::Result::failure(core::Outcome::invalid_input, std::move(why), name);
}

}  // namespace

std::string solverNameProblem(const std::string& name) {
  if (name.empty()) return "a solver name must not be empty";
  const std::string quoted = "solver name '" + name + "'";
  if (name.size() > kMaxNameLength) return quoted + " is longer than " + std::to_string(kMaxNameLength) + " characters";
  if (!(name[0] >= 'a' && name[0] <= 'z') || !std::all_of(name.begin(), name.end(), nameCharacter))
    return quoted + " is malformed: a lower-case letter first, then lower-case letters, digits, '-', '_' or '.'";
  const auto& builtins = detail::builtinSolverNames();
  if (std::find(builtins.begin(), builtins.end(), name) != builtins.end())
    return quoted + " is a built-in solver's: a built-in cannot be replaced";
  if (name == "list") return quoted + " is reserved (the command line's `--solver list`)";
  return {};
}

namespace detail {

std::shared_ptr<const SolverFactory> findRegisteredSolver(const std::string& name) {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  const Entry* e = findLocked(r, name);
  return e ? e->factory : nullptr;
}

core::Result registerAll(const std::vector<SolverRegistrar::Entry>& entries, const std::string& origin,
                         std::vector<std::uint64_t>* ids) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string& name = entries[i].name;
    if (std::string why = solverNameProblem(name); !why.empty()) return refused(name, why);
    if (!entries[i].factory) return refused(name, "solver '" + name + "' has an empty factory");
    for (std::size_t k = 0; k < i; ++k)
      if (entries[k].name == name) return refused(name, "solver name '" + name + "' is given twice");
  }
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  for (const auto& e : entries)
    if (const Entry* taken = findLocked(r, e.name))
      return refused(e.name, "solver name '" + e.name + "' is already registered, by " + taken->origin);
  if (ids) ids->clear();
  for (const auto& e : entries) {
    r.entries.push_back({e.name, std::make_shared<const SolverFactory>(e.factory), origin, r.next_id});
    if (ids) ids->push_back(r.next_id);
    ++r.next_id;
  }
  return core::Result::success();
}

bool unregisterById(const std::string& name, std::uint64_t id) {
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  const auto it =
      std::find_if(r.entries.begin(), r.entries.end(), [&](const Entry& e) { return e.name == name && e.id == id; });
  if (it == r.entries.end()) return false;
  r.entries.erase(it);
  return true;
}

}  // namespace detail

core::Result registerSolver(const std::string& name, SolverFactory factory) {
  return detail::registerAll({{name, std::move(factory)}}, "the program", nullptr);
}

bool unregisterSolver(const std::string& name) {
  Registry& r = registry();
  std::unique_lock lock(r.mutex);
  const auto it = std::find_if(r.entries.begin(), r.entries.end(), [&](const Entry& e) { return e.name == name; });
  if (it == r.entries.end()) return false;
  r.entries.erase(it);
  return true;
}

std::vector<std::string> registeredSolverNames() {
  Registry& r = registry();
  std::shared_lock lock(r.mutex);
  std::vector<std::string> names;
  names.reserve(r.entries.size());
  for (const Entry& e : r.entries) names.push_back(e.name);
  return names;
}

ScopedSolverRegistration::ScopedSolverRegistration(const std::string& name, SolverFactory factory) : name_(name) {
  std::vector<std::uint64_t> ids;
  result_ = detail::registerAll({{name, std::move(factory)}}, "the program", &ids);
  if (result_) id_ = ids.front();
}

ScopedSolverRegistration::ScopedSolverRegistration(ScopedSolverRegistration&& other) noexcept
    : name_(std::move(other.name_)), result_(std::move(other.result_)), id_(std::exchange(other.id_, 0)) {}

ScopedSolverRegistration& ScopedSolverRegistration::operator=(ScopedSolverRegistration&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) detail::unregisterById(name_, id_);
    name_ = std::move(other.name_);
    result_ = std::move(other.result_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

ScopedSolverRegistration::~ScopedSolverRegistration() {
  if (id_ != 0) detail::unregisterById(name_, id_);
}

}  // namespace kuka_kdl::ik
