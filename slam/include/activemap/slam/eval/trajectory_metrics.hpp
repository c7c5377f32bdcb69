#pragma once
// Trajectory accuracy: timestamp association, Horn/Umeyama SE(3) alignment, absolute
// trajectory error (aligned and unaligned) and relative pose error (Sturm et al. 2012).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::eval {

struct StampedPose {
  double t = 0.0;  // s
  Isometry3 T = Isometry3::Identity();  // T_world_camera
};

// Rigid (rotation + translation, no scale) transform T minimising sum |T src_i - dst_i|^2
// (Umeyama 1991 without scale). Needs >= 3 points, not all collinear; else nullopt.
std::optional<Isometry3> align_rigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst);

// The truth at time t: linear interpolation of position and slerp of rotation between the
// two samples around t when they are at most max_gap_s apart; nullopt outside. `truth`
// sorted by time.
std::optional<Isometry3> interpolate_pose(const std::vector<StampedPose>& truth, double t, double max_gap_s = 0.05);

struct TrajectoryPair {
  std::vector<StampedPose> estimate, truth;  // same size, same times (truth interpolated)
};
// Pairs each estimate with the interpolated truth; estimates without truth are dropped.
TrajectoryPair associate(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& truth,
                         double max_gap_s = 0.05);

struct TrajectoryErrors {
  int pairs = 0;
  double ate_rmse_m = 0.0;             // after SE(3) alignment
  double ate_mean_m = 0.0, ate_median_m = 0.0, ate_max_m = 0.0;
  double ate_unaligned_rmse_m = 0.0;   // no alignment (same world frame)
  double rpe_trans_rmse_m = 0.0;       // consecutive pairs
  double rpe_rot_rmse_rad = 0.0;
  Isometry3 T_truth_estimate = Isometry3::Identity();  // the alignment
};
// Errors of a paired trajectory (see associate). Fewer than 3 pairs: alignment identity.
TrajectoryErrors trajectory_errors(const TrajectoryPair& p);

}  // namespace activemap::slam::eval
