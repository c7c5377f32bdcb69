#pragma once
// When a tracked frame becomes a keyframe: enough motion since the last keyframe, too few
// of the map's points still tracked, too little of the last keyframe's depth still
// overlapping (a frame held by the depth alignment), or too long without one.
#include <cstdint>

#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::tracking {

struct KeyframeOptions {
  double max_translation_m = 0.05;   // from the last keyframe
  double max_rotation_rad = 0.17;    // about 10 deg
  double min_tracked_ratio = 0.6;    // tracked inliers / inliers of the last keyframe
  int max_frames = 15;               // frames since the last keyframe
  int min_inliers = 30;              // a frame tracked with fewer is never a keyframe (unless depth-tracked)
  double min_depth_overlap = 0.7;    // depth-tracked: pairs / points with a normal; below this, a keyframe
};

struct KeyframeQuery {
  Isometry3 T_world_camera;
  Isometry3 T_world_last_keyframe;
  int inliers = 0;
  int last_keyframe_points = 0;      // map points the last keyframe observes
  int frames_since_keyframe = 0;
  bool depth_tracked = false;        // the pose came from the depth alignment (few feature inliers)
  double depth_overlap = 1.0;        // its inlier fraction against the last keyframe
};

bool need_keyframe(const KeyframeQuery& q, const KeyframeOptions& options = {});

}  // namespace activemap::slam::tracking
