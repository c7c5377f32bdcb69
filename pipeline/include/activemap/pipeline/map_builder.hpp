#pragma once
// The object map from posed frames, the part the mapping and exploration sessions share:
// the table plane from the first frame that shows one (RANSAC on the back-projected depth,
// within a tilt of the world's up), then the object mapper (slam/mapping/object_mapper) on
// every frame given, with its per-frame timings.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "activemap/slam/frames/line_segment.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/mapping/object_mapper.hpp"
#include "activemap/slam/plane/table_plane_fit.hpp"

namespace activemap::pipeline {

struct MapBuilderOptions {
  slam::ObjectMapperOptions mapper;
  // The world's up direction when it is known (an arm's base frame: +z); unset: the first
  // mapped camera's -y (a recording whose world is its first camera or a mocap frame).
  std::optional<Eigen::Vector3d> up_world;
  double max_tilt_known_up_deg = 30.0;    // the table's normal within this of up_world ...
  double max_tilt_camera_up_deg = 60.0;   // ... or of the camera's -y
  bool validate(std::string* why) const;
};

// Table plane by RANSAC on the frame's back-projected depth (every 4th pixel), within
// `max_tilt_deg` of `up_world`; nullopt (and a warning in the log) when there is none.
std::optional<slam::TablePlane> table_from_frame(const slam::RgbdFrame& f, const slam::Isometry3& T_world_camera,
                                                 const Eigen::Vector3d& up_world, double max_tilt_deg);

class MapBuilder {
 public:
  MapBuilder(slam::objects::ShapeTable shapes, MapBuilderOptions options);

  // Maps one frame (the table plane first); lines: the tracker's, else extracted here.
  // False when the frame was not mapped (no table plane yet).
  bool add(const slam::RgbdFrame& frame, const slam::Isometry3& T_world_camera,
           const std::vector<slam::LineSegment2>* lines);

  const slam::ObjectMapper& mapper() const { return mapper_; }
  // The robot moved map object `id` (T_new_old, world) or put it away (issue 16's living
  // map; slam::ObjectMapper::move_object / remove_object). False when there is no such object.
  bool move_object(int id, const slam::Isometry3& T_new_old) { return mapper_.move_object(id, T_new_old); }
  bool remove_object(int id) { return mapper_.remove_object(id); }
  bool set_inside(int id, int container_id) { return mapper_.set_inside(id, container_id); }
  slam::ObjectMap map() const { return mapper_.map(); }
  bool has_table() const { return have_table_; }
  int mapped_frames() const { return mapped_frames_; }
  // The last mapped frame and its pose (for the overlay picture).
  const slam::RgbdFrame& last_frame() const { return last_frame_; }
  const slam::Isometry3& last_pose() const { return last_pose_; }
  // Total mapping time and the per-frame medians, s ("mapping", "median_frame_*").
  std::vector<std::pair<std::string, double>> timings_s() const;

 private:
  slam::ObjectMapper mapper_;
  MapBuilderOptions options_;
  bool have_table_ = false;
  int mapped_frames_ = 0;
  double mapping_s_ = 0.0;
  slam::RgbdFrame last_frame_;
  slam::Isometry3 last_pose_ = slam::Isometry3::Identity();
  // Per mapped frame, ms: association, isolation forest, initial pose, optimisation, total.
  std::vector<double> association_ms_, isolation_ms_, initial_pose_ms_, optimise_ms_, frame_ms_;
};

}  // namespace activemap::pipeline
