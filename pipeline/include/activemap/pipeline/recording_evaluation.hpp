#pragma once
// pipeline::RecordingEvaluation: the pipeline::Evaluation of a recording with ground truth
// (not the simulator's): the true objects of a truth file (pipeline/truth_objects.hpp) and
// the recording's ground-truth trajectory (a TUM folder's groundtruth.txt), both in the
// truth frame. Any recorded input that has a ground-truth trajectory can use it.
//
// The map's world is the truth frame when the map was made with the ground-truth poses
// (TrajectoryAlignment::none()); with tracked poses it is the tracker's (the first
// camera's), and set_alignment(align_to_truth(tracked, groundtruth)) gives the SE(3)
// transform that the trajectory's ATE uses (slam/eval/trajectory_metrics.hpp): score()
// moves the map's objects by it before matching them (same class, within 10 cm, as the
// simulator's evaluation) and scoring them (SPEC 6).
#include <optional>
#include <string>
#include <vector>

#include "activemap/pipeline/evaluation.hpp"
#include "activemap/pipeline/truth_objects.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"

namespace activemap::pipeline {

// An estimate whose centre is farther than this from a true object of its class is not
// that object (the simulator's gate, pipeline/sim/scene_evaluation.hpp).
inline constexpr double kTruthMatchGate_m = 0.10;

// How the map's world was put into the truth frame.
struct TrajectoryAlignment {
  bool aligned = false;                    // false: none, the map's world is the truth frame
  std::string poses_name = "groundtruth";  // the poses the map was made with
  int pairs = 0;                           // estimated poses paired with a ground-truth pose
  slam::Isometry3 T_truth_world = slam::Isometry3::Identity();
  double ate_rmse_m = 0.0;  // of the paired poses after the alignment

  static TrajectoryAlignment none(std::string poses_name = "groundtruth");
  // "se3 from 37 tracked poses (ATE rmse 8.1 mm)" or "none (groundtruth poses)".
  std::string describe() const;
};

// The rigid transform of `estimate` (the map's world) onto `groundtruth` from the poses at
// the same times (truth interpolated, at most max_gap_s away). A failure when fewer than 3
// poses pair up or they are collinear.
Result<TrajectoryAlignment> align_to_truth(const std::vector<slam::eval::StampedPose>& estimate,
                                           const std::vector<slam::eval::StampedPose>& groundtruth,
                                           const std::string& poses_name, double max_gap_s = 0.05);

class RecordingEvaluation final : public Evaluation {
 public:
  // `groundtruth` may be empty (no true poses; then only TrajectoryAlignment::none()
  // applies). Starts with no alignment: set one before score().
  RecordingEvaluation(TruthObjects truth, std::vector<slam::eval::StampedPose> groundtruth,
                      std::string source_name);

  std::string name() const override;
  // The ground-truth pose at the frame's time in the map's world (T_world_truth T_truth_camera);
  // nullopt before an alignment is set or where the trajectory has no pose.
  std::optional<slam::Isometry3> truth_T_world_camera(const slam::RgbdFrame& frame) const override;
  // The map's objects moved into the truth frame, matched and scored; nullopt before an
  // alignment is set.
  std::optional<slam::eval::SceneObjectMetrics> score(const slam::ObjectMap& map) const override;

  void set_alignment(TrajectoryAlignment alignment) { alignment_ = std::move(alignment); }
  const std::optional<TrajectoryAlignment>& alignment() const { return alignment_; }
  const TruthObjects& truth() const { return truth_; }
  const std::vector<slam::eval::StampedPose>& groundtruth() const { return groundtruth_; }

 private:
  TruthObjects truth_;
  std::vector<slam::eval::StampedPose> groundtruth_;  // sorted by time
  std::string source_name_;
  std::optional<TrajectoryAlignment> alignment_;
};

}  // namespace activemap::pipeline
