// slam::io::read_regular_file: the one check every reader makes: FIFOs, devices and
// folders are refused with a message naming the file and what it is, before any read;
// files over the reader's size limit likewise.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "activemap/slam/io/regular_file.hpp"
#include "common/temp_dir.hpp"

namespace activemap::slam::io {
namespace {

std::string read_error(const std::filesystem::path& file, uint64_t max_bytes) {
  try {
    read_regular_file(file, max_bytes, "a test file");
  } catch (const FileInputError& e) {
    return e.what();
  }
  return "";
}

TEST(RegularFile, ReadsARegularFile) {
  testing::TempDir dir;
  const auto f = dir.write("a.txt", "hello\n");
  EXPECT_EQ(read_regular_file(f, 100), "hello\n");
  EXPECT_FALSE(regular_file_problem(f, 100));
  EXPECT_EQ(file_kind(f), "a regular file");
}

TEST(RegularFile, RefusesAFifoWithoutBlocking) {
  testing::TempDir dir;
  const auto fifo = dir.path() / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string e = read_error(fifo, 1000);
  EXPECT_NE(e.find(fifo.string()), std::string::npos) << e;
  EXPECT_NE(e.find("FIFO"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a file"), std::string::npos) << e;
}

TEST(RegularFile, RefusesDevicesAndFolders) {
  const std::string zero = read_error("/dev/zero", 1000);
  EXPECT_NE(zero.find("/dev/zero: not a regular file"), std::string::npos) << zero;
  EXPECT_NE(zero.find("character device"), std::string::npos) << zero;
  testing::TempDir dir;
  const std::string folder = read_error(dir.path(), 1000);
  EXPECT_NE(folder.find("found a folder"), std::string::npos) << folder;
  const std::string missing = read_error(dir.path() / "none.yaml", 1000);
  EXPECT_NE(missing.find("none.yaml: no such file"), std::string::npos) << missing;
}

TEST(RegularFile, RefusesAFileOverTheLimitBeforeReadingIt) {
  testing::TempDir dir;
  const auto f = dir.write("big.txt", std::string(2000, 'x'));
  const std::string e = read_error(f, 1000);
  EXPECT_NE(e.find("2000 bytes, more than the limit of 1000 bytes for a test file"), std::string::npos) << e;
  EXPECT_EQ(read_regular_file(f, 2000).size(), 2000u);
}

}  // namespace
}  // namespace activemap::slam::io
