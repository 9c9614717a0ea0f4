// ik::loadSolverPlugin: dlopen() a shared library, check that it is a kuka_kdl solver plugin of this minor
// version, let it add its solvers and register them all or none. Plugins are never unloaded.
#include "solver_registry_internal.hpp"

#include <kuka_kdl/core/version.hpp>
#include <kuka_kdl/ik/solver_plugin.hpp>

#include <dlfcn.h>
#include <link.h>

#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>

namespace kuka_kdl::ik {

namespace {

namespace fs = std::filesystem;

using VersionFunction = const char* (*)();
using EntryFunction = int (*)(SolverRegistrar*);

// The plugins loaded, by dlopen handle (one per file, whichever path named it), with the names each
// registered; one load at a time, so that a plugin's entry point never runs twice at once (recursive: a
// plugin's constructor or entry point may load another plugin).
struct Loaded {
  std::recursive_mutex mutex;
  std::map<void*, std::vector<std::string>> names;
};

Loaded& loaded() {
  static Loaded* l = new Loaded;  // never destroyed, like the plugins
  return *l;
}

PluginLoad failed(PluginLoad r, PluginFailure why, const std::string& message) {
  r.failure = why;
  r.error = "solver plugin '" + r.path + "': " + message;
  return r;
}

// "0.5" of "0.5.0"; the whole text if it has no second dot.
std::string majorMinor(const std::string& v) {
  const std::size_t a = v.find('.');
  const std::size_t b = a == std::string::npos ? a : v.find('.', a + 1);
  return b == std::string::npos ? v : v.substr(0, b);
}

// \p symbol of the plugin's own file, not of one of its dependencies (dlsym searches those too); null if
// the file does not define it.
void* ownSymbol(void* handle, const char* symbol) {
  dlerror();
  void* p = dlsym(handle, symbol);
  if (!p) return nullptr;
  struct link_map* map = nullptr;
  Dl_info info{};
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || !map || dladdr(p, &info) == 0 || !info.dli_fname) return nullptr;
  return std::strcmp(info.dli_fname, map->l_name) == 0 ? p : nullptr;
}

// The path to hand to dlopen: absolute (so that dlopen never searches LD_LIBRARY_PATH), or why not.
std::string openablePath(const std::string& path, std::string& problem) {
  std::error_code ec;
  if (path.empty()) {
    problem = "the path is empty";
    return {};
  }
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    problem = "no such file";
    return {};
  }
  if (!fs::is_regular_file(st)) {
    problem = "not a regular file";
    return {};
  }
  const fs::path abs = fs::absolute(path, ec);
  if (ec) {
    problem = "cannot make the path absolute: " + ec.message();
    return {};
  }
  return abs.string();
}

// The version check and the entry point; the plugin's solvers registered all or none.
PluginLoad registerFrom(PluginLoad r, void* handle) {
  auto version = reinterpret_cast<VersionFunction>(ownSymbol(handle, kPluginVersionSymbol));
  auto entry = reinterpret_cast<EntryFunction>(ownSymbol(handle, kPluginEntrySymbol));
  if (!version || !entry)
    return failed(std::move(r), PluginFailure::no_entry_point,
                  std::string("not a kuka_kdl solver plugin: it does not define ") +
                      (entry ? kPluginVersionSymbol : kPluginEntrySymbol) +
                      " (a plugin is built with KUKA_KDL_SOLVER_PLUGIN of kuka_kdl/ik/solver_plugin.hpp)");
  const char* built = version();
  const std::string ours = core::version();
  if (!built || majorMinor(built) != majorMinor(ours))
    return failed(std::move(r), PluginFailure::version_mismatch,
                  "it was built against kuka_kdl " + std::string(built ? built : "(none)") + ", this is kuka_kdl " +
                      ours + ": rebuild it against " + majorMinor(ours) +
                      " (a plugin works only with the minor version it was built against)");
  SolverRegistrar registrar;
  int rc = 0;
  try {
    rc = entry(&registrar);
  } catch (const std::exception& e) {
    return failed(std::move(r), PluginFailure::registration_refused, std::string("its entry point threw: ") + e.what());
  } catch (...) {
    return failed(std::move(r), PluginFailure::registration_refused, "its entry point threw");
  }
  if (rc != 0 || !registrar.failure().empty())
    return failed(
        std::move(r), PluginFailure::registration_refused,
        "it could not register its solvers: " +
            (registrar.failure().empty() ? "its entry point returned " + std::to_string(rc) : registrar.failure()));
  if (registrar.entries().empty())
    return failed(std::move(r), PluginFailure::registration_refused, "it registers no solver");
  const core::Result reg = detail::registerAll(registrar.entries(), "the plugin '" + r.path + "'", nullptr);
  if (!reg) return failed(std::move(r), PluginFailure::registration_refused, reg.message);
  for (const auto& e : registrar.entries()) r.names.push_back(e.name);
  return r;
}

}  // namespace

PluginLoad loadSolverPlugin(const std::string& path) {
  PluginLoad r;
  r.path = path;
  std::string problem;
  const std::string file = openablePath(path, problem);
  if (file.empty()) return failed(std::move(r), PluginFailure::no_file, problem);
  Loaded& l = loaded();
  std::lock_guard lock(l.mutex);
  dlerror();
  // RTLD_NOW: a missing symbol fails here, with dlerror's text, not at a later call; RTLD_LOCAL: its
  // symbols serve no other plugin; RTLD_NODELETE: never unmapped, whatever dlclose()s it.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) {
    const char* why = dlerror();
    return failed(std::move(r), PluginFailure::cannot_open,
                  std::string("cannot be loaded: ") + (why ? why : "dlopen() failed"));
  }
  if (const auto it = l.names.find(handle); it != l.names.end()) {
    dlclose(handle);  // the extra reference this dlopen() took; the plugin stays (the first one, NODELETE)
    r.names = it->second;
    r.already_loaded = true;
    return r;
  }
  r = registerFrom(std::move(r), handle);
  if (r) l.names.emplace(handle, r.names);
  return r;
}

}  // namespace kuka_kdl::ik
