#pragma once
// RGB-D camera tracking (SPEC 2.1): ORB + depth per frame, frame-to-local-map matching
// (projection-guided, brute force as fallback), PnP-RANSAC for the initial pose, Ceres
// pose refinement (reprojection + depth, Huber, the odometry prior weighted by its
// covariance), keyframes, local bundle adjustment per keyframe under a time budget,
// loss detection, relocalisation against keyframes and the prior as fallback. Where the
// features are few (a textureless scene), dense point-to-plane ICP of the depth image
// against the last keyframe's depth holds the pose: its result joins the refinement as a
// Gaussian term, a keyframe it places keeps the measured relative pose in the local BA, and
// a lost frame is relocalised on geometry too (docs/tracking.md, "Depth").
// Poses are T_world_camera. The first frame's pose is its prior when it has one (the arm
// base frame), else the identity.
#include <cstdint>
#include <memory>
#include <utility>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/frames/feature_builder.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/tracking/depth_icp.hpp"
#include "activemap/slam/tracking/depth_pyramid.hpp"
#include "activemap/slam/tracking/feature_matcher.hpp"
#include "activemap/slam/tracking/keyframe_selector.hpp"
#include "activemap/slam/tracking/local_bundle_adjustment.hpp"
#include "activemap/slam/tracking/local_map.hpp"
#include "activemap/slam/tracking/pnp_ransac.hpp"
#include "activemap/slam/tracking/pose_refiner.hpp"
#include "activemap/slam/tracking/relocaliser.hpp"

namespace activemap::slam::tracking {

enum class TrackingState {
  kInitialised,   // first frame: the map starts here
  kTracking,      // tracked against the local map
  kRelocalised,   // lost before, found again against a keyframe
  kLostPrior,     // too few inliers: the pose is the odometry prior
  kLost,          // too few inliers and no prior: constant-velocity guess
  kSkipped,       // unusable frame (no image or no depth): nothing done
};
const char* state_name(TrackingState s);

struct DepthTrackingOptions {
  bool enabled = true;
  DepthPyramidOptions pyramid;
  DepthIcpOptions icp;
  // The depth alignment against the last keyframe joins the refinement when the feature
  // inliers are fewer than these (a textured view has hundreds: TUM fr1 at least 454; the
  // features then decide alone, as without depth; the textureless desk has 30-210, corners on
  // object silhouettes whose bias the depth corrects). With an odometry prior (the arm) the
  // prior holds the pose too: only where the features alone would lose the frame.
  int fuse_below_inliers_without_prior = 300;
  int fuse_below_inliers = 20;  // with an odometry prior: when the features alone would lose the frame
  size_t keep_keyframes = 30;        // the latest keyframes keep their depth pyramids (memory bound)
  size_t relocalise_keyframes = 8;   // the latest keyframes tried on geometry when lost
};

struct TrackerOptions {
  FeatureOptions features;
  MatchOptions matching;
  PnpOptions pnp;
  RefineOptions refine;
  KeyframeOptions keyframes;
  LocalBaOptions ba;
  RelocaliseOptions relocalise;
  DepthTrackingOptions depth;
  size_t local_window = 8;      // keyframes whose points form the local map
  int min_inliers = 20;         // fewer after refinement: lost
  int min_init_points = 50;     // points with depth needed to start the map
  bool use_prior = true;        // priors weight the refinement and replace lost poses
  bool local_ba = true;
  int max_new_points = 400;     // per keyframe
  // Constant-velocity motion prior in the refinement when a frame has no odometry prior:
  // the predicted pose with these standard deviations (0 = off). Damps single blurred frames.
  double motion_prior_sigma_m = 0.0;      // m
  double motion_prior_sigma_rad = 0.0;    // rad
  bool compensate_depth_time = true;  // move depth to the colour image's time (constant velocity)
  // Keypoints of a rolling-shutter frame (RgbdFrame::rolling_shutter_s > 0) moved to the
  // first row's time (compensate_rolling_shutter), with the motion from the last frame.
  bool compensate_rolling_shutter = true;
  // final_poses(): every tracked non-keyframe is refined again (motion only, same residuals)
  // against its inlier points as the local BA has left them, starting from its pose
  // relative to its reference keyframe. Off: that relative pose alone.
  bool refine_final_poses = true;
  uint64_t seed = 1;            // RANSAC seeds derive from this and the frame index
};

struct TrackResult {
  TrackingState state = TrackingState::kSkipped;
  Isometry3 T_world_camera = Isometry3::Identity();
  int features = 0, matches = 0, inliers = 0;
  bool keyframe = false;
  bool depth_tracked = false;   // the depth alignment took part in the pose
  int depth_pairs = 0;          // its point-to-plane pairs at the finest level (0: not run or failed)
  double track_ms = 0.0;        // features + matching + pose (BA excluded), wall clock
  double track_cpu_ms = 0.0;    // the same span in the calling thread's CPU time (robust to a loaded machine)
  double ba_ms = 0.0;           // local BA run after this frame (0 if none)
  std::string note;             // why a frame was skipped or lost
};

// Every frame's pose as finally known: relative to its reference keyframe, so that later
// bundle adjustment of that keyframe moves it too.
struct FrameObservation {     // one inlier of a tracked frame: the map point and its measurement
  uint64_t point_id = 0;
  Eigen::Vector2d uv;          // undistorted px
  double depth = 0.0;          // m, 0 = none
  double sigma_px = 1.0;
};

struct FrameRecord {
  double timestamp = 0.0;
  uint64_t index = 0;
  TrackingState state = TrackingState::kSkipped;
  int64_t reference_keyframe = -1;            // index into map().keyframes(), -1: absolute
  Isometry3 T_ref_camera = Isometry3::Identity();  // T_keyframe_camera, or T_world_camera when absolute
  bool keyframe = false;
  std::vector<FrameObservation> observations;      // inliers (tracked non-keyframes)
  std::optional<OdometryPrior> prior;              // used in the refinement when use_prior
};

class Tracker {
 public:
  explicit Tracker(TrackerOptions options = {});
  TrackResult track(const RgbdFrame& frame);

