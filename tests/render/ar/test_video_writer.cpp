// Video files reopen with the frame count and size that were written (H.264 .mp4 and the
// MJPG .avi fallback); the contact sheet tiles frames; bad frames are errors.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "activemap/render/render_error.hpp"
#include "activemap/render/video_writer.hpp"
#include "common/temp_dir.hpp"

namespace ar = activemap::render;
using activemap::testing::TempDir;

namespace {
cv::Mat frame(int i, cv::Size size) {
  cv::Mat f(size, CV_8UC3, cv::Scalar(20, 40, 60));
  cv::rectangle(f, cv::Rect(10 + 8 * i, 20, 40, 40), cv::Scalar(250, 200, 30), cv::FILLED);
  return f;
}

void write_and_check(const std::filesystem::path& requested, bool try_h264, const std::string& codec,
                     const std::string& ext) {
  const cv::Size size(320, 240);
  std::filesystem::path written;
  {
    ar::VideoWriter w(requested, size, 15.0, try_h264);
    EXPECT_EQ(w.codec(), codec);
    EXPECT_EQ(w.path().extension(), ext);
    for (int i = 0; i < 12; ++i) w.write(frame(i, size));
    EXPECT_FALSE(std::filesystem::exists(w.path()));  // still the temporary file
    w.close();
    written = w.path();
    EXPECT_EQ(w.frames_written(), 12);
  }
  ASSERT_TRUE(std::filesystem::exists(written));
  const ar::VideoInfo info = ar::read_video_info(written);
  EXPECT_EQ(info.frames, 12);
  EXPECT_EQ(info.size, size);
  EXPECT_NEAR(info.fps, 15.0, 0.01);
  int leftovers = 0;
  for (const auto& e : std::filesystem::directory_iterator(written.parent_path()))
    if (e.path().filename().string().find(".partial") != std::string::npos) ++leftovers;
  EXPECT_EQ(leftovers, 0);
}
}  // namespace

TEST(VideoWriter, H264Mp4ReopensWithTheRightFramesAndSize) {
  TempDir tmp;
  // Debian's OpenCV 4.6 writes avc1 through FFmpeg + libx264 here.
  write_and_check(tmp.path() / "ar.mp4", true, "avc1", ".mp4");
}

TEST(VideoWriter, MjpgAviFallbackReopensWithTheRightFramesAndSize) {
  TempDir tmp;
  write_and_check(tmp.path() / "ar.mp4", false, "MJPG", ".avi");
}

TEST(VideoWriter, BadFramesAndSizesAreErrors) {
  TempDir tmp;
  EXPECT_THROW(ar::VideoWriter(tmp.path() / "a.mp4", cv::Size(321, 240), 30.0), ar::RenderError);
  EXPECT_THROW(ar::VideoWriter(tmp.path() / "a.mp4", cv::Size(320, 240), 0.0), ar::RenderError);
  ar::VideoWriter w(tmp.path() / "a.mp4", cv::Size(320, 240), 30.0);
  EXPECT_THROW(w.write(cv::Mat(100, 100, CV_8UC3)), ar::RenderError);
  EXPECT_THROW(w.write(cv::Mat(240, 320, CV_8UC1)), ar::RenderError);
  EXPECT_THROW(ar::read_video_info(tmp.path() / "none.mp4"), ar::RenderError);
}

TEST(ContactSheet, TilesEightFramesInTwoRows) {
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 8; ++i) frames.push_back(frame(i, cv::Size(640, 480)));
  const cv::Mat sheet = ar::make_contact_sheet(frames, 4, 160);
  EXPECT_EQ(sheet.cols, 4 * 160 + 5 * 4);
  EXPECT_EQ(sheet.rows, 2 * 120 + 3 * 4);
  // Tile 5 (row 1, column 1) holds frame 5's rectangle, scaled by 1/4.
  const int x0 = 4 + 160 + 4, y0 = 4 + 120 + 4;
  EXPECT_EQ(sheet.at<cv::Vec3b>(y0 + 10, x0 + (10 + 40 + 20) / 4)[0], 250);
  EXPECT_THROW(ar::make_contact_sheet({}, 4, 160), ar::RenderError);
  EXPECT_THROW(ar::make_contact_sheet({cv::Mat()}, 4, 160), ar::RenderError);
}
