// The scene's detector model: the loader's new fields and their errors, SimCamera with the
// real FastestDet (OpenCV DNN) on the renders, the arm and class-map filter, and the jitter
// model's fitted extensions (off by default: today's outputs unchanged).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "activemap/hw/sim/detector_calibration.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/hw/sim/sim_detector.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
using namespace activemap::hw::sim;
using activemap::testing::TempDir;

namespace {
const char* kScene = R"(desk:
  size: [0.6, 0.8]
  centre: [0.4, 0.0]
detector:
  model: onnx
  score_threshold: 0.4
  classes: {book: box, cup: cup}
objects:
  - {name: cup, class: cup, shape: cylinder, position: [0.3, 0.1], size: [0.08, 0.08, 0.1]}
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

void expect_error(const std::string& text, const std::string& needle, int line) {
  TempDir dir;
  const auto file = dir.write("scene.yaml", text);
  const SceneLoadResult r = load_scene(file);
  EXPECT_FALSE(r.scene.has_value());
  bool found = false;
  std::string all;
  for (const auto& e : r.errors) {
    all += e.str() + "\n";
    if (e.message.find(needle) != std::string::npos) {
      found = true;
      EXPECT_EQ(e.line, line) << e.str();
    }
  }
  EXPECT_TRUE(found) << "no error mentioning '" << needle << "' in:\n" << all;
}

slam::Detection det(const std::string& c, double x1, double y1, double x2, double y2) {
  slam::Detection d;
  d.class_name = c;
  d.x1 = x1;
  d.y1 = y1;
  d.x2 = x2;
  d.y2 = y2;
  d.score = 0.7;
  return d;
}
}  // namespace

TEST(DetectorModelScene, OnnxFieldsLoad) {
  TempDir dir;
  const SceneLoadResult r = load_scene(dir.write("scene.yaml", kScene));
  ASSERT_TRUE(r.scene) << (r.errors.empty() ? "" : r.errors[0].str());
  const DetectorSpec& d = r.scene->detector;
  EXPECT_EQ(d.model, DetectorModel::kOnnx);
  EXPECT_DOUBLE_EQ(d.score_threshold, 0.4);
  EXPECT_EQ(d.classes.size(), 2u);
  EXPECT_EQ(d.classes.at("book"), "box");
  EXPECT_TRUE(d.onnx.empty());  // the shipped network
}

TEST(DetectorModelScene, DefaultIsTheJitterModelWithTheExtensionsOff) {
  const Scene s = load_scene_or_throw(activemap::testing::source_dir() / "assets/scenes/default.yaml");
  EXPECT_EQ(s.detector.model, DetectorModel::kJitter);
  EXPECT_TRUE(s.detector.classes.empty());
  EXPECT_LT(s.detector.miss_rate_small, 0.0);
  EXPECT_LT(s.detector.miss_rate_truncated, 0.0);
  EXPECT_EQ(s.detector.false_positives_per_image, 0.0);
}

TEST(DetectorModelScene, ExplicitOnnxPathResolves) {
  TempDir dir;
  const SceneLoadResult r =
      load_scene(dir.write("scene.yaml", replace(kScene, "  model: onnx\n", "  model: onnx\n  onnx: detector/FastestDet.onnx\n")));
  ASSERT_TRUE(r.scene) << (r.errors.empty() ? "" : r.errors[0].str());
  EXPECT_TRUE(std::filesystem::is_regular_file(r.scene->detector.onnx));
}

TEST(DetectorModelScene, UnknownModelIsAnErrorOnItsLine) {
  expect_error(replace(kScene, "model: onnx", "model: yolo"), "detector.model: 'yolo' is not jitter, onnx or realistic", 5);
}

TEST(DetectorModelScene, MissingNetworkIsAnErrorOnItsLine) {
  expect_error(replace(kScene, "  model: onnx\n", "  model: onnx\n  onnx: nets/missing.onnx\n"), "not found", 6);
}

TEST(DetectorModelScene, ClassesMustBeAMapping) {
  expect_error(replace(kScene, "classes: {book: box, cup: cup}", "classes: [book, cup]"),
               "detector.classes: expected a mapping", 7);
}

