// The option checks of the command line (app/cli_checks.hpp): integers, seeds, finite
// numbers in a range, paths by kind; messages say what was expected and what was found.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "cli_checks.hpp"
#include "common/temp_dir.hpp"

namespace activemap::app {
namespace {

TEST(CliChecks, IntegersInARange) {
  EXPECT_EQ(check_int("1", 1, 100000), "");
  EXPECT_EQ(check_int("100000", 1, 100000), "");
  EXPECT_EQ(check_int("-3", -5, 5), "");
  EXPECT_EQ(check_int("0", 1, 100000), "expected an integer in [1, 100000], found '0'");
  for (const char* bad : {"", "x", "1e9", "1.5", " 3", "3 ", "99999999999999999999", "-", "0x10"})
    EXPECT_NE(check_int(bad, 0, 100000), "") << bad;
}

TEST(CliChecks, SeedsAreUnsignedWithoutSign) {
  EXPECT_EQ(check_unsigned("0"), "");
  EXPECT_EQ(check_unsigned("18446744073709551615"), "");
  EXPECT_NE(check_unsigned("18446744073709551616"), "");
  EXPECT_NE(check_unsigned("-1").find("negative '-1'"), std::string::npos);
  for (const char* bad : {"", "+1", "1.0", "1e3", "seed"})
    EXPECT_NE(check_unsigned(bad), "") << bad;
}

TEST(CliChecks, FiniteNumbersInARange) {
  EXPECT_EQ(check_real("0.035", 0.0, 10.0, true, "m"), "");
  EXPECT_EQ(check_real("10", 0.0, 10.0, true, "m"), "");
  EXPECT_EQ(check_real("0", 0.0, 10.0, false, "m"), "");
  EXPECT_EQ(check_real("nan", 0.0, 10.0, true, "m"),
            "expected a finite number in (0, 10] m, found 'nan'");
  for (const char* bad : {"0", "-0.1", "inf", "-inf", "NaN", "1e999", "10.001", "", "1m", " 1"})
    EXPECT_NE(check_real(bad, 0.0, 10.0, true, "m"), "") << bad;
}

TEST(CliChecks, PathsByKind) {
  testing::TempDir dir;
  const auto file = dir.write("a.yaml", "x: 1\n");
  const auto fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(check_regular_file(file.string()), "");
  EXPECT_NE(check_regular_file(dir.path().string()).find(": a folder"), std::string::npos);
  EXPECT_NE(check_regular_file(fifo.string()).find("fifo: a FIFO"), std::string::npos);
  EXPECT_NE(check_regular_file("/dev/null").find("/dev/null: a device"), std::string::npos);
  EXPECT_EQ(
      check_regular_file((dir.path() / "none").string()),
      "expected an existing file, found " + (dir.path() / "none").string() + ": no such file");
  EXPECT_NE(check_folder((dir.path() / "none").string()).find("none: no such folder"),
            std::string::npos);
  EXPECT_EQ(check_folder(dir.path().string()), "");
  EXPECT_NE(check_folder(file.string()).find(": a file"), std::string::npos);
  EXPECT_EQ(check_file_or_folder(file.string()), "");
  EXPECT_EQ(check_file_or_folder(dir.path().string()), "");
  EXPECT_NE(check_file_or_folder(fifo.string()), "");
}

TEST(CliChecks, UnknownCommandListsTheKnownOnes) {
  EXPECT_EQ(unknown_command_message("rendr", {"render", "map"}),
            "unknown command 'rendr' (known: render, map)");
  EXPECT_EQ(unknown_command_message("", {"render"}), "give a command (known: render)");
}

}  // namespace
}  // namespace activemap::app
