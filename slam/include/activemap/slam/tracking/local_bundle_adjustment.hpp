#pragma once
// Local bundle adjustment (Ceres) over a sliding window of keyframes and the points they
// see: reprojection + depth residuals (Huber), keyframe priors when present, the depth
// alignment's relative pose of keyframes placed by it (Keyframe::depth_link); keyframes
// outside the window that see those points are held fixed, and so is the oldest window
// keyframe when nothing else anchors the gauge. Runs synchronously, under a time budget.
#include <cstddef>

#include "activemap/slam/tracking/cost_functions.hpp"
#include "activemap/slam/tracking/local_map.hpp"

namespace activemap::slam::tracking {

struct LocalBaOptions {
  size_t window = 6;             // keyframes optimised
  int max_iterations = 8;
  // Wall-clock cap (s) for live use; 0 (default): the iteration cap alone decides, so the
  // same input gives the same map on any machine and load (a wall-clock cap made the
  // exploration bench differ between a loaded and an idle run).
  double time_budget_s = 0.0;
  double chi2_2dof = 5.991, chi2_3dof = 7.815;
  DepthNoise depth_noise;
  bool use_priors = true;
  bool use_depth_links = true;     // RelativePoseCost for keyframes with a depth_link
  bool fix_first_keyframe = true;  // the map's first keyframe never moves (the world anchor)
};

struct LocalBaReport {
  int keyframes = 0, fixed_keyframes = 0, points = 0, residuals = 0;
  int outliers_removed = 0;
  int depth_links = 0;            // relative-pose terms from the depth alignment
  double initial_cost = 0.0, final_cost = 0.0;
  double ms = 0.0;
};

LocalBaReport run_local_ba(LocalMap& map, const LocalBaOptions& options = {});

}  // namespace activemap::slam::tracking
