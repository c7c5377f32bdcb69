#include "activemap/pipeline/recording_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "activemap/slam/eval/map_solids.hpp"

namespace activemap::pipeline {

TrajectoryAlignment TrajectoryAlignment::none(std::string poses_name) {
  TrajectoryAlignment a;
  a.poses_name = std::move(poses_name);
  return a;
}

std::string TrajectoryAlignment::describe() const {
  if (!aligned) return "none (" + poses_name + " poses)";
  char buf[160];
  std::snprintf(buf, sizeof buf, "se3 from %d %s poses (ATE rmse %.1f mm)", pairs,
                poses_name.c_str(), ate_rmse_m * 1e3);
  return buf;
}

Result<TrajectoryAlignment> align_to_truth(const std::vector<slam::eval::StampedPose>& estimate,
                                           const std::vector<slam::eval::StampedPose>& groundtruth,
                                           const std::string& poses_name, double max_gap_s) {
  std::vector<slam::eval::StampedPose> truth = groundtruth;
  std::sort(truth.begin(), truth.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  const slam::eval::TrajectoryPair pair = slam::eval::associate(estimate, truth, max_gap_s);
  const int n = static_cast<int>(pair.estimate.size());
  if (n < 3)
    return Status::failure(
        "cannot align the " + poses_name + " trajectory to the ground truth: " + std::to_string(n) +
        " of its " + std::to_string(estimate.size()) + " poses have a ground-truth pose within " +
        std::to_string(max_gap_s * 1e3).substr(0, 4) + " ms (3 needed)");
  std::vector<Eigen::Vector3d> src, dst;
  for (int i = 0; i < n; ++i) {
    src.push_back(pair.estimate[i].T.translation());
    dst.push_back(pair.truth[i].T.translation());
  }
  const auto T = slam::eval::align_rigid(src, dst);
  if (!T)
    return Status::failure("cannot align the " + poses_name +
                           " trajectory to the ground truth: its " + std::to_string(n) +
                           " paired positions are collinear");
  TrajectoryAlignment a;
  a.aligned = true;
  a.poses_name = poses_name;
  a.pairs = n;
  a.T_truth_world = *T;
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += (*T * src[i] - dst[i]).squaredNorm();
  a.ate_rmse_m = std::sqrt(s / n);
  return a;
}

RecordingEvaluation::RecordingEvaluation(TruthObjects truth,
                                         std::vector<slam::eval::StampedPose> groundtruth,
                                         std::string source_name)
    : truth_(std::move(truth)),
      groundtruth_(std::move(groundtruth)),
      source_name_(std::move(source_name)) {
  std::sort(groundtruth_.begin(), groundtruth_.end(),
            [](const auto& a, const auto& b) { return a.t < b.t; });
}

std::string RecordingEvaluation::name() const {
  return "the truth of " + truth_.file.filename().string() + " on " + source_name_;
}

std::optional<slam::Isometry3> RecordingEvaluation::truth_T_world_camera(
    const slam::RgbdFrame& frame) const {
  if (!alignment_ || groundtruth_.empty()) return std::nullopt;
  const auto T_truth_camera = slam::eval::interpolate_pose(groundtruth_, frame.timestamp);
  if (!T_truth_camera) return std::nullopt;
  return alignment_->T_truth_world.inverse() * *T_truth_camera;
}

std::optional<slam::eval::SceneObjectMetrics> RecordingEvaluation::score(
    const slam::ObjectMap& map) const {
  if (!alignment_) return std::nullopt;
  std::vector<slam::eval::ObjectSolid> estimated = slam::eval::map_solids(map);
  const slam::Isometry3& T = alignment_->T_truth_world;
  for (auto& s : estimated) {
    s.centre = T * s.centre;
    s.R_world_object = T.linear() * s.R_world_object;
  }
  slam::eval::ObjectMetricOptions mo;
  mo.max_match_distance = kTruthMatchGate_m;
  return slam::eval::evaluate_objects(estimated, truth_.solids, mo);
}

}  // namespace activemap::pipeline
