#include <kuka_kdl/core/read_file.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace kuka_kdl::core {

namespace {

std::string kindOf(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "is a socket";
  return "is not a regular file";
}

std::string sizeText(std::size_t bytes) {
  return bytes >= kMiB ? std::to_string(bytes / kMiB) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

std::string nonRegularReason(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  return kindOf(st.st_mode);
}

Result readFile(const std::string& path, std::string& contents, std::size_t max_bytes, const std::string& what,
                bool dash_is_stdin) {
  contents.clear();
  const bool is_stdin = dash_is_stdin && path == "-";
  if (path.find('\0') != std::string::npos) {  // the system would open the name up to its NUL: another file
    std::string shown;                         // a NUL in a message would end it (what() is a C string)
    for (const char c : path) shown += c == '\0' ? std::string("\\0") : std::string(1, c);
    return Result::failure(Outcome::io_error,
                           (what.empty() ? "" : what + " '" + shown + "': ") + "its name holds a NUL byte", shown);
  }
  const std::string name = what.empty() ? "" : what + " '" + path + "'" + (is_stdin ? " (stdin)" : "") + ": ";
  const auto fail = [&](const std::string& why) {
    contents.clear();
    return Result::failure(Outcome::io_error, name + why, path);
  };
  int fd = 0;
  if (!is_stdin) {
    // O_NONBLOCK: opening a FIFO never waits for a writer (it is refused below).
    fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
      const int e = errno;
      return fail(e == ENOENT ? std::string("no such file") : "cannot open (" + std::string(std::strerror(e)) + ")");
    }
  }
  struct Closer {
    int fd;
    bool own;
    ~Closer() {
      if (own) ::close(fd);
    }
  } closer{fd, !is_stdin};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return fail("cannot read (" + std::string(std::strerror(errno)) + ")");
  const std::string kind = kindOf(st.st_mode);
  if (S_ISDIR(st.st_mode) || (!is_stdin && !kind.empty()))
    return fail(kind + (dash_is_stdin ? "; give a regular file (or '-' for stdin)" : "; give a regular file"));
  if (!is_stdin) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  const std::string too_large = "larger than " + sizeText(max_bytes) + ", the cap on this input";
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > max_bytes) return fail(too_large);
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) {  // a non-blocking stdin: wait for data
        pollfd p{fd, POLLIN, 0};
        ::poll(&p, 1, -1);
        continue;
      }
      return fail("read error (" + std::string(std::strerror(errno)) + ")");
    }
    if (contents.size() + static_cast<std::size_t>(n) > max_bytes) return fail(too_large);
    contents.append(buf, static_cast<std::size_t>(n));
  }
  return Result::success();
}

}  // namespace kuka_kdl::core
