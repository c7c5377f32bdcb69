#include "activemap/slam/io/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace activemap::slam::io {

namespace {

std::string kind_of_mode(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::optional<std::string> stat_problem(const std::filesystem::path& file, const struct stat& st, uint64_t max_bytes,
                                        const std::string& what) {
  if (!S_ISREG(st.st_mode)) return file.string() + ": not a regular file: expected a file, found " + kind_of_mode(st.st_mode);
  const auto size = static_cast<uint64_t>(st.st_size);
  if (size > max_bytes)
    return file.string() + ": " + std::to_string(size) + " bytes, more than the limit of " +
           std::to_string(max_bytes) + " bytes for " + what;
  return std::nullopt;
}

}  // namespace

std::string file_kind(const std::filesystem::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return errno == ENOENT ? "nothing (no such file)" : std::strerror(errno);
  return kind_of_mode(st.st_mode);
}

std::optional<std::string> regular_file_problem(const std::filesystem::path& file, uint64_t max_bytes,
                                                const std::string& what) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    if (errno == ENOENT) return file.string() + ": no such file";
    return file.string() + ": cannot read: " + std::strerror(errno);
  }
  return stat_problem(file, st, max_bytes, what);
}

std::string read_regular_file(const std::filesystem::path& file, uint64_t max_bytes, const std::string& what) {
  if (auto problem = regular_file_problem(file, max_bytes, what)) throw FileInputError(*problem);
  // O_NONBLOCK: a FIFO swapped in after the check must not block the open.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw FileInputError(file.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string err = std::strerror(errno);
    ::close(fd);
    throw FileInputError(file.string() + ": cannot read: " + err);
  }
  if (auto problem = stat_problem(file, st, max_bytes, what)) {
    ::close(fd);
    throw FileInputError(*problem);
  }
  std::string bytes(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string err = std::strerror(errno);
      ::close(fd);
      throw FileInputError(file.string() + ": read error: " + err);
    }
    if (n == 0) break;  // the file shrank meanwhile: keep what is there
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  bytes.resize(got);
  return bytes;
}

}  // namespace activemap::slam::io
