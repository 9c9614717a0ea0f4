#include "data_dirs.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>

#ifndef KUKA_KDL_BIN_TO_DATA
#error "KUKA_KDL_BIN_TO_DATA (the relative path from the installed bindir to the datadir) is set by CMake"
#endif

namespace kuka_kdl::cli {

namespace {

bool isRegularFile(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// The folder of the running executable, links resolved; empty when /proc is not mounted.
std::string executableDir() {
  char buf[PATH_MAX + 1];
  const ssize_t n = ::readlink("/proc/self/exe", buf, PATH_MAX);
  if (n <= 0) return {};
  std::string exe(buf, static_cast<std::size_t>(n));
  if (char* real = ::realpath(exe.c_str(), nullptr)) {
    exe = real;
    std::free(real);
  }
  const std::size_t slash = exe.rfind('/');
  return slash == std::string::npos ? std::string() : exe.substr(0, slash == 0 ? 1 : slash);
}

std::vector<std::string> computeDataDirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("KUKA_KDL_DATA_DIR"); env != nullptr && *env != '\0') dirs.emplace_back(env);
  const std::string exe_dir = executableDir();
  if (!exe_dir.empty()) {
    dirs.push_back(exe_dir + "/" KUKA_KDL_BIN_TO_DATA "/kuka_kdl");
    dirs.push_back(exe_dir + "/share/kuka_kdl");
  }
  return dirs;
}

}  // namespace

const std::vector<std::string>& dataDirs() {
  static const std::vector<std::string> dirs = computeDataDirs();
  return dirs;
}

std::optional<std::string> findDataFile(const std::string& relative) {
  for (const std::string& d : dataDirs())
    if (isRegularFile(d + "/" + relative)) return d + "/" + relative;
  return std::nullopt;
}

std::string dataDirsText() {
  std::string text;
  for (const std::string& d : dataDirs()) text += (text.empty() ? "" : ", ") + d;
  return text.empty() ? "none" : text;
}

}  // namespace kuka_kdl::cli
