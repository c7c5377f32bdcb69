// The mapping and tracking sessions over frame sources: the simulated desk's init views
// with ground-truth poses map its objects from the four view frames alone (the others are
// skipped unrendered), a bad frame is passed over, and the tracker sees every frame.
#include <gtest/gtest.h>

#include <limits>

#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/mapping_session.hpp"
#include "activemap/pipeline/sim/scene_evaluation.hpp"
#include "activemap/pipeline/tracking_session.hpp"
#include "counting_source.hpp"

namespace activemap::pipeline {
namespace {

struct InitViews {
  hw::sim::Scene scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) /
                                                      "assets/scenes/default.yaml");
  hw::replay::SimSequence seq{scene, [] {
                                hw::replay::SimSequenceOptions o;
                                o.path = "init";
                                return o;
                              }()};
  std::vector<slam::eval::StampedPose> truth() const {
    std::vector<slam::eval::StampedPose> t;
    for (size_t i = 0; i < seq.frames(); ++i) t.push_back({seq.timestamp(i), seq.path()[i]});
    return t;
  }
  sim::SceneEvaluation evaluation{scene, [this](const slam::RgbdFrame& f) -> std::optional<slam::Isometry3> {
                                    return seq.path().at(f.index);
                                  }};
  MappingOptions options() const {
    MappingOptions m;
    m.map_every = 20;  // the four views: frames 0, 20, 40, 60 of 61
    m.map.up_world = Eigen::Vector3d::UnitZ();
    return m;
  }
};

TEST(MappingSession, GroundTruthInitViewsMapTheDeskFromTheFourViewFramesAlone) {
  InitViews v;
  ASSERT_EQ(v.seq.frames(), 61u);
  test::CountingSource frames(v.seq);
  auto poses = TrajectoryPoses::make(v.truth());
  ASSERT_TRUE(poses) << poses.why();
  auto detections = hw::replay::make_frame_detections();
  MappingSession session(frames, *poses, *detections, *default_shape_table(), v.options(), &v.evaluation);
  const MappingResult r = session.run();
  EXPECT_EQ(r.frames, 61);
  EXPECT_EQ(frames.nexts, 4) << "only the view frames are rendered";
  EXPECT_EQ(frames.skips, 57 + 1) << "the others are skipped, and the end found by a skip";
  EXPECT_EQ(r.mapped_frames, 4);
  ASSERT_EQ(r.pose_errors_m.size(), 4u);
  for (double e : r.pose_errors_m) EXPECT_EQ(e, 0.0);
  const auto metrics = v.evaluation.score(r.map);
  ASSERT_TRUE(metrics);
  EXPECT_GE(metrics->matched, 4) << "most of the six objects are in the map";
  EXPECT_GT(metrics->mean_iou3d, 0.5);
  EXPECT_FALSE(session.step()) << "a session at its end stays there";
}

TEST(MappingSession, ABadFrameIsPassedOverAndTheTrackerSeesEveryFrame) {
  InitViews v;
  test::CountingSource frames(v.seq, {20});
  TrackedPoses poses;
  auto detections = hw::replay::make_frame_detections();
  MappingSession session(frames, poses, *detections, *default_shape_table(), v.options(), &v.evaluation);
  const MappingResult r = session.run();
  EXPECT_EQ(frames.skips, 0) << "a tracker needs every frame";
  EXPECT_EQ(frames.nexts, 62);
  EXPECT_EQ(r.bad_frames, 1);
  EXPECT_EQ(r.mapped_frames, 3);
  ASSERT_EQ(r.pose_errors_m.size(), 3u);
  for (double e : r.pose_errors_m) EXPECT_LT(e, 0.01) << "tracked with the arm prior";
}

// A frame with 16-bit millimetre depth (a camera driver's, unconverted) is not read as
// metres: it is a bad frame that says so, and the map is made of the other three views.
TEST(MappingSession, AFrameTheSessionsCannotUseIsABadFrameNotACrash) {
  InitViews v;
  test::CountingSource frames(v.seq, {}, {40});
  auto poses = TrajectoryPoses::make(v.truth());
  ASSERT_TRUE(poses);
  auto detections = hw::replay::make_frame_detections();
  auto session = MappingSession::create(frames, *poses, *detections, *default_shape_table(), v.options(), &v.evaluation);
  ASSERT_TRUE(session) << session.why();
  const MappingResult r = (*session)->run();
  EXPECT_EQ(r.bad_frames, 1);
  EXPECT_EQ(r.mapped_frames, 3);
  MappingOptions bad = v.options();
  bad.max_frames = -2;
  auto refused = MappingSession::create(frames, *poses, *detections, *default_shape_table(), bad);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.status().kind(), ErrorKind::kBadInput);
}

TEST(CheckFrame, NamesWhatIsWrongWithAFrame) {
  slam::RgbdFrame f;
  f.index = 7;
  EXPECT_NE(hw::check_frame(f).why().find("frame 7: the colour image"), std::string::npos);
  f.bgr = cv::Mat(4, 6, CV_8UC3, cv::Scalar(0, 0, 0));
  f.depth = cv::Mat(4, 6, CV_16U, cv::Scalar(500));
  EXPECT_NE(hw::check_frame(f).why().find("16-bit"), std::string::npos);
  f.depth = cv::Mat(3, 6, CV_32F, cv::Scalar(0.5f));
  EXPECT_NE(hw::check_frame(f).why().find("registered"), std::string::npos);
  f.depth = cv::Mat(4, 6, CV_32F, cv::Scalar(0.5f));
  EXPECT_TRUE(hw::check_frame(f).ok());
  f.K.fx = 0.0;
  EXPECT_FALSE(hw::check_frame(f).ok());
  f.K.fx = 500.0;
  f.timestamp = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(hw::check_frame(f).ok());
  f.timestamp = 1.0;
  f.prior = slam::OdometryPrior{};
  f.prior->covariance(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_NE(hw::check_frame(f).why().find("prior"), std::string::npos);
}

TEST(TrackingSession, LogsEveryFrameAndKeepsTheTruthBesideTheEstimate) {
  InitViews v;
  ArmPoses poses;
  TrackingSession session(v.seq, poses, &v.evaluation);
  session.run();
  ASSERT_EQ(session.log().size(), 61u);
  EXPECT_EQ(session.truth().size(), 61u);
  const auto traj = session.trajectory();
  ASSERT_EQ(traj.size(), 61u) << "the arm reaches every pose of the init path";
  double worst = 0.0;
  for (size_t i = 0; i < traj.size(); ++i)
    worst = std::max(worst, (traj[i].T.translation() - session.truth()[i].T.translation()).norm());
  EXPECT_GT(worst, 0.0) << "FK of noisy encoders is not the truth";
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(session.log()[0].state, "arm");
}

TEST(MappingSession, InvalidOptionsAreRefused) {
  MappingOptions m;
  m.map_every = -1;
  std::string why;
  EXPECT_FALSE(m.validate(&why));
  m.map_every = 0;
  m.map.up_world = Eigen::Vector3d::Zero();
  EXPECT_FALSE(m.validate(&why));
  EXPECT_NE(why.find("up_world"), std::string::npos);
}

}  // namespace
}  // namespace activemap::pipeline
