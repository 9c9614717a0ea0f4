/// \file
/// \brief Reading a whole input file, the one home of it (kuka_kdl::core): capped, and never blocking
///        on what is not a regular file (a FIFO is refused without waiting for a writer).
#pragma once

#include <kuka_kdl/core/result.hpp>

#include <cstddef>
#include <string>

namespace kuka_kdl::core {

constexpr std::size_t kMiB = 1024 * 1024;
/// The caps on the inputs the library and the CLI read (bytes).
constexpr std::size_t kUrdfCap = 256 * kMiB;   ///< a URDF
constexpr std::size_t kProgramCap = 8 * kMiB;  ///< a weld program (the paper's is 7 KB)
constexpr std::size_t kSolidsCap = 64 * kMiB;  ///< a solid model

/// \brief Reads the whole of \p path into \p contents, at most \p max_bytes. Anything that is not a regular
///        file (a directory, a device, a FIFO, a socket) is refused without blocking, and so is a \p path
///        holding a NUL byte (the system would open the name up to it: another file), shown as \0.
/// \param what names the input in the message ("MODEL", "PROGRAM"); empty: the message is the bare reason.
/// \param dash_is_stdin when true, \p path "-" is standard input (a pipe, a terminal or a device; read
///        until its end), the command line's convention; otherwise "-" is a file of that name.
/// \return ok, or Outcome::io_error with a message that names \p what and \p path ("MODEL 'x.urdf': no
///         such file", "...: is a FIFO (named pipe); give a regular file (or '-' for stdin)", "...: larger
///         than 256 MiB, the cap on this input", "...: read error (...)"), or without \p what just the reason
///         ("no such file"); where = \p path. On error \p contents is empty.
Result readFile(const std::string& path, std::string& contents, std::size_t max_bytes, const std::string& what,
                bool dash_is_stdin = false);

/// "is a directory", "is a device", "is a FIFO (named pipe)", "is a socket" for a path that exists and is
/// not a regular file; empty for a regular file or a path that does not exist.
std::string nonRegularReason(const std::string& path);

}  // namespace kuka_kdl::core
