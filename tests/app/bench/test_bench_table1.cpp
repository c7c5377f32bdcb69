// The bench's Table-1 section (issue 17) from a small real bench (scene 1, init and object,
// 2 seeds, 1 NBV step): table.csv's degraded and objects columns, table1.md (also in
// table.md) with the set's name, a row per strategy, the paired statistics recomputed here
// from the runs' run.json, the degraded fraction, and the history plots.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace {
namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}
std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST(BenchTable1, TheTableOneSectionHasTheStrategiesThePairedStatisticsAndTheDegradedFraction) {
  activemap::testing::TempDir dir;
  const auto out = dir.path() / "bench";
  const auto r = activemap::testing::run_activemap(
      "-q bench --scenes assets/scenes/paper/scene1.yaml --strategies init,object --seeds 2 --steps 1 --jobs 2 "
      "--out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;

  // table.csv: degraded and objects per run, as its run.json has them.
  std::ifstream csv(out / "table.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find(",missed,degraded,objects,status,"), std::string::npos) << header;
  int csv_rows = 0;
  while (std::getline(csv, line)) {
    ++csv_rows;
    EXPECT_NE(line.find(",4,ok,"), std::string::npos) << "scene 1 has four true objects: " << line;
  }
  EXPECT_EQ(csv_rows, 4);

  // What the section must say, worked out from the runs' own results.
  double iou[2][2], cde[2][2];  // [strategy: init, object][seed - 1]
  int degraded = 0, objects = 0;
  const char* names[] = {"init", "object"};
  for (int s = 0; s < 2; ++s)
    for (int seed = 1; seed <= 2; ++seed) {
      const auto res = read_json(out / "runs" / ("scene1_" + std::string(names[s]) + "_s" + std::to_string(seed)) /
                                 "run.json")["results"];
      iou[s][seed - 1] = res["iou3d"].get<double>();
      cde[s][seed - 1] = res["cde_cm"].get<double>();
      degraded += static_cast<int>(res["degraded"].get<double>());
      objects += static_cast<int>(res["objects"].get<double>());
    }
  EXPECT_EQ(objects, 16);
  const double d1 = 100 * (iou[1][0] - iou[0][0]), d2 = 100 * (iou[1][1] - iou[0][1]);
  const double mean = 0.5 * (d1 + d2), se = std::abs(d1 - d2) / 2.0;  // sd of two = |d1 - d2| / sqrt(2)
  const int better = (d1 > 0) + (d2 > 0);
  const double c1 = cde[1][0] - cde[0][0], c2 = cde[1][1] - cde[0][1];
  const int cde_better = (c1 < 0) + (c2 < 0);

  const std::string t1 = read_text(out / "table1.md");
  EXPECT_NE(read_text(out / "table.md").find(t1), std::string::npos) << "table.md holds the section";
  EXPECT_NE(t1.find("## Table 1: paper"), std::string::npos) << t1;
  char buf[256];
  std::snprintf(buf, sizeof buf, "| init | %.3f |", 0.5 * (iou[0][0] + iou[0][1]));
  EXPECT_NE(t1.find(buf), std::string::npos) << buf << "\n" << t1;
  std::snprintf(buf, sizeof buf, "| object | %.3f |", 0.5 * (iou[1][0] + iou[1][1]));
  EXPECT_NE(t1.find(buf), std::string::npos) << buf << "\n" << t1;
  std::snprintf(buf, sizeof buf, "| object - init | 2 | %+.2f | %.2f |", mean, se);
  const size_t at = t1.find(buf);
  ASSERT_NE(at, std::string::npos) << buf << "\n" << t1;
  const std::string pair_row = t1.substr(at, t1.find('\n', at) - at);
  std::snprintf(buf, sizeof buf, "| %d of 2 | %+.3f |", better, 0.5 * (c1 + c2));
  EXPECT_NE(pair_row.find(buf), std::string::npos) << buf << "\n" << pair_row;
  std::snprintf(buf, sizeof buf, "| %d of 2 |\n", cde_better);
  EXPECT_NE((pair_row + "\n").find(buf), std::string::npos) << buf << "\n" << pair_row;
  EXPECT_EQ(t1.find("object - coverage"), std::string::npos) << "no coverage runs: no such pair";
  std::snprintf(buf, sizeof buf, "Degraded objects: %d of %d (%.1f %%)", degraded, objects, 100.0 * degraded / objects);
  EXPECT_NE(t1.find(buf), std::string::npos) << buf << "\n" << t1;
  for (const char* png : {"history_scene1.png", "history_summary.png"}) {
    EXPECT_TRUE(fs::exists(out / png)) << png;
    EXPECT_NE(t1.find(std::string("(") + png + ")"), std::string::npos) << png;
  }
}
