// Whole output sets (app/output_folder.hpp): a run's outputs are staged beside --out and
// moved into place only when it finished; the old set is swapped away whole; a folder
// holding other files or the run's inputs is merged into; stale stages of dead processes
// are removed; SIGTERM removes the stage and ends the process by the signal.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <set>

#include "common/temp_dir.hpp"
#include "output_folder.hpp"

namespace activemap::app {
namespace {
namespace fs = std::filesystem;

std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> n;
  for (const auto& e : fs::directory_iterator(dir)) n.insert(e.path().filename().string());
  return n;
}
void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}
std::string read(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}
std::string run_json(const std::string& command) { return "{\"command\": \"" + command + "\"}\n"; }

TEST(OutputFolder, ANewFolderAppearsOnlyAtTheCommit) {
  testing::TempDir dir;
  const fs::path out = dir.path() / "run";
  auto s = begin_output(out, OutputKind::folder, "render", {});
  ASSERT_TRUE(s) << s.why();
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(s->stage_dir.parent_path(), dir.path());
  EXPECT_EQ(s->staged_out, s->stage_dir);
  write(s->staged_out / "view_00" / "rgb.png", "png");
  write(s->staged_out / "run.json", run_json("render"));
  EXPECT_EQ(shown_path(s->staged_out / "view_00"), out / "view_00");
  ASSERT_TRUE(commit_output(*s).ok());
  EXPECT_EQ(names(out), (std::set<std::string>{"run.json", "view_00"}));
  EXPECT_EQ(names(dir.path()), (std::set<std::string>{"run"}));  // no stage left
}

TEST(OutputFolder, ARerunReplacesThePreviousSetWholeStaleFilesIncluded) {
  testing::TempDir dir;
  const fs::path out = dir.path() / "run";
  write(out / "run.json", run_json("track"));
  write(out / "trajectory.png", "old");  // the previous run had ground truth, this one has none
  write(out / "trajectory.tum", "old");
  auto s = begin_output(out, OutputKind::folder, "track", {});
  ASSERT_TRUE(s) << s.why();
  EXPECT_TRUE(s->swap);
  write(s->staged_out / "trajectory.tum", "new");
  write(s->staged_out / "run.json", run_json("track"));
  EXPECT_EQ(read(out / "trajectory.tum"), "old");  // untouched until the commit
  ASSERT_TRUE(commit_output(*s).ok());
  EXPECT_EQ(names(out), (std::set<std::string>{"run.json", "trajectory.tum"}));
  EXPECT_EQ(read(out / "trajectory.tum"), "new");
  EXPECT_EQ(names(dir.path()), (std::set<std::string>{"run"}));
}

TEST(OutputFolder, AFolderOfOtherFilesOrOfTheInputsIsMergedInto) {
  testing::TempDir dir;
  const fs::path out = dir.path() / "runs";
  write(out / "notes.txt", "mine");
  write(out / "explore" / "map.json", "{}");
  write(out / "run.json", run_json("grasp"));
  {  // another command's folder: merged
    auto s = begin_output(out, OutputKind::folder, "render", {});
    ASSERT_TRUE(s) << s.why();
    EXPECT_FALSE(s->swap);
    write(s->staged_out / "rgb.png", "png");
    write(s->staged_out / "run.json", run_json("render"));
    ASSERT_TRUE(commit_output(*s).ok());
    EXPECT_EQ(names(out), (std::set<std::string>{"explore", "notes.txt", "rgb.png", "run.json"}));
    EXPECT_EQ(read(out / "run.json"), run_json("render"));
  }
  {  // its own run folder, but an input lies in it: merged, the input kept
    auto s = begin_output(out, OutputKind::folder, "render", {out / "explore" / "map.json"});
    ASSERT_TRUE(s) << s.why();
    EXPECT_FALSE(s->swap);
    write(s->staged_out / "gt.json", "{}");
    ASSERT_TRUE(commit_output(*s).ok());
    EXPECT_TRUE(fs::exists(out / "explore" / "map.json"));
    EXPECT_TRUE(fs::exists(out / "gt.json"));
  }
  {  // the folder itself is an input (bench-merge --out DIR DIR): merged
    auto s = begin_output(out, OutputKind::folder, "render", {out});
    ASSERT_TRUE(s) << s.why();
    EXPECT_FALSE(s->swap);
    abandon_output(*s);
  }
}

TEST(OutputFolder, AnAbandonedRunLeavesTheOldSetAndNoStage) {
  testing::TempDir dir;
  const fs::path out = dir.path() / "run";
  write(out / "run.json", run_json("map"));
  auto s = begin_output(out, OutputKind::folder, "map", {});
  ASSERT_TRUE(s) << s.why();
  write(s->staged_out / "map.json", "half");
  abandon_output(*s);
  EXPECT_EQ(names(dir.path()), (std::set<std::string>{"run"}));
  EXPECT_EQ(names(out), (std::set<std::string>{"run.json"}));
}

