#include "activemap/pipeline/tracking_session.hpp"

#include <spdlog/spdlog.h>

#include "activemap/pipeline/timing.hpp"
#include "checked_next.hpp"

namespace activemap::pipeline {

TrackingSession::TrackingSession(hw::FrameSource& frames, PoseSource& poses, const Evaluation* evaluation)
    : frames_(frames), poses_(poses), evaluation_(evaluation) {}

bool TrackingSession::step() {
  const auto t0 = Clock::now();
  hw::FrameRead read = checked_next(frames_);
  frames_s_ += seconds_since(t0);
  if (read.kind == hw::FrameRead::Kind::kEnd) return false;
  if (read.kind == hw::FrameRead::Kind::kBad) {
    ++bad_frames_;
    spdlog::warn("frame {}: skipped: {}", read.index, read.why);
    return true;
  }
  const slam::RgbdFrame& f = read.frame;
  if (evaluation_)
    if (const auto T = evaluation_->truth_T_world_camera(f)) truth_.push_back({f.timestamp, *T});
  const PoseEstimate e = poses_.estimate(f);
  TrackedFrame line;
  line.timestamp = f.timestamp;
  line.index = f.index;
  line.state = e.state;
  line.keyframe = e.keyframe;
  line.usable = e.usable;
  line.note = e.usable ? "" : e.why;
  if (e.track) {
    line.features = e.track->features;
    line.matches = e.track->matches;
    line.inliers = e.track->inliers;
    line.track_ms = e.track->track_ms;
    line.ba_ms = e.track->ba_ms;
    line.track_cpu_ms = e.track->track_cpu_ms;
    line.note = e.track->note;
  }
  log_.push_back(line);
  if (e.usable) estimates_.push_back({f.timestamp, e.T_world_camera});
  spdlog::debug("frame {}: {} ({} inliers, {:.1f} ms)", f.index, line.state, line.inliers, line.track_ms);
  return true;
}

void TrackingSession::run() {
  while (step()) {
  }
}

std::vector<slam::eval::StampedPose> TrackingSession::trajectory() const {
  if (auto final_poses = poses_.final_trajectory()) return std::move(*final_poses);
  return estimates_;
}

}  // namespace activemap::pipeline
