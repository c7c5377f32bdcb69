#pragma once
// One object's solid from its world points and the table plane, without images or
// classes (SPEC 2.4 - 2.5, the geometric part of the mapper's refit): finite points above
// the table (>= min_height_m), a voxel grid, the isolation forest, the geometric shape
// choice (choose_shape_by_fit), then
//   cylinder: the circle (fit_circle) of the top-view outline (the farthest point per
//             5-deg sector about the centroid, the outline the shape choice fits), axis the
//             table normal, from the table plane to the highest point. One view sees the
//             top cap's interior, which pulls a least-squares circle on every point inwards
//             (towards r / sqrt 2 for a filled disc); the outline has only the rim;
//   cuboid:   initial_cuboid (min-area footprint rectangle, no line evidence), extended
//             down to the table, slice-sparsity refinement (bottom kept).
// The solid always reaches down to the table: a single view (e.g. a Kinect) sees only the
// front and top of an object, never its bottom.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/objects/object_shape.hpp"
#include "activemap/slam/objects/oriented_box.hpp"
#include "activemap/slam/objects/status.hpp"

namespace activemap::slam::objects {

struct FitObjectPointsOptions {
  double min_height_m = 0.01;  // points closer to the table are dropped (as detection_points does)
  double voxel_m = 0.004;      // one point per voxel (the mapper's grid); <= 0: off
  bool isolation_forest = true;
  bool slice_refinement = true;
  std::uint64_t seed = 1;      // isolation forest
  int min_points = 10;         // after filtering
  // A cylinder whose circle is much larger than the points' footprint (a flat arc) is
  // refused and fitted as a cuboid: radius > max_radius_ratio * footprint diagonal / 2.
  double max_radius_ratio = 1.5;
  // Forces the shape (unknown: the geometric choice).
  ObjectShape shape = ObjectShape::unknown;
};

struct FitObjectPointsResult {
  Status status = Status::ok;
  std::string why;                           // when !ok
  ObjectShape shape = ObjectShape::unknown;  // cuboid | cylinder when ok
  ObjectShape chosen = ObjectShape::unknown; // the geometric choice before any fallback
  double circle_rms = 0.0, rect_rms = 0.0;   // the choice's outline fits, m (cylinder: its circle's rms)
  // The solid: table-aligned (z = table normal); a cylinder has half_extents
  // (radius, radius, half height) and R = table_aligned_rotation(normal, 0).
  OrientedBox box;
  int points_in = 0;    // finite input points
  int points_used = 0;  // after height cut, voxel grid and isolation forest
};

FitObjectPointsResult fit_object_points(const std::vector<Eigen::Vector3d>& points_world, const TablePlane& table,
                                        const FitObjectPointsOptions& options = {});

// The reference box of labelled points: upright on the table (z = table normal), yaw of the
// minimum-area rectangle of the points' top view, in-plane extents the min/max of the
// points in that frame, height from the table plane up to the highest point. nullopt for
// fewer than 3 finite points or no point above the table.
std::optional<OrientedBox> tight_upright_box_to_table(const std::vector<Eigen::Vector3d>& points_world,
                                                      const TablePlane& table);

}  // namespace activemap::slam::objects
