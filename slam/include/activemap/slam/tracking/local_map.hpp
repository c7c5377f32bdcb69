#pragma once
// The point map and keyframes of the tracker. Map points live in the world frame; every
// keyframe keeps its features (for relocalisation) and which of them observe which point.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <unordered_map>
#include <vector>

#include "activemap/slam/frames/frame_features.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/tracking/depth_pyramid.hpp"

namespace activemap::slam::tracking {

struct MapPoint {
  uint64_t id = 0;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();  // m
  cv::Mat descriptor;    // 1x32 CV_8U, the latest matched observation's
  cv::Vec3b colour{0, 0, 0};  // BGR
  int visible = 0;       // times it projected inside a tracked frame
  int found = 0;         // times it was an inlier there
  int keyframe_observations = 0;
  uint64_t first_keyframe = 0;
};

struct Observation {
  uint64_t point_id = 0;
  int keypoint = 0;            // index into the keyframe's features
  Eigen::Vector2d uv;          // undistorted pixel, px
  double depth = 0.0;          // m, 0 = none
};

struct Keyframe {
  uint64_t id = 0;
  uint64_t frame_index = 0;
  double timestamp = 0.0;
  Isometry3 T_world_camera = Isometry3::Identity();
  PinholeCamera K;
  std::optional<OdometryPrior> prior;
  FrameFeatures features;
  std::vector<int64_t> point_of_keypoint;  // map point id per keypoint, -1 = none
  std::vector<Observation> observations;
  // The depth image as geometry (dense tracking against this keyframe); dropped from old
  // keyframes to bound memory (TrackerOptions::depth.keep_keyframes).
  std::shared_ptr<const DepthPyramid> depth;
  // A keyframe placed by the depth alignment (few feature inliers): its pose relative to
  // the keyframe it was aligned to, with the alignment's information, a term of the local BA.
  struct DepthLink {
    size_t reference = 0;  // index into LocalMap::keyframes()
    Isometry3 T_reference_keyframe = Isometry3::Identity();
    Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();  // RelativePoseCost's
  };
  std::optional<DepthLink> depth_link;
};

class LocalMap {
 public:
  uint64_t add_point(const Eigen::Vector3d& p_world, const cv::Mat& descriptor, cv::Vec3b colour,
                     uint64_t keyframe_id);
  Keyframe& add_keyframe(Keyframe kf);  // assigns kf.id
  void add_observation(Keyframe& kf, uint64_t point_id, int keypoint);
  // Removes a point and every keyframe observation of it.
  void remove_point(uint64_t point_id);

  MapPoint* point(uint64_t id);
  const std::unordered_map<uint64_t, MapPoint>& points() const { return points_; }
  std::unordered_map<uint64_t, MapPoint>& points() { return points_; }
  std::vector<Keyframe>& keyframes() { return keyframes_; }
  const std::vector<Keyframe>& keyframes() const { return keyframes_; }
  bool empty() const { return keyframes_.empty(); }

  // The last n keyframes' indices into keyframes(), oldest first.
  std::vector<size_t> window(size_t n) const;
  // Ids of the points seen by these keyframes, ascending (deterministic order).
  std::vector<uint64_t> points_seen_by(const std::vector<size_t>& keyframe_indices) const;

 private:
  std::unordered_map<uint64_t, MapPoint> points_;
  std::vector<Keyframe> keyframes_;
  uint64_t next_point_ = 0;
};

}  // namespace activemap::slam::tracking
