#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "activemap/pipeline/pose_source.hpp"

namespace activemap::pipeline {

namespace {
bool finite_pose(const slam::Isometry3& T) { return T.matrix().allFinite(); }
}  // namespace

bool TrackedPoseOptions::validate(std::string* why) const {
  if (restart_after_lost < 0) {
    *why = "restart_after_lost must be >= 0 (0: never)";
    return false;
  }
  return true;
}

TrackedPoses::TrackedPoses(TrackedPoseOptions options)
    : options_(std::move(options)), tracker_(std::make_unique<slam::tracking::Tracker>(options_.tracker)) {}

PoseEstimate TrackedPoses::estimate(const slam::RgbdFrame& frame) {
  using slam::tracking::TrackingState;
  if (options_.restart_after_lost > 0 && lost_in_a_row_ >= options_.restart_after_lost && frame.prior) {
    // Lost for good: a fresh map from this frame, anchored at its prior (the world frame
    // stays the prior's, e.g. the arm base frame).
    spdlog::warn("frame {}: tracking lost for {} frames: restarting the tracker from the frame's prior", frame.index,
                 lost_in_a_row_);
    tracker_ = std::make_unique<slam::tracking::Tracker>(options_.tracker);
    lost_in_a_row_ = 0;
    ++restarts_;
  }
  const slam::tracking::TrackResult r = tracker_->track(frame);
  spdlog::debug("frame {}: tracking {}, {} features, {} inliers, {:.1f} ms, BA {:.1f} ms{}", frame.index,
                slam::tracking::state_name(r.state), r.features, r.inliers, r.track_ms, r.ba_ms,
                r.keyframe ? ", keyframe" : "");
  lost_in_a_row_ = (r.state == TrackingState::kLost || r.state == TrackingState::kLostPrior) ? lost_in_a_row_ + 1 : 0;
  PoseEstimate e;
  e.state = slam::tracking::state_name(r.state);
  e.T_world_camera = r.T_world_camera;
  e.keyframe = r.keyframe;
  e.usable = r.state != TrackingState::kLost && r.state != TrackingState::kSkipped;
  if (!e.usable) e.why = "tracking " + e.state + (r.note.empty() ? "" : ": " + r.note);
  const slam::tracking::Tracker* tracker = tracker_.get();
  e.lines = [tracker] { return &tracker->last_lines(); };
  e.track = r;
  return e;
}

std::optional<std::vector<slam::eval::StampedPose>> TrackedPoses::final_trajectory() const {
  std::vector<slam::eval::StampedPose> out;
  const auto poses = tracker_->final_poses();
  const auto& records = tracker_->records();
  for (size_t i = 0; i < poses.size() && i < records.size(); ++i) {
    // Frames skipped before the map started have no pose at all.
    if (records[i].state == slam::tracking::TrackingState::kSkipped && tracker_->map().empty()) continue;
    out.push_back({records[i].timestamp, poses[i]});
  }
  return out;
}

bool TrajectoryPoseOptions::validate(std::string* why) const {
  if (!(max_gap_s > 0.0) || !std::isfinite(max_gap_s)) {
    *why = "max_gap_s must be a finite number > 0";
    return false;
  }
  return keyframes.validate(why);
}

Result<TrajectoryPoses> TrajectoryPoses::make(std::vector<slam::eval::StampedPose> poses, std::string name,
                                              TrajectoryPoseOptions options) {
  std::string why;
  if (!options.validate(&why)) return Status::bad_input(name + " poses: " + why);
  if (poses.empty()) return Status::bad_input(name + " poses: the trajectory is empty");
  for (const auto& p : poses)
    if (!std::isfinite(p.t) || !finite_pose(p.T))
      return Status::bad_input(name + " poses: a non-finite pose or time in the trajectory");
  std::stable_sort(poses.begin(), poses.end(),
                   [](const slam::eval::StampedPose& a, const slam::eval::StampedPose& b) { return a.t < b.t; });
  return TrajectoryPoses(std::move(poses), std::move(name), options);
}

TrajectoryPoses::TrajectoryPoses(std::vector<slam::eval::StampedPose> poses, std::string name,
                                 TrajectoryPoseOptions options)
    : poses_(std::move(poses)), name_(std::move(name)), options_(options), gate_(options.keyframes) {}

PoseEstimate TrajectoryPoses::estimate(const slam::RgbdFrame& frame) {
  PoseEstimate e;
  e.state = name_;
  const auto T = slam::eval::interpolate_pose(poses_, frame.timestamp, options_.max_gap_s);
  if (!T) {
    e.state = "no pose";
    char buf[160];
    std::snprintf(buf, sizeof buf, "t %.6f s is outside the %s trajectory (%.6f..%.6f s) or in a gap over %.3f s",
                  frame.timestamp, name_.c_str(), poses_.front().t, poses_.back().t, options_.max_gap_s);
    e.why = buf;
    return e;
  }
  e.usable = true;
  e.T_world_camera = *T;
  e.keyframe = gate_.admit(*T);
  return e;
}

PoseEstimate ArmPoses::estimate(const slam::RgbdFrame& frame) {
  PoseEstimate e;
  e.state = "arm";
  if (!frame.prior || !finite_pose(frame.prior->T_world_camera)) {
    e.state = "no pose";
    e.why = frame.prior ? "the arm's FK pose is not finite" : "the frame carries no arm pose (no FK prior)";
    return e;
  }
  e.usable = true;
  e.T_world_camera = frame.prior->T_world_camera;
  e.keyframe = gate_.admit(e.T_world_camera);
  return e;
}

}  // namespace activemap::pipeline
