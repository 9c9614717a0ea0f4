/// \file
/// \brief Batch IK files (`kuka-kdl ik --batch`): the reader of target lines (16 numbers of a 4x4 frame,
///        or KUKA X,Y,Z,A,B,C), a block solved once by the plain-data batch calls, and the CSV / JSON Lines
///        text of its results. The library only reads and formats; the caller writes the text.
#pragma once

#include <kuka_kdl/ik/batch.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace kuka_kdl::ik {

namespace detail {
class BatchLines;  // the reader's lines (src/ik/batch_io.cpp)
}  // namespace detail

/// \brief A batch input that cannot be read, or one of its lines that is not a target. what() is the whole
///        message: "LABEL:LINE: field 3: 'x' is not a finite number" for a line, "LABEL: why" for the input.
class BatchInputError : public std::runtime_error {
 public:
  BatchInputError(const std::string& what, std::size_t line) : std::runtime_error(what), line_(line) {}
  /// The line at fault (1-based), or 0 when the input as a whole is (not a regular file, a read error).
  std::size_t line() const noexcept { return line_; }

 private:
  std::size_t line_;
};

/// How a batch line gives its target.
enum class PoseFormat {
  frame,  ///< 16 numbers, the 4x4 frame row-major (m)
  kuka,   ///< 6 numbers X,Y,Z,A,B,C (mm, deg)
};

/// \brief Why 16 row-major numbers are not a target frame ("the last row must be 0,0,0,1", a rotation part
///        that is not orthonormal within Tolerances::target, or a mirror), empty if they are one.
std::string frameRowsProblem(const double* v);

/// \brief One block of a batch: the targets, their input lines, and what the batch gave for them.
struct BatchBlock {
  std::vector<double> rows;                 ///< 16 per target: the 4x4 frame, row-major (m)
  std::vector<std::size_t> lines;           ///< the input line of each target (1-based)
  std::vector<int> codes;                   ///< per target: the code of CartToJnt (nearest) or CartToJntAll (all)
  bool all = false;                         ///< solved by solveAllBatch (the branch arrays), else by solveNearestBatch
  std::vector<double> q;                    ///< nearest: 6 per target; all: 8·6 per target
  std::vector<std::int8_t> status;          ///< nearest: per target (-1: none); all: unused
  std::vector<std::uint8_t> turn;           ///< nearest: per target; all: 8 per target
  std::vector<std::uint8_t> in_limits;      ///< nearest: per target; all: 8 per target (0 or 1)
  std::vector<std::uint8_t> valid;          ///< all: 8 per target (0 or 1)
  std::vector<std::uint8_t> branch_status;  ///< all: 8 per target
  std::size_t size() const noexcept { return lines.size(); }
};

/// Targets a block holds by default (about 34 MB of results with all branches).
constexpr std::size_t kBatchBlockTargets = 65536;

/// \brief The target lines of a batch file or of stdin, read 1 MiB at a time (bounded memory whatever the
///        size of the input). A line holds one target (numbers separated by a comma, blanks, or both); blank
///        lines and comments ('#' to the end of the line) are skipped; "\r\n" ends a line too. The calling
///        thread only finds the lines of a block; they are parsed on the library's worker threads.
class BatchReader {
 public:
  /// \p path a regular file, or "-" for stdin; \p threads parse a block's lines (0 = all cores).
  /// \throws BatchInputError (line 0): not a regular file, no such file.
  BatchReader(const std::string& path, PoseFormat format, unsigned threads = 1);
  ~BatchReader();
  BatchReader(const BatchReader&) = delete;
  BatchReader& operator=(const BatchReader&) = delete;

  /// \brief The next targets, at most \p max_targets, into \p block (its targets and lines replaced).
  /// \return false when the input had no more target.
  /// \throws BatchInputError for the first line that is not a target, or a read error (whichever comes first
  ///         in the input).
  bool read(BatchBlock& block, std::size_t max_targets = kBatchBlockTargets);
  std::uint64_t bytesRead() const noexcept;  ///< up to the end of the last line taken
  std::uint64_t size() const noexcept;       ///< a regular file's size, else 0

 private:
  std::unique_ptr<detail::BatchLines> in_;
  PoseFormat format_;
  unsigned threads_;
};

/// \brief Solves \p block once: every branch (solveAllBatch with \p seed, or none) when \p all, else the
///        solution nearest to \p seed (solveNearestBatch, with its Status, Turn and limit check).
/// \param seed 6 joint values; may be null with \p all (no seed), else a seed of zeros is used.
BatchSummary solveBatchBlock(const ChainIkSolverPos_Analytic& solver, bool all, const double* seed,
                             const BatchOptions& options, BatchBlock& block);

/// \brief What every line of a batch's JSON Lines output shares, and the form of the output.
struct BatchTextOptions {
  bool json = false;                            ///< JSON Lines, else CSV
  std::string model, robot, base, tip, solver;  ///< JSON: the fields of `kuka-kdl ik --json`
  std::vector<std::string> joint_names;         ///< JSON: joint_names; CSV: the q_ columns (as given)
  unsigned threads = 1;                         ///< the threads that format a block (0 = all cores)
};

/// \brief The text of a batch's results: CSV (a header, then one row per solution, one row with the code
///        and empty fields for a target without one; q in rad) or JSON Lines (per target the fields of
///        `kuka-kdl ik --json` after "line"). A block is formatted in parts on the worker threads.
class BatchWriter {
 public:
  /// \p solver gives the codes' messages; it must outlive the writer.
  BatchWriter(const ChainIkSolverPos_Analytic& solver, BatchTextOptions options);
  ~BatchWriter();
  BatchWriter(const BatchWriter&) = delete;
  BatchWriter& operator=(const BatchWriter&) = delete;

  /// The CSV header line ("line,error_code[,branch],q_…,status,turn,in_limits\n"); empty for JSON Lines.
  std::string header(bool all) const;
  /// \brief The text of \p block, handed to \p write part after part, in input order, on the calling thread.
  /// \return the block's targets without a solution.
  std::uint64_t format(const BatchBlock& block, const std::function<void(std::string_view)>& write);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kuka_kdl::ik
