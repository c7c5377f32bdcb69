// activemap bench --shard K/N and bench-merge as a user runs them: shards 1/2 and 2/2 of a
// small bench (scene1, init and random, 2 seeds, 1 NBV step) run at once through GNU
// parallel, merged, and compared with the same bench on one machine, run for run; the bad
// --shard values and the merges that must be refused (exit 2, naming what is wrong).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace {
namespace fs = std::filesystem;
using activemap::testing::CommandResult;
CommandResult run(const std::string& args) { return activemap::testing::run_activemap(args); }

const std::string kBench =
    "bench --scenes assets/scenes/paper/scene1.yaml --strategies init,random --seeds 2 --steps 1";

bool have_gnu_parallel() { return std::system("parallel --version 2>/dev/null | grep -q 'GNU parallel'") == 0; }

CommandResult shell(const std::string& cmd) {
  CommandResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int s = pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream f(p);
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// table.csv without its two timing columns (wall_s, cpu_s: a run's times differ from one
// run to the next); every other cell as written.
std::vector<std::vector<std::string>> csv_without_timings(const fs::path& p) {
  auto rows = read_csv(p);
  if (rows.empty()) return rows;
  const auto& head = rows.front();
  std::vector<size_t> drop;
  for (size_t i = 0; i < head.size(); ++i)
    if (head[i] == "wall_s" || head[i] == "cpu_s") drop.push_back(i);
  EXPECT_EQ(drop.size(), 2u) << "table.csv's header names wall_s and cpu_s";
  for (auto& r : rows)
    for (auto it = drop.rbegin(); it != drop.rend(); ++it)
      if (*it < r.size()) r.erase(r.begin() + static_cast<long>(*it));
  return rows;
}

// table.md's table rows with the wall (s) cell (the 9th) blanked.
std::vector<std::string> md_rows_without_wall(const fs::path& p) {
  std::vector<std::string> out;
  std::ifstream f(p);
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '|')) cells.push_back(c);
    if (cells.size() > 9) cells[9] = "";
    std::string joined;
    for (const auto& x : cells) joined += x + "|";
    out.push_back(joined);
  }
  return out;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}
void write_json(const fs::path& p, const nlohmann::json& j) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << j.dump(2);
}

// The shards through parallel and the one-machine bench, once for the whole suite.
class BenchShards : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!have_gnu_parallel()) return;
    dir_ = new activemap::testing::TempDir();
    const auto t0 = std::chrono::steady_clock::now();
    shards_ = shell("parallel --will-cite --halt now,fail=1 " + std::string(ACTIVEMAP_BINARY) + " -q " + kBench +
                    " --jobs 1 --shard {}/2 --out " + (root() / "shard{}").string() + " ::: 1 2");
    const auto t1 = std::chrono::steady_clock::now();
    merge_ = run("bench-merge --out " + (root() / "merged").string() + " " + (root() / "shard1").string() + " " +
                 (root() / "shard2").string());
    const auto t2 = std::chrono::steady_clock::now();
    single_ = run("-q " + kBench + " --jobs 2 --out " + (root() / "single").string());
    const auto t3 = std::chrono::steady_clock::now();
    auto s = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    std::printf("shards through parallel %.1f s, merge %.2f s, one machine %.1f s\n", s(t0, t1), s(t1, t2),
                s(t2, t3));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    if (!have_gnu_parallel())
      GTEST_SKIP() << "GNU parallel is not installed (scripts/install-deps.sh installs it: apt-get install parallel)";
  }
  static fs::path root() { return dir_->path(); }
  static fs::path manifest(int k) { return root() / ("shard" + std::to_string(k)) / ("shard-" + std::to_string(k) + "-of-2.json"); }

  static void merged_table_equals_the_one_machine_table();
  static void each_shard_ran_its_share_with_a_manifest();
  static void shards_in_one_shared_folder_merge_the_same();
  static void bad_merges_exit_with_status_two();

  static activemap::testing::TempDir* dir_;
  static CommandResult shards_, merge_, single_;
};
activemap::testing::TempDir* BenchShards::dir_ = nullptr;
CommandResult BenchShards::shards_, BenchShards::merge_, BenchShards::single_;

