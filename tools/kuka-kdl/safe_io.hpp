// The kuka-kdl tool's one place for input and output: a capped reader that refuses what is not a
// regular file, atomic files, output folders swapped in whole, the plot subprocess with a time bound,
// and messages made safe to print. (The JSON is the library's: its reports render it.)
#pragma once

#include <kuka_kdl/core/read_file.hpp>

#include <sys/stat.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

namespace kuka_kdl::cli {

/// Input size caps (bytes): the library's (core/read_file.hpp), docs/cli.md.
using core::kMiB;
using core::kProgramCap;
using core::kSolidsCap;
using core::kUrdfCap;

using core::nonRegularReason;

/// core::readFile for the CLI: \p what names the argument ("MODEL", "PROGRAM", "--solids").
/// \throws UsageError with core::readFile's message.
std::string readInput(const std::string& path, std::size_t cap, const std::string& what);

/// \p text made safe for a terminal: valid UTF-8 kept, control characters (except newline and tab) and
/// invalid bytes written as \xHH, and at most \p max_bytes of it (then "... (N more bytes)").
std::string printable(const std::string& text, std::size_t max_bytes = 4096);

/// \brief Everything written to std::cout while it lives goes through core::appendPrintable (newline and
///        tab kept): whatever a renderer forgets, no control character or invalid byte of a name reaches
///        the user's terminal raw. JSON and CSV pass unchanged (they hold no such bytes). Made once, in
///        main(); the CLI writes stdout through std::cout only (no printf).
class PrintableStdout {
 public:
  PrintableStdout();
  ~PrintableStdout();  ///< flushes, and gives std::cout its buffer back
  PrintableStdout(const PrintableStdout&) = delete;
  PrintableStdout& operator=(const PrintableStdout&) = delete;

 private:
  class Filter;
  std::unique_ptr<Filter> filter_;
  std::streambuf* previous_;
};

/// \brief A file that replaces \p path only when it is complete: written into a temporary file beside
///        it (".NAME.kuka-kdl-tmp.PID.XXXXXX") that commit() renames over \p path, so that a failure or a
///        kill never leaves a partial file. A symbolic link is written through (its target is replaced); an
///        existing file keeps its mode (and owner where allowed). Without commit() the temporary is
///        removed; the temporaries that killed runs left beside \p path (their process gone; those of
///        versions before 0.7 after an hour untouched) are removed when the next one is opened.
class AtomicFile {
 public:
  /// \p label names the file in messages ("--out res.csv"). \throws UsageError.
  AtomicFile(const std::string& path, std::string label);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view text);  ///< \throws UsageError (a full disk: the old file stays)
  void commit();                      ///< \throws UsageError (then the old file stays)

 private:
  std::string label_, target_, tmp_;
  struct stat st_ {};
  bool existed_ = false, committed_ = false;
  int fd_ = -1;
};

/// \p content into \p path through an AtomicFile. \throws UsageError naming the file.
void writeFileAtomically(const std::string& path, const std::string& content);

/// \brief An output folder (--out DIR) written as a whole: files go into a fresh temporary folder beside
///        DIR (".DIR.kuka-kdl-tmp.PID.N"), and commit() swaps it in for DIR in one rename (renameat2
///        RENAME_EXCHANGE), then deletes the previous set. Without commit() (a failure, an exception) the
///        temporary folder is removed and DIR stays as it was. Temporary folders of killed runs (their
///        process gone) are removed when the next run starts.
///
/// An existing DIR is replaced only if it is empty or holds nothing but files that \p ours accepts
/// (the names this subcommand writes): a folder with anything else is refused, never deleted.
class OutputDir {
 public:
  /// \p option names the argument in messages ("--out"); \p ours(name) says whether a file name in an
  /// existing DIR is one of this subcommand's outputs. \throws UsageError.
  OutputDir(const std::string& dir, std::string option, std::function<bool(const std::string&)> ours);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::string& staging() const { return staging_; }           ///< the temporary folder, for the plot script
  void write(const std::string& name, const std::string& content);  ///< into the temporary folder
  void add(const std::string& name) { names_.push_back(name); }     ///< a file written by someone else there
  void commit();                             ///< swaps the new set in. \throws UsageError (DIR then left as it was)
  std::vector<std::string> written() const;  ///< the final paths (DIR/name), after commit()
  std::string keptMessage() const;           ///< "--out DIR: left as it was ..." for a failed run

 private:
  std::string shown_;    // DIR as given, for messages and the written list
  std::string target_;   // DIR, absolute, normalised, symbolic links resolved
  std::string staging_;  // the temporary folder beside it
  std::string option_;
  std::vector<std::string> names_;
  bool existed_ = false;
  bool committed_ = false;
};

/// Runs tools/scripts/\p script (installed or in the source tree) on the folder \p dir with Debian's
/// python3 (where python3-matplotlib lives), for at most $KUKA_KDL_PLOT_TIMEOUT seconds (default 120);
/// its output goes to stderr. \throws UsageError saying what failed: not found, cannot start, the
/// script's own last message and exit code, killed by a signal, or out of time (then it is killed).
void runPlotScript(const std::string& script, const std::string& dir);

/// A file or folder name made from untrusted text (e.g. a URDF robot name): letters, digits, '-', '_'
/// and '.' kept, anything else '_', no leading '.', at most 64 bytes, "unnamed" if nothing is left.
std::string safeFileName(const std::string& text);

}  // namespace kuka_kdl::cli
