// The association and statistics of detector-stats on hand-made frames whose answer is
// known, the fitted jitter model, and the command's bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "activemap/hw/sim/detector_calibration.hpp"
#include "common/run_activemap.hpp"

using namespace activemap;
using namespace activemap::hw::sim;

namespace {
TrueBox truth(const std::string& c, double x1, double y1, double x2, double y2, int pixels = 1000) {
  TrueBox t;
  t.class_name = c;
  t.x1 = x1;
  t.y1 = y1;
  t.x2 = x2;
  t.y2 = y2;
  t.pixels = pixels;
  return t;
}
slam::Detection det(const std::string& c, double x1, double y1, double x2, double y2, double score) {
  slam::Detection d;
  d.class_name = c;
  d.x1 = x1;
  d.y1 = y1;
  d.x2 = x2;
  d.y2 = y2;
  d.score = score;
  return d;
}
const CellStats& cell(const DetectorStats& s, const std::string& label) {
  for (const auto& c : s.cells)
    if (c.label == label) return c;
  throw std::runtime_error("no cell " + label);
}

// A box 100 x 80 px detected as a book with its sides moved by +3, -2, +2, +5 px; a cup
// 40 x 40 px missed; one false positive 60 x 60 px.
DetectorStats known_frame(double iou_threshold) {
  DetectorStatsAccumulator acc(iou_threshold);
  acc.add_frame({truth("box", 100, 100, 199, 179, 8000), truth("cup", 300, 50, 339, 89, 1200)},
                {det("teddy bear", 500, 300, 560, 360, 0.6), det("book", 103, 98, 201, 184, 0.8)});
  return acc.stats();
}
}  // namespace

TEST(DetectorCalibration, KnownFrameGivesItsMissesSideErrorsAndFalsePositives) {
  const DetectorStats s = known_frame(0.3);
  EXPECT_EQ(s.frames, 1);
  const CellStats& all = cell(s, "all");
  EXPECT_EQ(all.truths, 2);
  EXPECT_EQ(all.detected, 1);
  EXPECT_DOUBLE_EQ(all.detection_rate(), 0.5);
  const CellStats& medium = cell(s, "50-120");
  EXPECT_EQ(medium.truths, 1);
  EXPECT_EQ(medium.detected, 1);
  const double expected[4] = {3, -2, 2, 5};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(medium.side[k].n, 1);
    EXPECT_DOUBLE_EQ(medium.side[k].mean, expected[k]) << k;
    EXPECT_DOUBLE_EQ(medium.side[k].median_abs, std::abs(expected[k])) << k;
  }
  EXPECT_DOUBLE_EQ(medium.side_rel[0].mean, 3.0 / 100.0);
  EXPECT_DOUBLE_EQ(medium.side_rel[3].mean, 5.0 / 80.0);
  // IoU: truth [100, 200) x [100, 180), detection [103, 201] x [98, 184].
  EXPECT_NEAR(medium.iou.mean, 97.0 * 80.0 / (8000.0 + 98.0 * 86.0 - 97.0 * 80.0), 1e-12);
  const CellStats& small = cell(s, "<50");
  EXPECT_EQ(small.truths, 1);
  EXPECT_EQ(small.detected, 0);
  EXPECT_EQ(s.false_positives, 1);
  EXPECT_DOUBLE_EQ(s.false_positives_per_image(), 1.0);
  EXPECT_DOUBLE_EQ(s.fp_width.mean, 60.0);
  EXPECT_EQ(s.fp_classes.at("teddy bear"), 1);
  EXPECT_EQ(s.confusion.at("box").at("book"), 1);
  EXPECT_EQ(s.confusion.at("cup").at("missed"), 1);
  EXPECT_DOUBLE_EQ(s.tp_score.mean, 0.8);
  EXPECT_DOUBLE_EQ(s.fp_score.mean, 0.6);
  EXPECT_EQ(s.min_detected_pixels, 8000);
}

TEST(DetectorCalibration, TheHigherIouThresholdRejectsALooseBox) {
  DetectorStatsAccumulator a30(0.3), a50(0.5);
  // A 100 x 100 box detected 40 px to the right: IoU 60 / 140.
  const std::vector<TrueBox> t{truth("box", 0 + 100, 100, 199, 199)};
  const std::vector<slam::Detection> d{det("box", 140, 100, 240, 200, 0.9)};
  a30.add_frame(t, d);
  a50.add_frame(t, d);
  EXPECT_EQ(cell(a30.stats(), "all").detected, 1);
  EXPECT_EQ(a30.stats().false_positives, 0);
  EXPECT_EQ(cell(a50.stats(), "all").detected, 0);
  EXPECT_EQ(a50.stats().false_positives, 1);
}

