// The viewer's frames: a recording of known length is posed on the first pass and then
// looped from memory with the same poses (cached, loop 2, no tracking time); a source
// without a length (a live camera) or longer than the cache is not kept: next() says it
// has ended and the viewer holds its last frame; bad frames are passed over.
#include <gtest/gtest.h>

#include "activemap/pipeline/pose_source.hpp"
#include "view_frames.hpp"

namespace activemap::app::view {
namespace {

// n frames 0.1 s apart, 64 x 48, the k-th bad when `bad` == k; its length known or not.
class SmallSource final : public hw::FrameSource {
 public:
  SmallSource(size_t n, bool known_length, int bad = -1) : n_(n), known_(known_length), bad_(bad) {}
  std::string name() const override { return "small"; }
  slam::PinholeCamera intrinsics() const override { return K(); }
  hw::FrameRead next() override {
    hw::FrameRead r;
    if (i_ >= n_) {
      r.why = "end";
      return r;
    }
    r.index = i_;
    if (static_cast<int>(i_) == bad_) {
      r.kind = hw::FrameRead::Kind::kBad;
      r.why = "corrupt";
      ++i_;
      return r;
    }
    r.kind = hw::FrameRead::Kind::kFrame;
    r.frame.index = i_;
    r.frame.timestamp = 0.1 * static_cast<double>(i_);
    r.frame.K = K();
    r.frame.bgr = cv::Mat(48, 64, CV_8UC3, cv::Scalar(static_cast<double>(i_), 0, 0));
    r.frame.depth = cv::Mat(48, 64, CV_32FC1, cv::Scalar(1.0));
    ++i_;
    return r;
  }
  std::optional<size_t> size() const override { return known_ ? std::optional<size_t>(n_) : std::nullopt; }

 private:
  static slam::PinholeCamera K() {
    slam::PinholeCamera k;
    k.width = 64;
    k.height = 48;
    k.fx = k.fy = 50.0;
    k.cx = 31.5;
    k.cy = 23.5;
    return k;
  }
  size_t n_, i_ = 0;
  bool known_;
  int bad_;
};

// The camera 1 cm further along x at every 0.1 s.
pipeline::TrajectoryPoses poses_along_x(size_t n) {
  std::vector<slam::eval::StampedPose> traj;
  for (size_t i = 0; i < n; ++i) {
    slam::Isometry3 T = slam::Isometry3::Identity();
    T.translation().x() = 0.01 * static_cast<double>(i);
    traj.push_back({0.1 * static_cast<double>(i), T});
  }
  return std::move(pipeline::TrajectoryPoses::make(traj, "truth").value());
}

TEST(ViewFrames, ARecordingLoopsFromMemoryWithItsPoses) {
  SmallSource source(3, true);
  auto poses = poses_along_x(3);
  ViewFrames frames(source, poses, nullptr, nullptr, slam::ObjectMap{}, 10);
  std::vector<ViewFrame> seen(7);
  for (ViewFrame& f : seen) ASSERT_TRUE(frames.next(&f));
  for (size_t k = 0; k < seen.size(); ++k) {
    const ViewFrame& f = seen[k];
    EXPECT_EQ(f.position, k % 3) << k;
    EXPECT_EQ(f.loop, static_cast<int>(k / 3) + 1) << k;
    EXPECT_EQ(f.cached, k >= 3) << k;
    ASSERT_TRUE(f.T_world_camera) << k;
    EXPECT_NEAR(f.T_world_camera->translation().x(), 0.01 * static_cast<double>(k % 3), 1e-12) << k;
    EXPECT_EQ(f.frame.bgr.at<cv::Vec3b>(0, 0)[0], k % 3) << k;  // the frame's own pixels
    if (f.cached) {
      EXPECT_EQ(f.track_ms, 0.0);
    }
  }
  EXPECT_TRUE(frames.looping());
  EXPECT_EQ(frames.map_revision(), 0);  // a given map never changes
}

TEST(ViewFrames, ALiveSourceOrOneLongerThanTheCacheIsHeldAtItsEnd) {
  for (const bool known : {false, true}) {
    SmallSource source(4, known, /*bad=*/1);
    auto poses = poses_along_x(4);
    ViewFrames frames(source, poses, nullptr, nullptr, slam::ObjectMap{}, known ? 2 : 100);
    ViewFrame f;
    std::vector<size_t> positions;
    while (frames.next(&f)) positions.push_back(f.position);
    EXPECT_EQ(positions, (std::vector<size_t>{0, 1, 2})) << known;  // frame 1 was bad: passed over
    EXPECT_EQ(frames.bad_frames(), 1);
    EXPECT_FALSE(frames.next(&f));  // stays ended
    EXPECT_FALSE(frames.looping());
  }
}

TEST(ViewFrames, PrepareRunsTheFirstPassThenTheFramesLoopFromMemory) {
  SmallSource source(4, true, /*bad=*/2);
  auto poses = poses_along_x(4);
  ViewFrames frames(source, poses, nullptr, nullptr, slam::ObjectMap{}, 10);
  std::vector<size_t> progressed;
  ASSERT_TRUE(frames.prepare([&](const ViewFrame& f) {
    EXPECT_FALSE(f.cached);
    EXPECT_EQ(f.loop, 1);
    progressed.push_back(f.position);
  }));
  EXPECT_EQ(progressed, (std::vector<size_t>{0, 1, 2}));  // the bad frame passed over
  EXPECT_EQ(frames.bad_frames(), 1);
  ViewFrame f;
  for (size_t k = 0; k < 6; ++k) {  // the window's frames: from memory, from the first on
    ASSERT_TRUE(frames.next(&f)) << k;
    EXPECT_TRUE(f.cached) << k;
    EXPECT_EQ(f.position, k % 3) << k;
    EXPECT_EQ(f.loop, static_cast<int>(k / 3) + 2) << k;
    ASSERT_TRUE(f.T_world_camera) << k;
    const size_t source_index = std::vector<size_t>{0, 1, 3}[k % 3];  // frame 2 was bad
    EXPECT_NEAR(f.T_world_camera->translation().x(), 0.01 * static_cast<double>(source_index), 1e-12) << k;
    EXPECT_EQ(f.frame.bgr.at<cv::Vec3b>(0, 0)[0], source_index) << k;
  }
}

TEST(ViewFrames, PrepareRefusesASourceThatCannotBeKeptAndReadsNothing) {
  for (const bool known : {false, true}) {
    SmallSource source(4, known);
    auto poses = poses_along_x(4);
    ViewFrames frames(source, poses, nullptr, nullptr, slam::ObjectMap{}, known ? 2 : 100);
    int calls = 0;
    EXPECT_FALSE(frames.prepare([&](const ViewFrame&) { ++calls; })) << known;
    EXPECT_EQ(calls, 0);
    ViewFrame f;
    ASSERT_TRUE(frames.next(&f));  // the source is still at its start
    EXPECT_EQ(f.position, 0u);
    EXPECT_FALSE(f.cached);
  }
}

}  // namespace
}  // namespace activemap::app::view
