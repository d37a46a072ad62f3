// Whole-file reads with a size bound, and atomic writes: the bytes go to a temporary file
// in the destination's folder (same file system, so rename(2) is atomic), are flushed with
// fsync, and only then replace the destination. On any failure the temporary is removed and
// the old file stays as it was.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "vc/core/error.hpp"
#include "vc/io/image_io.hpp"

namespace vc::io {
namespace {

std::string subject(const std::string& path) {
  return path == "-" ? std::string("stdin/stdout") : "file '" + path + "'";
}

[[noreturn]] void io_error(std::string_view op, const std::string& path, std::string_view what,
                           int err) {
  throw Error(ErrorCode::Io, op, subject(path), std::string(what) + ": " + std::strerror(err));
}

// Reads fd to its end, at most limit bytes.
std::vector<std::byte> read_fd(int fd, const std::string& path, std::size_t limit) {
  std::vector<std::byte> out;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    if (std::size_t(st.st_size) > limit)
      throw Error(ErrorCode::LimitExceeded, "read_file", subject(path),
                  "file of " + std::to_string(st.st_size) + " bytes exceeds the limit of " +
                      std::to_string(limit) + " bytes");
    out.reserve(std::size_t(st.st_size));
  }
  std::byte buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      io_error("read_file", path, "cannot read", errno);
    }
    if (n == 0) break;
    if (out.size() + std::size_t(n) > limit)
      throw Error(ErrorCode::LimitExceeded, "read_file", subject(path),
                  "input exceeds the limit of " + std::to_string(limit) + " bytes");
    out.insert(out.end(), buf, buf + n);
  }
  return out;
}

// Writes every byte or returns the errno of the failure (0 on success).
int write_all(int fd, std::span<const std::byte> bytes) {
  const std::byte* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += n;
    left -= std::size_t(n);
  }
  return 0;
}

}  // namespace

std::vector<std::byte> read_file(const std::string& path, std::size_t limit_bytes) {
  if (path == "-") return read_fd(STDIN_FILENO, path, limit_bytes);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) io_error("read_file", path, "cannot open", errno);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    io_error("read_file", path, "cannot read", EISDIR);
  }
  try {
    auto out = read_fd(fd, path, limit_bytes);
    ::close(fd);
    return out;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

void write_file_atomic(const std::string& path, std::span<const std::byte> bytes) {
  if (path == "-") {
    std::fflush(stdout);  // keep the order of anything already printed through stdio
    if (const int err = write_all(STDOUT_FILENO, bytes))
      io_error("write_file", path, "cannot write", err);
    return;
  }
  if (path.empty())
    throw Error(ErrorCode::InvalidArgument, "write_file", "argument 'path'", "is empty");
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string tmp = (slash == std::string::npos ? std::string() : dir) + "." + base + ".tmpXXXXXX";

  const int fd = ::mkstemp(tmp.data());
  if (fd < 0)
    io_error("write_file", path, "cannot create a temporary file in '" + dir + "'", errno);
  // mkstemp makes the file 0600; give it the mode a plain open() would (0666 & ~umask), or
  // the mode of the file it replaces.
  struct stat st {};
  mode_t mode;
  if (::stat(path.c_str(), &st) == 0) {
    mode = st.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  int err = ::fchmod(fd, mode) != 0 ? errno : 0;
  const char* what = "cannot set the mode of the temporary file";
  if (!err) {
    err = write_all(fd, bytes);
    what = "cannot write";
  }
  if (!err && ::fsync(fd) != 0) {
    err = errno;
    what = "cannot flush";
  }
  if (::close(fd) != 0 && !err) {
    err = errno;
    what = "cannot close";
  }
  if (!err && ::rename(tmp.c_str(), path.c_str()) != 0) {
    err = errno;
    what = "cannot rename the temporary file over it";
  }
  if (err) {
    ::unlink(tmp.c_str());
    io_error("write_file", path, what, err);
  }
}

}  // namespace vc::io