TEST(DetectorCalibration, HungarianPrefersTheOneToOneAssignment) {
  DetectorStatsAccumulator acc(0.3);
  // Detection 0 overlaps truth 0 best (IoU 0.67) and truth 1 (0.43); detection 1 only
  // truth 0 (0.6). Greedy best-first would match 0-0 and leave truth 1 missed; the
  // assignment matches both truths.
  acc.add_frame({truth("a", 0, 0, 99, 99), truth("b", 60, 0, 159, 99)},
                {det("a", 20, 0, 120, 100, 0.9), det("a", 0, 0, 60, 100, 0.9)});
  const DetectorStats s = acc.stats();
  EXPECT_EQ(cell(s, "all").detected, 2);
  EXPECT_EQ(s.false_positives, 0);
}

TEST(DetectorCalibration, TruncatedTruthsHaveTheirOwnGroup) {
  DetectorStatsAccumulator acc(0.3);
  TrueBox t = truth("box", 0, 200, 59, 299);
  t.truncated = true;
  acc.add_frame({t}, {});
  const DetectorStats s = acc.stats();
  EXPECT_EQ(cell(s, "50-120 truncated").truths, 1);
  EXPECT_EQ(cell(s, "50-120").truths, 0);
  const DetectorSpec fit = fit_jitter_model(s, DetectorSpec{});
  EXPECT_DOUBLE_EQ(fit.miss_rate_truncated, 1.0);
}

TEST(DetectorCalibration, FitReproducesTheKnownFrame) {
  DetectorSpec base;
  const DetectorSpec d = fit_jitter_model(known_frame(0.3), base);
  EXPECT_EQ(d.model, DetectorModel::kJitter);
  // |e| = 2, 2, 3, 5: 10 % point 2, 90 % point 4.4; U[a, b] with those: a 1.7, b 4.7.
  EXPECT_NEAR(d.jitter_min_px, 1.7, 1e-9);
  EXPECT_NEAR(d.jitter_max_px, 4.7, 1e-9);
  EXPECT_DOUBLE_EQ(d.miss_rate, 0.0);  // the only box >= 50 px was found
  EXPECT_EQ(d.small_px, 50);
  EXPECT_DOUBLE_EQ(d.miss_rate_small, 1.0);
  EXPECT_LT(d.miss_rate_truncated, 0.0);  // no truncated box: off
  EXPECT_DOUBLE_EQ(d.confusion_rate, 1.0);
  ASSERT_EQ(d.confusions.count("box"), 1u);
  EXPECT_EQ(d.confusions.at("box"), std::vector<std::string>{"book"});
  EXPECT_DOUBLE_EQ(d.score_mean, 0.8);
  EXPECT_DOUBLE_EQ(d.false_positives_per_image, 1.0);
  EXPECT_DOUBLE_EQ(d.false_positive_size_px.x(), 60.0);
  EXPECT_DOUBLE_EQ(d.false_positive_size_px.y(), 60.0);
  EXPECT_DOUBLE_EQ(d.false_positive_score_mean, 0.6);
  EXPECT_EQ(d.min_pixels, 8000);
  const std::string yaml = detector_yaml(d);
  EXPECT_NE(yaml.find("jitter_px: [1.7, 4.7]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("miss_rate_small: 1"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("false_positives_per_image: 1"), std::string::npos) << yaml;
}

TEST(DetectorStatsCommand, BadInputExitsTwoWithAMessage) {
  auto r = activemap::testing::run_activemap("detector-stats --out /tmp/activemap_dstats_unused");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("activemap detector-stats: give --scenes"), std::string::npos) << r.output;
  r = activemap::testing::run_activemap("detector-stats --scenes assets/scenes/default.yaml --views sideways --out /tmp/activemap_dstats_unused");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--views: sideways not in {init,random}"), std::string::npos) << r.output;
  r = activemap::testing::run_activemap("detector-stats --scenes assets/scenes/default.yaml --classes cup --out /tmp/activemap_dstats_unused");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--classes 'cup'"), std::string::npos) << r.output;
  r = activemap::testing::run_activemap("detector-stats --scenes assets/scenes/no_such.yaml --out /tmp/activemap_dstats_unused");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--scenes: expected an existing file or folder, found assets/scenes/no_such.yaml"), std::string::npos) << r.output;
}

// bench --detector-model reaches every run (its run.json config) and the table's header.
TEST(DetectorModelCli, BenchRecordsTheDetectorModel) {
  const std::string out = "/tmp/activemap_bench_onnx_" + std::to_string(::getpid());
  std::filesystem::remove_all(out);
  const auto r = activemap::testing::run_activemap(
      "-q bench --scenes assets/scenes/paper/scene1.yaml --strategies init --seeds 1 --jobs 1 --detector-model onnx "
      "--out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream run_json(out + "/runs/scene1_init_s1/run.json");
  const nlohmann::json j = nlohmann::json::parse(run_json);
  EXPECT_EQ(j["config"]["detector_model"], "onnx");
  std::ifstream bench_json(out + "/run.json");
  EXPECT_EQ(nlohmann::json::parse(bench_json)["config"]["detector_model"], "onnx");
  std::ifstream md(out + "/table.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("detector onnx"), std::string::npos) << text.substr(0, 400);
  std::filesystem::remove_all(out);
  EXPECT_EQ(activemap::testing::run_activemap("bench --scenes assets/scenes/paper/scene1.yaml --detector-model yolo "
                                              "--out " + out).status, 2);
}
