#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "activemap/slam/io/atomic_file.hpp"
#include "common/temp_dir.hpp"

using activemap::slam::io::write_file_atomic;

namespace {
std::string read(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporaryFiles) {
  activemap::testing::TempDir dir;
  const auto p = dir.path() / "map.json";
  write_file_atomic(p, std::string_view("first"));
  EXPECT_EQ(read(p), "first");
  write_file_atomic(p, std::string_view("second, longer"));
  EXPECT_EQ(read(p), "second, longer");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(AtomicFile, MissingFolderIsAClearError) {
  activemap::testing::TempDir dir;
  const auto p = dir.path() / "no" / "such" / "folder" / "x.txt";
  try {
    write_file_atomic(p, std::string_view("x"));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}
