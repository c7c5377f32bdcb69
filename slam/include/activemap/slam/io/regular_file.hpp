#pragma once
// The one check every file reader makes before it opens a user's file: the path must be a
// regular file (not a FIFO, a device, a socket or a folder: /dev/zero or a named pipe would
// otherwise fill memory or block forever) no larger than the reader's limit. Errors are one
// line naming the file, what was expected and what was found.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace activemap::slam::io {

// Thrown by read_regular_file: "<file>: <what is wrong>".
class FileInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a file is, in words, for messages: "a regular file", "a folder", "a FIFO (named
// pipe)", "a character device", "a block device", "a socket", "nothing (no such file)".
std::string file_kind(const std::filesystem::path& file);

// nullopt when `file` (symbolic links followed) is a regular file of at most max_bytes;
// otherwise "<file>: not a regular file: expected a file, found a FIFO (named pipe)" or
// "<file>: 3000000000 bytes, more than the limit of 268435456 bytes for <what>".
std::optional<std::string> regular_file_problem(const std::filesystem::path& file, uint64_t max_bytes,
                                                const std::string& what = "this file");

// The whole file as bytes after the check above; throws FileInputError. The size is
// checked again on the open descriptor (a file swapped between the check and the open).
std::string read_regular_file(const std::filesystem::path& file, uint64_t max_bytes,
                              const std::string& what = "this file");

}  // namespace activemap::slam::io
