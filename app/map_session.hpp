#pragma once
// The mapping loop shared by `activemap map` and `activemap explore`: the table plane from
// the first mapped frame, the object mapper on mapped frames with their timings, and the
// map's files (map.json, map.glb, overlay.png, metrics.json, metrics.md).
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/slam/frames/line_segment.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/mapping/object_mapper.hpp"
#include "activemap/slam/plane/table_plane_fit.hpp"

namespace activemap::app {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
double median_of(std::vector<double> v);

// An estimate whose centre is farther than this from a true object of its class is not
// that object: the true one counts as missed and the estimate as a false positive.
inline constexpr double kMatchGate_m = 0.10;

// Table plane by RANSAC on the frame's back-projected depth (every 4th pixel), within
// `max_tilt_deg` of `up_world`.
std::optional<slam::TablePlane> table_from_frame(const slam::RgbdFrame& f, const slam::Isometry3& T_wc,
                                                 const Eigen::Vector3d& up_world, double max_tilt_deg);

struct MapRun {
  slam::ObjectMapper mapper;
  bool have_table = false;
  bool table_up_is_z = true;  // simulator: world z is up; TUM: the first camera's -y
  int mapped_frames = 0;
  double mapping_s = 0.0;
  slam::RgbdFrame last_frame;
  slam::Isometry3 last_pose = slam::Isometry3::Identity();
  std::vector<double> pose_errors_m;  // tracked vs true camera position at mapped frames
  // Per mapped frame, ms: association, isolation forest, initial pose, optimisation, total.
  std::vector<double> association_ms, isolation_ms, initial_pose_ms, optimise_ms, frame_ms;

  explicit MapRun(slam::ObjectMapper m) : mapper(std::move(m)) {}

  // Maps one frame (the table plane first); lines: the tracker's, else extracted here.
  // False when the frame was not mapped (no table plane yet).
  bool add(const slam::RgbdFrame& frame, const slam::Isometry3& T_wc, const std::vector<slam::LineSegment2>* lines);
  // Median timings of the mapped frames, s, for run.json.
  std::vector<std::pair<std::string, double>> timings_s() const;
};

// Writes map.json, map.glb and overlay.png (the map over `frame`, the last mapped frame,
// seen from T_world_camera) and, with a scene, metrics.json and metrics.md (10 cm match
// gate); returns the metrics.
std::optional<slam::eval::SceneObjectMetrics> write_map_results(const std::filesystem::path& out,
                                                                const slam::ObjectMap& map,
                                                                const slam::RgbdFrame& frame,
                                                                const slam::Isometry3& T_world_camera,
                                                                const hw::sim::Scene* scene,
                                                                const std::string& title);

}  // namespace activemap::app
