// Whole-file reads and atomic (temporary file + rename) writes, on POSIX calls so that every
// failure has an errno to name.
#include "facet/core/file_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "facet/core/error.hpp"

namespace facet {
namespace {

[[noreturn]] void throw_io(const std::string& path, std::string_view action, int err) {
  throw Error(ErrorKind::kIo, str_cat(path, ": cannot ", action, ": ", std::strerror(err)));
}

// Closes a descriptor on scope exit.
struct FileDescriptor {
  int fd = -1;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::vector<std::uint8_t> read_file(const std::string& path, std::size_t max_bytes) {
  FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw_io(path, "open", errno);
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) throw_io(path, "stat", errno);
  if (S_ISDIR(info.st_mode)) throw_io(path, "read", EISDIR);

  std::vector<std::uint8_t> bytes;
  if (S_ISREG(info.st_mode)) {
    if (static_cast<std::uint64_t>(info.st_size) > max_bytes) {
      throw Error(ErrorKind::kInput, str_cat(path, ": file is ", info.st_size,
                                             " bytes, more than the limit of ", max_bytes));
    }
    bytes.reserve(static_cast<std::size_t>(info.st_size));
  }
  std::uint8_t buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_io(path, "read", errno);
    }
    if (n == 0) break;
    if (bytes.size() + static_cast<std::size_t>(n) > max_bytes) {
      throw Error(ErrorKind::kInput,
                  str_cat(path, ": file is more than the limit of ", max_bytes, " bytes"));
    }
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  return bytes;
}

void write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes) {
  // The temporary lives in the target's directory so that rename() cannot cross file systems.
  std::string temp = path + ".tmp-XXXXXX";
  FileDescriptor file{::mkstemp(temp.data())};
  if (file.fd < 0) throw_io(path, "create", errno);

  auto fail = [&](std::string_view action, int err) {
    ::unlink(temp.c_str());
    throw_io(path, action, err);
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(file.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  // mkstemp creates the file 0600; give it the permissions an ordinary new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(file.fd, 0666 & ~mask) != 0) fail("set permissions on", errno);
  const int fd = file.fd;
  file.fd = -1;
  if (::close(fd) != 0) fail("write", errno);
  if (::rename(temp.c_str(), path.c_str()) != 0) fail("write", errno);
}

}  // namespace facet
