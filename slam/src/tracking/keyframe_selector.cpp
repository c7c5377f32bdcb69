#include "activemap/slam/tracking/keyframe_selector.hpp"

namespace activemap::slam::tracking {

bool need_keyframe(const KeyframeQuery& q, const KeyframeOptions& o) {
  if (q.inliers < o.min_inliers && !q.depth_tracked) return false;
  if (q.depth_tracked && q.depth_overlap < o.min_depth_overlap) return true;
  const Isometry3 d = q.T_world_last_keyframe.inverse() * q.T_world_camera;
  if (d.translation().norm() > o.max_translation_m) return true;
  if (Eigen::AngleAxisd(d.rotation()).angle() > o.max_rotation_rad) return true;
  if (q.last_keyframe_points > 0 && q.inliers < o.min_tracked_ratio * q.last_keyframe_points) return true;
  return q.frames_since_keyframe >= o.max_frames;
}

}  // namespace activemap::slam::tracking
