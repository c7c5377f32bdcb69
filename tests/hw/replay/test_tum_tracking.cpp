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
  EXPECT_LT(e.ate_rmse_m, 0.01);  // the full 30 frames: see docs/tracking.md
}
