#include "view_frames.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace activemap::app::view {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

ViewFrames::ViewFrames(hw::FrameSource& source, pipeline::PoseSource& poses, hw::DetectionSource* detections,
                       pipeline::MapBuilder* builder, slam::ObjectMap map, size_t cache_limit)
    : source_(source),
      poses_(poses),
      detections_(detections),
      builder_(builder),
      map_(std::move(map)),
      cache_limit_(cache_limit) {
  // Only a recording of known length that fits is kept: a live camera (no length) would
  // fill the memory before it ends.
  const std::optional<size_t> n = source_.size();
  cache_full_ = !n || *n > cache_limit_;
  if (cache_full_)
    spdlog::info("{}: {} frames: not kept for looping; its last frame is held when it ends", source_.name(),
                 n ? std::to_string(*n) : std::string("live, no length"));
}

bool ViewFrames::prepare(const Progress& progress) {
  if (cache_full_) return false;
  ViewFrame f;
  while (read_source(&f)) {
    if (cache_full_) return false;  // more frames than its size said
    if (progress) progress(f);
  }
  return !cache_full_ && !cache_.empty();
}

bool ViewFrames::next(ViewFrame* out) {
  if (read_source(out)) return true;
  if (cache_full_ || cache_.empty()) return false;
  if (!looping_ || cursor_ >= cache_.size()) {
    cursor_ = 0;
    ++loop_;
    looping_ = true;
  }
  *out = cache_[cursor_++];
  out->cached = true;
  out->loop = loop_;
  out->camera_ms = out->track_ms = out->map_ms = 0.0;
  out->mapped = false;
  return true;
}

bool ViewFrames::read_source(ViewFrame* out) {
  while (!ended_) {
    const auto t_read = Clock::now();
    hw::FrameRead r = source_.next();
    const double camera_ms = ms_since(t_read);
    if (r.kind == hw::FrameRead::Kind::kEnd) {
      ended_ = true;
      spdlog::info("{}: {} ({} frames{})", source_.name(), r.why.empty() ? "ended" : r.why, position_,
                   cache_full_ || cache_.empty() ? ", holding the last one" : ", looping from memory");
      break;
    }
    if (r.kind == hw::FrameRead::Kind::kBad || !hw::check_frame(r.frame).ok()) {
      spdlog::warn("frame {}: {}", r.index, r.kind == hw::FrameRead::Kind::kBad ? r.why : hw::check_frame(r.frame).why());
      ++bad_frames_;
      continue;
    }
    ViewFrame f;
    f.frame = std::move(r.frame);
    f.position = position_++;
    f.camera_ms = camera_ms;
    const auto t0 = Clock::now();
    const pipeline::PoseEstimate pose = poses_.estimate(f.frame);
    f.track_ms = ms_since(t0);
    f.pose_state = pose.state.empty() ? (pose.usable ? poses_.name() : "no pose") : pose.state;
    if (pose.usable) f.T_world_camera = pose.T_world_camera;
    if (builder_ && pose.usable && pose.keyframe) {
      const auto t1 = Clock::now();
      std::vector<std::string> warnings;
      if (detections_) detections_->detect(f.frame, &warnings);
      for (const auto& w : warnings) spdlog::warn("{}", w);
      f.mapped = builder_->add(f.frame, pose.T_world_camera, pose.line_segments());
      if (f.mapped) {
        map_ = builder_->map();
        ++map_revision_;
      }
      f.map_ms = ms_since(t1);
    }
    if (!cache_full_) {
      if (cache_.size() < cache_limit_) {
        cache_.push_back(f);
      } else {
        cache_full_ = true;
        cache_.clear();
        cache_.shrink_to_fit();
        spdlog::info("{}: more than {} frames: not kept for looping", source_.name(), cache_limit_);
      }
    }
    *out = std::move(f);
    return true;
  }
  return false;
}

}  // namespace activemap::app::view
