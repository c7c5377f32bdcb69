#pragma once
// Relocalisation after tracking loss: the frame's descriptors against every keyframe's
// map-point features (brute force, ratio test), PnP-RANSAC per keyframe, best inlier count.
#include <optional>

#include "activemap/slam/tracking/local_map.hpp"
#include "activemap/slam/tracking/pnp_ransac.hpp"

namespace activemap::slam::tracking {

struct RelocaliseOptions {
  int min_inliers = 25;
  int max_keyframes = 30;   // the most recent ones
  double ratio = 0.8;
  PnpOptions pnp;
};

struct Relocalisation {
  Isometry3 T_world_camera;
  uint64_t keyframe_id = 0;
  int inliers = 0;
};

std::optional<Relocalisation> relocalise(const FrameFeatures& f, const PinholeCamera& K, const LocalMap& map,
                                         const RelocaliseOptions& options = {});

}  // namespace activemap::slam::tracking