TEST(DetectorModelScene, ExtensionFieldsLoadAndAreChecked) {
  TempDir dir;
  const std::string ext = replace(kScene, "  model: onnx\n",
                                  "  miss_rate_small: 0.4\n  small_px: 50\n  miss_rate_truncated: 0.3\n"
                                  "  false_positives_per_image: 0.2\n  false_positive_size_px: [10, 80]\n"
                                  "  false_positive_score: [0.5, 0.05]\n");
  const SceneLoadResult r = load_scene(dir.write("scene.yaml", ext));
  ASSERT_TRUE(r.scene) << (r.errors.empty() ? "" : r.errors[0].str());
  EXPECT_DOUBLE_EQ(r.scene->detector.miss_rate_small, 0.4);
  EXPECT_EQ(r.scene->detector.small_px, 50);
  EXPECT_DOUBLE_EQ(r.scene->detector.false_positive_size_px.y(), 80.0);
  expect_error(replace(ext, "[10, 80]", "[80, 10]"), "false_positive_size_px: need 2 <= min <= max", 9);
}

// --- the filter of the real detector's boxes --------------------------------------------

TEST(OnnxFilter, DropsBoxesMostlyOnTheArmAndMapsClasses) {
  cv::Mat ids(480, 640, CV_16UC1, cv::Scalar(kDeskInstanceId));
  ids(cv::Rect(100, 100, 100, 100)).setTo(kArmInstanceId);  // the arm
  ids(cv::Rect(400, 200, 80, 60)).setTo(1);                 // an object
  DetectorSpec spec;
  spec.classes = {{"cup", "mug"}, {"book", "box"}};
  const std::vector<slam::Detection> in{det("cup", 95, 95, 205, 205),   // 83 % arm: dropped
                                        det("cup", 150, 100, 250, 200),  // half arm, not more: kept
                                        det("book", 398, 198, 482, 262),
                                        det("person", 0, 0, 300, 479)};  // not in the map: dropped
  const auto out = filter_onnx_detections(in, ids, spec);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].class_name, "mug");
  EXPECT_DOUBLE_EQ(out[0].x1, 150.0);
  EXPECT_EQ(out[1].class_name, "box");
  for (const auto& d : out) EXPECT_TRUE(d.mask.empty());
  EXPECT_FALSE(out[1].truncated);
  // Without a map every name is kept as the detector gives it.
  const auto all = filter_onnx_detections(in, ids, DetectorSpec{});
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[2].class_name, "person");
  EXPECT_TRUE(all[2].truncated);  // touches the border
}

// --- the jitter model's extensions -------------------------------------------------------

namespace {
// Two objects: id 1 120 px tall, id 2 30 px tall.
cv::Mat two_objects() {
  cv::Mat ids(480, 640, CV_16UC1, cv::Scalar(kDeskInstanceId));
  ids(cv::Rect(100, 100, 80, 120)).setTo(1);
  ids(cv::Rect(400, 300, 30, 30)).setTo(2);
  return ids;
}
const std::vector<std::string> kClasses{"", "box", "cup"};
}  // namespace

TEST(JitterExtensions, AbsentFieldsLeaveTheDetectionsAsTheyWere) {
  const cv::Mat ids = two_objects();
  DetectorSpec spec;
  DetectorSpec ext = spec;
  ext.small_px = 50;  // a small class with no rate of its own: nothing changes
  for (uint64_t seed = 1; seed < 40; ++seed) {
    const auto a = detect_from_ids(ids, kClasses, spec, {}, seed);
    const auto b = detect_from_ids(ids, kClasses, ext, {}, seed);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].x1, b[k].x1);
      EXPECT_EQ(a[k].score, b[k].score);
    }
  }
}

TEST(JitterExtensions, SmallMissRateDropsOnlyTheSmallObjects) {
  DetectorSpec spec;
  spec.miss_rate = 0.0;
  spec.small_px = 50;
  spec.miss_rate_small = 1.0;
  for (uint64_t seed = 1; seed < 20; ++seed) {
    const auto d = detect_from_ids(two_objects(), kClasses, spec, {}, seed);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0].y2 - d[0].y1, 119.0, 10.0);
  }
}