void BenchShards::merged_table_equals_the_one_machine_table() {
  ASSERT_EQ(shards_.status, 0) << shards_.output;
  ASSERT_EQ(merge_.status, 0) << merge_.output;
  ASSERT_EQ(single_.status, 0) << single_.output;
  const auto merged = csv_without_timings(root() / "merged" / "table.csv");
  const auto single = csv_without_timings(root() / "single" / "table.csv");
  ASSERT_EQ(single.size(), 5u) << "a header and 4 runs";
  EXPECT_EQ(single[1][0] + "," + single[1][1] + "," + single[1][2], "scene1,init,1");
  EXPECT_EQ(single[4][0] + "," + single[4][1] + "," + single[4][2], "scene1,random,2");
  for (size_t i = 1; i < single.size(); ++i) EXPECT_EQ(single[i][single[i].size() - 1], "ok") << i;
  EXPECT_EQ(merged, single);
  EXPECT_EQ(md_rows_without_wall(root() / "merged" / "table.md"), md_rows_without_wall(root() / "single" / "table.md"));
  EXPECT_TRUE(fs::exists(root() / "merged" / "iou_scene1.png"));
  EXPECT_EQ(read_json(root() / "merged" / "run.json")["command"], "bench-merge");
  EXPECT_EQ(read_json(root() / "merged" / "run.json")["config"]["seeds"], 2);
}

