// The HUD's text and layout: the panel says the figures it is given; labels carry class and
// size and sit above their object's projected top; nothing leaves the window or overlaps;
// the bitmap font draws its glyphs and nothing outside the image.
#include <gtest/gtest.h>

#include "bitmap_font.hpp"
#include "hud_draw.hpp"
#include "hud_layout.hpp"

namespace activemap::app::view {
namespace {

slam::Isometry3 looking_down(double height) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T.translation() = Eigen::Vector3d(0.0, 0.0, height);
  return T;
}

TEST(HudLayout, PanelLinesSayTheFigures) {
  HudStats s;
  s.source = "sim:default.yaml orbit";
  s.fps = 31.25;
  s.track_ms = 4.0;
  s.map_ms = 120.5;
  s.physics_ms = 0.5;
  s.composite_ms = 12.25;
  s.frame_index = 12;
  s.frames = 120;
  s.paused = true;
  s.pose_state = "truth";
  s.occlusion = "depth";
  s.model = "warfare_tank";
  s.model_number = 2;
  s.models = 3;
  s.bodies = 4;
  s.map_objects = 5;
  s.message = "dropped";
  const auto lines = hud_panel_lines(s);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "sim:default.yaml orbit  frame 12/120  PAUSED");
  EXPECT_EQ(lines[1], "31.2 fps  camera 0.0  track 4.0  map 120.5  physics 0.5  composite 12.2  hud 0.0 ms");
  EXPECT_EQ(lines[2], "pose truth  occlusion depth  map objects 5  bodies 4");
  EXPECT_EQ(lines[3], "model 2/3 warfare_tank");
  EXPECT_EQ(lines[4], "dropped");
  s.cached = true;
  s.loop = 2;
  s.paused = false;
  s.message.clear();
  const auto cached = hud_panel_lines(s);
  EXPECT_EQ(cached.size(), 4u);
  EXPECT_EQ(cached[0], "sim:default.yaml orbit  frame 12/120 (loop 2)");
  EXPECT_NE(cached[1].find("camera -  track -  map -"), std::string::npos) << cached[1];
  EXPECT_NE(hud_help_line().find("space/p pause"), std::string::npos) << hud_help_line();
}

TEST(HudLayout, LabelsHaveClassAndSizeAboveTheObjectsTop) {
  slam::ObjectMap map;
  slam::MapObject cup;
  cup.id = 4;
  cup.class_name = "cup";
  cup.shape = slam::ObjectShape::cylinder;
  cup.centre = {0.1, 0.0, 0.05};
  cup.half_extents = {0.04, 0.04, 0.05};
  cup.observations = 2;
  map.objects.push_back(cup);
  slam::MapObject behind = cup;  // above the camera: not in view
  behind.id = 5;
  behind.centre = {0.0, 0.0, 2.0};
  map.objects.push_back(behind);
  EXPECT_EQ(object_label_text(cup), "cup 8.0x8.0x10.0 cm");
  const slam::PinholeCamera K;
  const Letterbox box = fit_letterbox(640, 480, 1280, 960);  // scale 2
  const auto anchors = label_anchors(map, K, looking_down(1.0), box);
  ASSERT_EQ(anchors.size(), 1u);
  EXPECT_EQ(anchors[0].object_id, 4);
  // Top centre (0.1, 0, 0.1): 0.9 m below the camera, u = 319.5 + 525 * 0.1 / 0.9; window = 2 (u + 0.5) - 0.5.
  const double u = 319.5 + 525.0 * 0.1 / 0.9;
  EXPECT_NEAR(anchors[0].window_px.x, 2.0 * (u + 0.5) - 0.5, 0.51);
  EXPECT_NEAR(anchors[0].window_px.y, 2.0 * 240.0 - 0.5, 0.51);
  const auto boxes = layout_hud({"line one", "line two"}, "help", anchors, {1280, 960});
  ASSERT_EQ(boxes.size(), 3u);
  const HudBox& label = boxes[2];
  EXPECT_EQ(label.kind, HudBox::Kind::label);
  EXPECT_EQ(label.object_id, 4);
  EXPECT_EQ(label.texts.front().text, "cup 8.0x8.0x10.0 cm");
  EXPECT_LT(label.rect.y + label.rect.height, anchors[0].window_px.y);  // above the anchor
  EXPECT_NEAR(label.rect.x + label.rect.width / 2.0, anchors[0].window_px.x, 1.0);  // centred on it
}