TEST(OutputFolder, RunWithOutputCommitsFinishedRunsOnly) {
  testing::TempDir dir;
  fs::path out = dir.path() / "run";
  EXPECT_EQ(run_with_output("place", &out, OutputKind::folder,
                            [&] {
                              write(out / "place.json", "{}");
                              return 2;  // bad input found late
                            }),
            2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_with_output("place", &out, OutputKind::folder,
                            [&] {
                              write(out / "place.json", "{}");
                              write(out / "run.json", run_json("place"));
                              return 1;  // the task failed, its report written
                            }),
            1);
  EXPECT_EQ(out, dir.path() / "run");  // restored
  EXPECT_TRUE(fs::exists(out / "place.json"));
  EXPECT_THROW(run_with_output("place", &out, OutputKind::folder,
                               [&]() -> int {
                                 write(out / "place.json", "{\"half\": 1}");
                                 throw std::runtime_error("boom");
                               }),
               std::runtime_error);
  EXPECT_EQ(read(out / "place.json"), "{}");
  EXPECT_EQ(names(dir.path()), (std::set<std::string>{"run"}));
}

TEST(OutputFolder, BadOutputPathsAreBadInput) {
  testing::TempDir dir;
  const auto file = dir.write("file", "x");
  for (const fs::path& p :
       {file, fs::path("/dev/null"), file / "sub", fs::path(""), fs::path("/")}) {
    auto s = begin_output(p, OutputKind::folder, "render", {});
    ASSERT_FALSE(s) << p;
    EXPECT_EQ(s.status().kind(), ErrorKind::kBadInput) << p;
    EXPECT_NE(s.why().find("--out"), std::string::npos) << s.why();
  }
  EXPECT_EQ(names(dir.path()), (std::set<std::string>{"file"}));
}

TEST(OutputFolder, AFileOutputInAnExistingFolderStagesInsideItAndMovesTheFiles) {
  testing::TempDir dir;
  write(dir.path() / "run.json", run_json("explore"));
  write(dir.path() / "map.json", "{}");
  {  // an existing folder as --out: FOLDER/ar.mp4
    auto s = begin_output(dir.path(), OutputKind::file, "ar", {});
    ASSERT_TRUE(s) << s.why();
    EXPECT_EQ(s->final_path.filename(), "ar.mp4");
    EXPECT_EQ(s->stage_dir.parent_path(), fs::weakly_canonical(dir.path()));
    write(s->staged_out, "video");
    write(s->stage_dir / "ar_sheet.png", "png");
    ASSERT_TRUE(commit_output(*s).ok());
  }
  EXPECT_EQ(names(dir.path()),
            (std::set<std::string>{"ar.mp4", "ar_sheet.png", "map.json", "run.json"}));
  EXPECT_EQ(read(dir.path() / "run.json"), run_json("explore"));
  {  // a file in a folder yet to be made: the folder appears at the commit
    auto s = begin_output(dir.path() / "new" / "tank.mp4", OutputKind::file, "ar", {});
    ASSERT_TRUE(s) << s.why();
    EXPECT_FALSE(fs::exists(dir.path() / "new"));
    write(s->staged_out, "video");
    ASSERT_TRUE(commit_output(*s).ok());
    EXPECT_EQ(names(dir.path() / "new"), (std::set<std::string>{"tank.mp4"}));
  }
}

TEST(OutputFolder, StaleStagesOfDeadProcessesAreRemoved) {
  testing::TempDir dir;
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  int status = 0;
  waitpid(dead, &status, 0);
  const fs::path out = dir.path() / "run";
  write(dir.path() / ("run.partial-" + std::to_string(dead)) / "map.json", "half");
  write(dir.path() / ("run.partial-" + std::to_string(getppid())) / "x", "a live process's");
  write(dir.path() / "run.partial-notapid" / "x", "not a stage");
  auto s = begin_output(out, OutputKind::folder, "map", {});
  ASSERT_TRUE(s) << s.why();
  abandon_output(*s);
  EXPECT_EQ(names(dir.path()), (std::set<std::string>{"run.partial-" + std::to_string(getppid()),
                                                      "run.partial-notapid"}));
}

TEST(OutputFolder, SigtermRemovesTheStageAndEndsTheProcessByTheSignal) {
  testing::TempDir dir;
  const fs::path out = dir.path() / "run";
  write(out / "run.json", run_json("render"));
  const pid_t child = fork();
  if (child == 0) {
    auto s = begin_output(out, OutputKind::folder, "render", {});
    if (!s) _exit(3);
    for (int i = 0; i < 50; ++i)
      write(s->staged_out / ("view_" + std::to_string(i % 5)) / std::to_string(i), "x");
    raise(SIGTERM);
    _exit(4);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_EQ(names(dir.path()), (std::set<std::string>{"run"}));
  EXPECT_EQ(names(out), (std::set<std::string>{"run.json"}));
}

}  // namespace
}  // namespace activemap::app