  const LocalMap& map() const { return map_; }
  // The last tracked frame's features; its `lines` stay empty: the tracker does not need
  // them, so it does not detect them (7 ms a frame, issue 18); last_lines() does, once, when
  // a consumer (the mapper, for the frames it maps) asks.
  const FrameFeatures& last_features() const { return last_features_; }
  // The line segments of the last frame whose features last_features() holds (undistorted,
  // FeatureBuilder::build_lines), detected on the first call after that frame; empty when
  // options().features.detect_lines is off. Valid until the next track().
  const std::vector<LineSegment2>& last_lines() const;
  const TrackerOptions& options() const { return options_; }
  const std::vector<FrameRecord>& records() const { return records_; }
  // T_world_camera of every record after the latest bundle adjustment.
  std::vector<Isometry3> final_poses() const;

 private:
  void start_map(const RgbdFrame& frame, const FrameFeatures& f, const Isometry3& T, TrackResult* r,
                 std::shared_ptr<const DepthPyramid> depth);
  Keyframe& insert_keyframe(const RgbdFrame& frame, const FrameFeatures& f, const Isometry3& T,
                            const std::vector<Match>& inlier_matches, std::shared_ptr<const DepthPyramid> depth);
  // Lost: the latest keyframes with depth, each tried from its own pose and the prediction.
  std::optional<std::pair<size_t, DepthIcpResult>> relocalise_on_depth(const DepthPyramid& current,
                                                                       const Isometry3& T_pred) const;
  void drop_old_depth();
  void keep_last(const RgbdFrame& frame, const FrameFeatures& f, const cv::Mat& gray);
  std::vector<MatchCandidate> local_candidates() const;
  Isometry3 predict(const RgbdFrame& frame) const;
  double velocity_scale(double dt) const;  // dt / (t_last - t_prev), 1 without timing
  void cull_points(uint64_t keyframe_id);
  void record(const RgbdFrame& frame, const TrackResult& r, const FrameFeatures* f = nullptr,
              const std::vector<Match>* inliers = nullptr);

  TrackerOptions options_;
  FeatureBuilder builder_;
  LocalMap map_;
  FrameFeatures last_features_;
  RgbdFrame last_frame_;   // the camera of last_features_' frame and its grey image,
  cv::Mat last_gray_;      // for last_lines()
  mutable std::optional<std::vector<LineSegment2>> last_lines_;
  bool have_last_ = false, have_prev_ = false, lost_ = false;
  Isometry3 T_last_ = Isometry3::Identity(), T_prev_ = Isometry3::Identity();
  double t_last_ = 0.0, t_prev_ = 0.0;  // s
  std::optional<OdometryPrior> last_prior_;
  int frames_since_keyframe_ = 0;
  int last_inliers_ = 0;  // of the last tracked frame (0 after a loss)
  bool first_keyframe_compensated_ = false;  // rolling shutter of the map's first keyframe
  std::vector<FrameRecord> records_;
};

}  // namespace activemap::slam::tracking
