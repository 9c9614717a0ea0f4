// Where kuka-kdl finds its data files (models, plot scripts, three.js): relative to its own executable,
// so that an installed tree keeps working after it is moved (docs/install.md "Relocation").
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace kuka_kdl::cli {

/// The folders that may hold the tool's data, in search order:
///   1. $KUKA_KDL_DATA_DIR, when set and not empty;
///   2. `<folder of the executable>/<bindir → datadir>/kuka_kdl` (installed: `P/bin/../share/kuka_kdl`);
///   3. `<folder of the executable>/share/kuka_kdl` (the build tree, which stages its data there).
/// The executable's folder is that of /proc/self/exe with links resolved; no absolute path is compiled in.
const std::vector<std::string>& dataDirs();

/// The first `<data dir>/<relative>` that is a regular file, or nothing.
std::optional<std::string> findDataFile(const std::string& relative);

/// dataDirs() joined by ", " for messages ("none" when there is none).
std::string dataDirsText();

}  // namespace kuka_kdl::cli