TEST(JitterExtensions, FalsePositivesComeWithoutChangingTheObjects) {
  DetectorSpec spec;
  DetectorSpec fp = spec;
  fp.false_positives_per_image = 2.0;
  fp.false_positive_size_px = {20, 40};
  int extra = 0;
  const int runs = 400;
  for (uint64_t seed = 1; seed <= runs; ++seed) {
    const auto a = detect_from_ids(two_objects(), kClasses, spec, {}, seed);
    const auto b = detect_from_ids(two_objects(), kClasses, fp, {}, seed);
    ASSERT_GE(b.size(), a.size());
    for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].x1, b[k].x1);
    for (size_t k = a.size(); k < b.size(); ++k) {
      EXPECT_GE(b[k].x2 - b[k].x1, 20.0 - 1e-9);
      EXPECT_LE(b[k].x2 - b[k].x1, 40.0 + 1e-9);
      EXPECT_TRUE(b[k].class_name == "box" || b[k].class_name == "cup");
    }
    extra += static_cast<int>(b.size() - a.size());
  }
  EXPECT_NEAR(static_cast<double>(extra) / runs, 2.0, 0.25);  // Poisson mean 2, sd of the mean 0.07
}

// --- SimCamera with the real FastestDet ------------------------------------------------

TEST(SimCameraOnnx, FastestDetFindsTheBigObjectsOfTheDefaultDesk) {
  const Scene scene = load_scene_or_throw(activemap::testing::source_dir() / "assets/scenes/default.yaml");
  SimCameraOptions o;
  o.detector_model = DetectorModel::kOnnx;
  SimCamera camera(scene, o);
  EXPECT_EQ(camera.detector_model(), DetectorModel::kOnnx);
  const auto views = slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height,
                                           scene.arm.T_world_base.translation().head<2>());
  int matched_big = 0, detections = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    const SimFrame f = camera.capture(views[v], v);
    const SimFrame again = camera.capture(views[v], v);  // deterministic
    ASSERT_EQ(f.detections.size(), again.detections.size());
    detections += static_cast<int>(f.detections.size());
    for (const auto& d : f.detections) EXPECT_TRUE(d.mask.empty());
    for (const TrueBox& t : true_boxes(f.ids, camera.class_of_id(), 60)) {
      if (t.height_px() < 80) continue;
      for (const auto& d : f.detections)
        if (box_iou(t, d) > 0.5) ++matched_big;
    }
  }
  EXPECT_GT(detections, 0);
  EXPECT_GE(matched_big, 1);
}

// --- The realistic detector: the jitter model with the preset's parameters ----------------

TEST(RealisticDetector, ThePresetReplacesTheScenesParametersAndKeepsItsSeed) {
  const DetectorSpec preset = load_detector_preset(activemap::testing::source_dir() / "assets/detector/realistic.yaml");
  EXPECT_FALSE(preset.masks);
  EXPECT_NEAR(preset.miss_rate, 0.406, 1e-12);
  EXPECT_GT(preset.false_positives_per_image, 0.0);
  Scene scene = load_scene_or_throw(activemap::testing::source_dir() / "assets/scenes/default.yaml");
  scene.detector.seed = 11;
  SimCameraOptions o;
  o.detector_model = DetectorModel::kRealistic;
  SimCamera camera(scene, o);
  EXPECT_EQ(camera.detector_model(), DetectorModel::kJitter);
  EXPECT_EQ(camera.scene().detector.seed, 11u);
  EXPECT_NEAR(camera.scene().detector.miss_rate, 0.406, 1e-12);
  EXPECT_FALSE(camera.scene().detector.confusions.empty());  // the scene's look-alikes
  SimCamera plain(scene);
  const auto views = slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height,
                                           scene.arm.T_world_base.translation().head<2>());
  int realistic = 0, jitter = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    const SimFrame f = camera.capture(views[v], v);
    for (const auto& d : f.detections) EXPECT_TRUE(d.mask.empty());
    realistic += static_cast<int>(f.detections.size());
    const SimFrame g = plain.capture(views[v], v);
    for (const auto& d : g.detections) EXPECT_FALSE(d.mask.empty());
    jitter += static_cast<int>(g.detections.size());
  }
  EXPECT_LT(realistic, jitter);  // it misses about 40 % of what the scene's own model finds
}

TEST(RealisticDetector, ABadPresetIsAnErrorWithItsFile) {
  activemap::testing::TempDir dir;
  EXPECT_THROW(load_detector_preset(dir.write("bad.yaml", "detector:\n  miss_rate: 2\n")), SceneLoadFailure);
  EXPECT_THROW(load_detector_preset(dir.write("none.yaml", "other: 1\n")), SceneLoadFailure);
  EXPECT_THROW(load_detector_preset(dir.path() / "missing.yaml"), SceneLoadFailure);
}
