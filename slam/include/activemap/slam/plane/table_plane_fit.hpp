#pragma once
// The table plane (SPEC 2.3): RANSAC with PCL's sample consensus (plane model constrained
// to be within `max_tilt_deg` of the expected up direction, 5 mm threshold), then a
// least-squares refinement on the inliers. The normal is oriented along `up_hint`.
// PCL's sample consensus is deterministic (its fixed seed 12345).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam {

struct TablePlaneFitOptions {
  double threshold_m = 0.005;
  int max_iterations = 1000;
  Eigen::Vector3d up_hint = Eigen::Vector3d::UnitZ();  // expected normal direction
  double max_tilt_deg = 30.0;                          // allowed angle to up_hint
  int min_inliers = 50;
};

struct TablePlaneFit {
  bool ok = false;
  TablePlane plane;
  std::vector<int> inliers;  // indices into the input
  double rms_m = 0.0;        // of the inliers' distances after refinement
  std::string why;           // when !ok
};

// Non-finite points are ignored.
TablePlaneFit fit_table_plane(const std::vector<Eigen::Vector3d>& points, const TablePlaneFitOptions& options = {});

}  // namespace activemap::slam
