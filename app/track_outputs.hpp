#pragma once
// The files of a tracking run (docs/formats.md): trajectory.tum, keyframes.tum, cloud.ply,
// tracking.txt, ate.json, trajectory.png. Every file is written atomically.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "activemap/pipeline/tracking_session.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"
#include "activemap/slam/tracking/tracker.hpp"

namespace activemap::app {

using FrameLog = pipeline::TrackedFrame;  // one line of tracking.txt

struct TrackSummary {
  int frames = 0, tracked_frames = 0, keyframes = 0, points = 0;
  double track_ms_median = 0.0, track_ms_mean = 0.0, track_cpu_ms_median = 0.0;
  double ba_ms_median = 0.0, ba_ms_mean = 0.0, ba_ms_max = 0.0;
  int ba_runs = 0;
};

// The tracker (keyframes, points) when the poses were tracked, else null.
TrackSummary summarise(const std::vector<FrameLog>& log, const slam::tracking::Tracker* tracker);

void write_tracking_log(const std::filesystem::path& file, const std::vector<FrameLog>& log);
void write_cloud_ply(const std::filesystem::path& file, const slam::tracking::LocalMap& map);
// ate.json; `source` says what was tracked, `frame` whether errors are in a common world frame.
void write_ate_json(const std::filesystem::path& file, const slam::eval::TrajectoryErrors& e,
                    const TrackSummary& s, const std::string& source, bool same_world_frame);
// Top view (world x, y) of the truth and the estimate (aligned by T_truth_estimate).
void write_trajectory_png(const std::filesystem::path& file, const slam::eval::TrajectoryPair& pair,
                          const slam::Isometry3& T_truth_estimate, const std::string& title);

}  // namespace activemap::app
