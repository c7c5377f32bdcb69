// Detection files and the FastestDet ONNX detector on a real TUM frame.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "activemap/hw/replay/detection_file.hpp"
#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/replay/fastestdet_detector.hpp"
#include "common/temp_dir.hpp"

using namespace activemap::hw::replay;

TEST(DetectionFile, ReadsClassesWithSpacesAndSkipsBadLinesWithWarnings) {
  activemap::testing::TempDir dir;
  const auto f = dir.write("1305031102.175304.txt",
                           "# comment\n"
                           "cup 0.9 10 20 50 80\n"
                           "cell phone 0.7 100 100 140 160\n"
                           "\n"
                           "book 0.8 10 20\n"            // too few fields
                           "box nan 1 2 3 4\n"           // not finite
                           "mug 0.6 700 10 720 40\n"     // outside a 640x480 image
                           "bowl 0.6 50 50 40 60\n"      // empty box
                           "keyboard 0.9 -20 400 700 500\n");  // clipped, truncated
  const DetectionFileResult r = read_detection_file(f, 640, 480);
  ASSERT_TRUE(r.found);
  ASSERT_EQ(r.detections.size(), 3u);
  EXPECT_EQ(r.detections[0].class_name, "cup");
  EXPECT_EQ(r.detections[1].class_name, "cell phone");
  EXPECT_DOUBLE_EQ(r.detections[1].x2, 140);
  EXPECT_EQ(r.detections[2].class_name, "keyboard");
  EXPECT_TRUE(r.detections[2].truncated);
  EXPECT_DOUBLE_EQ(r.detections[2].x1, 0.0);
  EXPECT_DOUBLE_EQ(r.detections[2].y2, 479.0);
  ASSERT_EQ(r.warnings.size(), 4u);
  EXPECT_NE(r.warnings[0].find(f.string() + ":5: "), std::string::npos) << r.warnings[0];
  // Round trip through the writer.
  const auto g = dir.write("again.txt", format_detections(r.detections));
  const DetectionFileResult back = read_detection_file(g, 640, 480);
  ASSERT_EQ(back.detections.size(), 3u);
  EXPECT_EQ(back.detections[1].class_name, "cell phone");
  EXPECT_FALSE(read_detection_file(dir.path() / "none.txt").found);
}

TEST(FastestDet, FindsTheKeyboardAndTheBooksOnARealTumFrame) {
  const auto img_path = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) /
                        "rgbd/tum_fr1_xyz_37f/rgb/1305031102.175304.png";
  if (!std::filesystem::exists(img_path)) GTEST_SKIP() << "shared data not found: " << img_path;
  FastestDetDetector det;
  EXPECT_EQ(det.class_names().size(), 80u);
  const cv::Mat img = cv::imread(img_path.string());
  ASSERT_FALSE(img.empty());
  const auto dets = det.detect(img);
  // Looked at by eye (docs/objects.md): the keyboard at the lower right, two books on the
  // left, the mouse at the right.
  auto has = [&](const std::string& cls, double cx, double cy) {
    for (const auto& d : dets)
      if (d.class_name == cls && d.x1 < cx && cx < d.x2 && d.y1 < cy && cy < d.y2) return true;
    return false;
  };
  EXPECT_TRUE(has("keyboard", 460, 400));
  EXPECT_TRUE(has("book", 85, 210));
  for (const auto& d : dets) {
    EXPECT_GE(d.score, 0.55);
    EXPECT_GE(d.x1, 0);
    EXPECT_LE(d.x2, 639);
    EXPECT_LT(d.x1, d.x2);
  }
}

TEST(FastestDet, BadInputsAreClearErrors) {
  FastestDetOptions o;
  o.model = "/no/such/model.onnx";
  EXPECT_THROW(FastestDetDetector{o}, DetectorError);
  FastestDetDetector det;
  EXPECT_THROW(det.detect(cv::Mat()), DetectorError);
  EXPECT_THROW(det.detect(cv::Mat(10, 10, CV_32FC1)), DetectorError);
  const auto blank = det.detect(cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0)));
  EXPECT_LE(blank.size(), 1u);  // nothing to see
}

TEST(DetectionSource, ThreeSourcesBehindOneInterface) {
  namespace r = activemap::hw::replay;
  activemap::slam::RgbdFrame frame;
  frame.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  frame.timestamp = 1305031102.175304;
  activemap::slam::Detection sim;
  sim.class_name = "cup";
  frame.detections = {sim};
  r::make_frame_detections()->detect(frame, nullptr);  // the simulator's: kept as they are
  ASSERT_EQ(frame.detections.size(), 1u);
  EXPECT_EQ(frame.detections[0].class_name, "cup");

  activemap::testing::TempDir dir;
  {
    std::ofstream f(dir.path() / "1305031102.175304.txt");
    f << "cell phone 0.8 10 20 110 220\nbook 0.5 700 10 800 20\n";  // the second is outside
  }
  auto folder = r::make_detection_folder(dir.path());
  ASSERT_TRUE(folder) << folder.why();
  std::vector<std::string> warnings;
  (*folder)->detect(frame, &warnings);
  ASSERT_EQ(frame.detections.size(), 1u);
  EXPECT_EQ(frame.detections[0].class_name, "cell phone");
  EXPECT_EQ(warnings.size(), 1u);
  frame.timestamp += 1.0;  // no file for this frame: no detections, a warning
  warnings.clear();
  (*folder)->detect(frame, &warnings);
  EXPECT_TRUE(frame.detections.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no detection file"), std::string::npos);
  const auto missing = r::make_detection_folder(dir.path() / "missing");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.status().kind(), activemap::ErrorKind::kBadInput);
  EXPECT_NE(missing.why().find("missing"), std::string::npos);
  {  // a folder of garbage: no file gives a detection
    activemap::testing::TempDir junk;
    std::ofstream(junk.path() / "1.000000.txt") << "}{[:,x 3e999 nan\n";
    std::ofstream(junk.path() / "2.000000.txt") << "";
    const auto garbage = r::make_detection_folder(junk.path());
    ASSERT_FALSE(garbage);
    EXPECT_EQ(garbage.status().kind(), activemap::ErrorKind::kBadInput);
    EXPECT_NE(garbage.why().find("none of its 2 detection files holds a detection"), std::string::npos) << garbage.why();
    std::ofstream(junk.path() / "1.000000.txt") << "";  // empty files: nothing detected, fine
    EXPECT_TRUE(r::make_detection_folder(junk.path()));
  }

  const auto none = r::make_fastestdet((dir.path() / "none.onnx").string());
  ASSERT_FALSE(none);
  EXPECT_FALSE(none.why().empty());
  auto onnx_source = r::make_fastestdet("onnx");
  ASSERT_TRUE(onnx_source) << onnx_source.why();
  auto& onnx = *onnx_source;
  warnings.clear();
  onnx->detect(frame, &warnings);  // a flat grey image: nothing to find, no warning
  EXPECT_TRUE(warnings.empty());
  activemap::slam::RgbdFrame broken;  // no image: a warning, not a throw
  broken.detections = {sim};
  onnx->detect(broken, &warnings);
  EXPECT_TRUE(broken.detections.empty());
  EXPECT_EQ(warnings.size(), 1u);
}