TEST(HudLayout, BoxesStayInsideTheWindowAndDoNotOverlap) {
  std::vector<LabelAnchor> anchors;
  for (int i = 0; i < 6; ++i) anchors.push_back({i, cv::Point(5, 20), "a label that is long " + std::to_string(i)});
  anchors.push_back({9, cv::Point(630, 470), "corner"});
  const cv::Size window(640, 480);
  const auto boxes = layout_hud({"panel", "two"}, "help line", anchors, window);
  const cv::Rect screen(0, 0, window.width, window.height);
  int labels = 0;
  for (size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_EQ(boxes[i].rect & screen, boxes[i].rect) << i;
    for (size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_EQ((boxes[i].rect & boxes[j].rect).area(), 0) << i << " " << j;
    labels += boxes[i].kind == HudBox::Kind::label;
  }
  EXPECT_GE(labels, 5);  // moved down past each other (at most 8 tries each)
  // The key help wraps to the window's width at the bottom.
  const auto narrow = layout_hud({}, hud_help_line(), {}, {320, 240});
  ASSERT_EQ(narrow.size(), 1u);
  EXPECT_EQ(narrow[0].kind, HudBox::Kind::help);
  EXPECT_GT(narrow[0].texts.size(), 2u);
  EXPECT_EQ(narrow[0].rect.y + narrow[0].rect.height, 240);
  std::string joined;
  for (const HudText& t : narrow[0].texts) {
    EXPECT_LE(text_width(t.text), 320 - 6) << t.text;
    joined += (joined.empty() ? "" : "  ") + t.text;
  }
  EXPECT_EQ(joined, hud_help_line());
  HudLayoutOptions off;
  off.labels = false;
  off.panel = false;
  EXPECT_EQ(layout_hud({"panel"}, "help", anchors, window, off).size(), 1u);  // the help line only
}

TEST(BitmapFont, DrawsGlyphPixelsInsideTheImageOnly) {
  cv::Mat img(20, 40, CV_8UC3, cv::Scalar(0, 0, 0));
  const int end = draw_text(img, 2, 2, "Hi", cv::Vec3b(255, 255, 255));
  EXPECT_EQ(end, 2 + 2 * kGlyphWidth);
  const int lit = cv::countNonZero(img.reshape(1));
  EXPECT_GT(lit, 3 * 10);  // 'H' and 'i' strokes, three channels
  cv::Mat blank(20, 40, CV_8UC3, cv::Scalar(0, 0, 0));
  draw_text(blank, 2, 2, "   ", cv::Vec3b(255, 255, 255));
  EXPECT_EQ(cv::countNonZero(blank.reshape(1)), 0);
  draw_text(blank, -100, -100, "clipped", cv::Vec3b(255, 255, 255));  // no crash, nothing drawn
  draw_text(blank, 38, 18, "WW", cv::Vec3b(255, 255, 255));           // partly outside
  EXPECT_EQ(text_width("abc"), 3 * kGlyphWidth);
  // The HUD darkens its boxes and writes in them.
  cv::Mat bright(100, 200, CV_8UC3, cv::Scalar(200, 200, 200));
  draw_hud(bright, layout_hud({"x"}, "", {}, bright.size()));
  EXPECT_LT(bright.at<cv::Vec3b>(1, 1)[0], 100);     // darkened
  EXPECT_EQ(bright.at<cv::Vec3b>(90, 190)[0], 200);  // outside the box
}

}  // namespace
}  // namespace activemap::app::view
