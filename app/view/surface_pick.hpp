#pragma once
// The surface point under an image pixel: the ray through the pixel's centre against what
// the viewer knows of the scene. With a depth measurement at the pixel, the back-projected
// depth (what the camera sees, objects the map lacks included); without one, the nearest of
// the map's solids (cuboids, cylinders) and the table plane along the ray. World frame.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::app::view {

struct SurfaceHit {
  enum class Source { depth, map_object, table };
  Source source = Source::table;
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
  double range_m = 0.0;  // along the ray from the camera centre
  int object_id = -1;    // map_object: its map id
};

const char* source_name(SurfaceHit::Source s);

struct SurfacePickOptions {
  bool use_depth = true;
  double min_depth_m = 0.1, max_depth_m = 10.0;  // a depth outside is no measurement
  bool have_table = true;                         // map.table is known
};

// Distance along the unit ray (origin o, direction d) to the first hit of an object's
// solid from outside, nullopt when it misses (or the origin is inside).
std::optional<double> ray_hits_object(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                      const slam::MapObject& object);

// (u, v): image pixel (centres at integers); depth CV_32FC1 metres or empty. nullopt when
// the pixel is outside the image or the ray hits nothing (it looks above the table's horizon).
std::optional<SurfaceHit> surface_at_pixel(const slam::PinholeCamera& K, const slam::Isometry3& T_world_camera,
                                           const cv::Mat& depth, const slam::ObjectMap& map, double u, double v,
                                           const SurfacePickOptions& options = {});

}  // namespace activemap::app::view
