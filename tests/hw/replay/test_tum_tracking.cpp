// A few real TUM frames through the tracker (skipped when ../shared/data is absent).
#include <gtest/gtest.h>

#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/slam/tracking/tracker.hpp"

using namespace activemap;

TEST(TumTracking, FirstFramesOfFr1XyzAreAccurate) {
  const auto dir = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd" / "tum_fr1_xyz_37f";
  if (!std::filesystem::exists(dir / "associations.txt")) GTEST_SKIP() << "no TUM data at " << dir;
  hw::replay::TumReaderOptions o;
  o.intrinsics = hw::replay::intrinsics_from_option("fr1", nullptr);
  o.max_frames = 8;
  std::string err;
  auto reader = hw::replay::TumFolderReader::open(dir, o, &err);
  ASSERT_TRUE(reader) << err;
  slam::tracking::Tracker tracker;
  std::vector<slam::eval::StampedPose> est;
  for (size_t i = 0; i < reader->size(); ++i) {
    auto f = reader->read(i, &err);
    ASSERT_TRUE(f) << err;
    const auto r = tracker.track(*f);
    EXPECT_NE(r.state, slam::tracking::TrackingState::kLost) << i;
  }
  const auto poses = tracker.final_poses();
  for (size_t i = 0; i < poses.size(); ++i) est.push_back({tracker.records()[i].timestamp, poses[i]});
  const auto e = slam::eval::trajectory_errors(slam::eval::associate(est, reader->groundtruth()));
  EXPECT_EQ(e.pairs, 8);
  EXPECT_LT(e.ate_rmse_m, 0.01);  // the whole excerpt: see the test below and docs/tracking.md
}

namespace {
// ATE RMSE (SE(3)-aligned) of the default tracker over a whole TUM excerpt.
double tum_ate(const std::string& name, int* frames) {
  const auto dir = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd" / name;
  hw::replay::TumReaderOptions o;
  o.intrinsics = hw::replay::intrinsics_from_option("fr1", nullptr);
  std::string err;
  auto reader = hw::replay::TumFolderReader::open(dir, o, &err);
  EXPECT_TRUE(reader) << err;
  if (!reader) return 1.0;
  slam::tracking::Tracker tracker;
  for (size_t i = 0; i < reader->size(); ++i) {
    auto f = reader->read(i, &err);
    EXPECT_TRUE(f) << err;
    if (f) tracker.track(*f);
  }
  std::vector<slam::eval::StampedPose> est;
  const auto poses = tracker.final_poses();
  for (size_t i = 0; i < poses.size(); ++i) est.push_back({tracker.records()[i].timestamp, poses[i]});
  const auto e = slam::eval::trajectory_errors(slam::eval::associate(est, reader->groundtruth()));
  *frames = e.pairs;
  return e.ate_rmse_m;
}
}  // namespace

// Issue 4's bars on the whole excerpts (docs/tracking.md has the figures).
TEST(TumTracking, WholeFr1XyzAndDeskMeetTheIssue4Bars) {
  const auto data = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd";
  if (!std::filesystem::exists(data / "tum_fr1_xyz_37f" / "rgb.txt") ||
      !std::filesystem::exists(data / "tum_fr1_desk_9f" / "rgb.txt"))
    GTEST_SKIP() << "no TUM data at " << data;
  int n = 0;
  EXPECT_LE(tum_ate("tum_fr1_xyz_37f", &n), 0.0045);
  EXPECT_GE(n, 36);
  EXPECT_LE(tum_ate("tum_fr1_desk_9f", &n), 0.0040);
  EXPECT_GE(n, 9);
}