void BenchShards::each_shard_ran_its_share_with_a_manifest() {
  ASSERT_EQ(shards_.status, 0) << shards_.output;
  // Run i of the run list (scene x strategy x seed) is shard (i mod 2) + 1's.
  const auto m1 = read_json(manifest(1)), m2 = read_json(manifest(2));
  ASSERT_EQ(m1["runs"].size(), 2u);
  ASSERT_EQ(m2["runs"].size(), 2u);
  EXPECT_EQ(m1["runs"][0]["name"], "scene1_init_s1");
  EXPECT_EQ(m1["runs"][1]["name"], "scene1_random_s1");
  EXPECT_EQ(m2["runs"][0]["name"], "scene1_init_s2");
  EXPECT_EQ(m2["runs"][1]["name"], "scene1_random_s2");
  for (const auto* m : {&m1, &m2}) {
    EXPECT_EQ((*m)["total_runs"], 4);
    EXPECT_EQ((*m)["finished"], 2);
    for (const auto& r : (*m)["runs"]) EXPECT_TRUE(r["finished"].get<bool>()) << r;
  }
  for (const char* f : {"log.txt", "run.json", "map.json", "metrics.json"}) {
    EXPECT_TRUE(fs::exists(root() / "shard1" / "runs" / "scene1_init_s1" / f)) << f;
    EXPECT_TRUE(fs::exists(root() / "shard2" / "runs" / "scene1_random_s2" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(root() / "shard1" / "runs" / "scene1_init_s2")) << "shard 2's run";
  EXPECT_FALSE(fs::exists(root() / "shard1" / "table.csv")) << "a shard writes no table";
}

void BenchShards::shards_in_one_shared_folder_merge_the_same() {
  ASSERT_EQ(shards_.status, 0) << shards_.output;
  // A cluster's shards write into one folder: runs/ side by side, one manifest each.
  const auto shared = root() / "shared";
  for (const char* s : {"shard1", "shard2"})
    fs::copy(root() / s, shared, fs::copy_options::recursive | fs::copy_options::skip_existing);
  const CommandResult r = run("bench-merge --out " + shared.string() + " " + shared.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(csv_without_timings(shared / "table.csv"), csv_without_timings(root() / "single" / "table.csv"));
}

void BenchShards::bad_merges_exit_with_status_two() {
  ASSERT_EQ(shards_.status, 0) << shards_.output;
  const std::string s1 = (root() / "shard1").string(), s2 = (root() / "shard2").string();
  const std::string out = " --out " + (root() / "bad_merge").string() + " ";
  auto expect_refused = [&](const std::string& shards, const std::string& says) {
    const CommandResult r = run("bench-merge" + out + shards);
    EXPECT_EQ(r.status, 2) << shards << ": " << r.output;
    EXPECT_NE(r.output.find("activemap bench-merge: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << shards << ": " << r.output;
  };
  // A missing shard.
  expect_refused(s1, "2 of 4 runs are in no shard given (first: scene1_init_s2); missing shards: 2/2");
  // The same shard twice.
  expect_refused(s1 + " " + s1 + " " + s2, "shard 1/2 is given twice");
  // Not a shard folder, no folder.
  expect_refused((root() / "single").string(), "no shard manifest");
  expect_refused((root() / "no_such").string(), "no such folder");

  const auto m2 = read_json(manifest(2));
  // Another config: shard 2 with 2 NBV steps.
  auto steps = m2;
  steps["config"]["exploration"]["steps"] = 2;
  write_json(root() / "steps" / "shard-2-of-2.json", steps);
  expect_refused(s1 + " " + (root() / "steps").string(), "different configs (exploration.steps: 1 vs 2)");
  auto seeds = m2;
  seeds["config"]["seeds"] = 3;
  write_json(root() / "seeds" / "shard-2-of-2.json", seeds);
  expect_refused(s1 + " " + (root() / "seeds").string(), "different configs (seeds: 2 vs 3)");
  // Workers at once may differ between machines.
  auto jobs = m2;
  jobs["config"]["jobs"] = 7;
  write_json(root() / "jobs" / "shard-2-of-2.json", jobs);
  fs::copy(root() / "shard2" / "runs", root() / "jobs" / "runs", fs::copy_options::recursive);
  const CommandResult ok = run("bench-merge" + out + s1 + " " + (root() / "jobs").string());
  EXPECT_EQ(ok.status, 0) << ok.output;
  // Another split: a shard of 3.
  auto split = m2;
  split["shard"] = "2/3";
  write_json(root() / "split" / "shard-2-of-3.json", split);
  expect_refused(s1 + " " + (root() / "split").string(), "shards of different splits");
  // Overlapping runs: shard 2's manifest claims shard 1's first run.
  auto overlap = m2;
  overlap["runs"][0] = read_json(manifest(1))["runs"][0];
  write_json(root() / "overlap" / "shard-2-of-2.json", overlap);
  expect_refused(s1 + " " + (root() / "overlap").string(), "run scene1_init_s1 is in two shards");
  expect_refused((root() / "overlap").string(), "run scene1_init_s1 belongs to shard 1/2");
  // A shard stopped before its runs all finished.
  auto stopped = m2;
  stopped["runs"][1]["finished"] = false;
  write_json(root() / "stopped" / "shard-2-of-2.json", stopped);
  fs::copy(root() / "shard2" / "runs", root() / "stopped" / "runs", fs::copy_options::recursive);
  expect_refused(s1 + " " + (root() / "stopped").string(), "run scene1_random_s2 did not finish");
  // A manifest without its runs/ folder.
  write_json(root() / "bare" / "shard-2-of-2.json", m2);
  expect_refused(s1 + " " + (root() / "bare").string(), "has no ");
  // Not JSON.
  fs::create_directories(root() / "junk");
  std::ofstream(root() / "junk" / "shard-2-of-2.json") << "{ not json";
  expect_refused(s1 + " " + (root() / "junk").string(), "unreadable shard manifest");
}

// One bench in shards for all the checks (its runs take most of the test's time).
TEST_F(BenchShards, TwoShardsThroughParallelMergeToTheOneMachineTable) {
  {
    SCOPED_TRACE("merged_table_equals_the_one_machine_table");
    merged_table_equals_the_one_machine_table();
  }
  {
    SCOPED_TRACE("each_shard_ran_its_share_with_a_manifest");
    each_shard_ran_its_share_with_a_manifest();
  }
  {
    SCOPED_TRACE("shards_in_one_shared_folder_merge_the_same");
    shards_in_one_shared_folder_merge_the_same();
  }
  {
    SCOPED_TRACE("bad_merges_exit_with_status_two");
    bad_merges_exit_with_status_two();
  }
}

// Checked before anything runs or is written.
TEST(BenchShard, BadShardValuesExitWithStatusTwo) {
  activemap::testing::TempDir dir;
  for (const char* bad : {"0/2", "3/2", "1/0", "x", "1/2/3", "-1/2", "1/", "/2"}) {
    const auto out = dir.path() / "bad_shard";
    const CommandResult r = run(kBench + " --shard='" + bad + "' --out " + out.string());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("activemap bench: --shard '" + std::string(bad) + "'"), std::string::npos)
        << bad << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << bad << ": nothing written";
  }
  // An empty --shard is bad input too, not the whole bench.
  const CommandResult empty = run(kBench + " --shard '' --out " + (dir.path() / "empty").string());
  EXPECT_EQ(empty.status, 2) << empty.output;
  EXPECT_NE(empty.output.find("activemap bench: --shard '': give K/N"), std::string::npos) << empty.output;
  EXPECT_FALSE(fs::exists(dir.path() / "empty"));
}

}  // namespace
