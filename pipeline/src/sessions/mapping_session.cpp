#include "activemap/pipeline/mapping_session.hpp"

#include <spdlog/spdlog.h>

#include "activemap/pipeline/timing.hpp"
#include "checked_next.hpp"

namespace activemap::pipeline {

bool MappingOptions::validate(std::string* why) const {
  if (map_every < 0 || max_frames < 0) {
    *why = "map_every and max_frames must be >= 0";
    return false;
  }
  return map.validate(why);
}

MappingSession::MappingSession(hw::FrameSource& frames, PoseSource& poses, hw::DetectionSource& detections,
                               slam::objects::ShapeTable shapes, MappingOptions options, const Evaluation* evaluation)
    : frames_(frames),
      poses_(poses),
      detections_(detections),
      options_(std::move(options)),
      evaluation_(evaluation),
      builder_(std::move(shapes), options_.map) {
  std::string why;
  if (!options_.validate(&why)) throw std::invalid_argument("MappingSession: " + why);
}

Result<std::unique_ptr<MappingSession>> MappingSession::create(hw::FrameSource& frames, PoseSource& poses,
                                                               hw::DetectionSource& detections,
                                                               slam::objects::ShapeTable shapes, MappingOptions options,
                                                               const Evaluation* evaluation) {
  std::string why;
  if (!options.validate(&why)) return Status::bad_input("mapping options: " + why);
  return std::make_unique<MappingSession>(frames, poses, detections, std::move(shapes), std::move(options),
                                          evaluation);
}

bool MappingSession::step() {
  if (ended_) return false;
  if (options_.max_frames > 0 && result_.frames >= options_.max_frames) {
    ended_ = true;
    return false;
  }
  const int position = result_.frames;
  const bool every_nth = options_.map_every > 0;
  const bool nth = every_nth && position % options_.map_every == 0;
  const auto t0 = Clock::now();
  if (every_nth && !nth && !poses_.needs_every_frame()) {
    // Not mapped and nobody needs to see it: passed over unread (a simulator does not render it).
    ended_ = !frames_.skip();
    frames_s_ += seconds_since(t0);
    if (!ended_) ++result_.frames;
    return !ended_;
  }
  hw::FrameRead read = checked_next(frames_);
  frames_s_ += seconds_since(t0);
  if (read.kind == hw::FrameRead::Kind::kEnd) {
    ended_ = true;
    return false;
  }
  ++result_.frames;
  if (read.kind == hw::FrameRead::Kind::kBad) {
    ++result_.bad_frames;
    spdlog::warn("frame {}: skipped: {}", read.index, read.why);
    return true;
  }
  slam::RgbdFrame& frame = read.frame;
  const auto t1 = Clock::now();
  const PoseEstimate pose = poses_.estimate(frame);
  poses_s_ += seconds_since(t1);
  const bool to_map = every_nth ? nth : pose.keyframe;
  if (!to_map) return true;
  if (!pose.usable) {
    ++result_.no_pose_frames;
    spdlog::warn("frame {}: not mapped: {}", frame.index, pose.why);
    return true;
  }
  const auto t2 = Clock::now();
  std::vector<std::string> warnings;
  detections_.detect(frame, &warnings);
  for (const auto& w : warnings) spdlog::warn("{}", w);
  detect_s_ += seconds_since(t2);
  if (!builder_.add(frame, pose.T_world_camera, pose.line_segments())) return true;
  result_.mapped_poses.push_back({frame.timestamp, pose.T_world_camera});
  if (evaluation_)
    if (const auto T_true = evaluation_->truth_T_world_camera(frame))
      result_.pose_errors_m.push_back((pose.T_world_camera.translation() - T_true->translation()).norm());
  return true;
}

MappingResult MappingSession::result() const {
  MappingResult r = result_;
  r.map = builder_.map();
  r.mapped_frames = builder_.mapped_frames();
  r.timings_s = builder_.timings_s();
  r.timings_s.insert(r.timings_s.begin(), {{"frames", frames_s_}, {"poses", poses_s_}, {"detections", detect_s_}});
  return r;
}

MappingResult MappingSession::run() {
  while (step()) {
  }
  if (result_.no_pose_frames > 0)
    spdlog::warn("{} frames without a trustworthy pose were not mapped", result_.no_pose_frames);
  return result();
}

}  // namespace activemap::pipeline
