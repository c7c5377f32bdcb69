#pragma once
// Which cells of a surface grid a camera sees, from geometry alone (SPEC 3 visibility
// without the sensor depth): the cell's face points toward the camera, its centre projects
// inside the image in front of the camera, the table plane does not hide it and no other
// map solid lies in front of it. update() adds the sensor-depth tests; predict() uses this
// as it is. Private to slam/completeness.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "solid_raycast.hpp"
#include "surface_grid.hpp"

namespace activemap::slam::completeness {

struct CameraView {
  Isometry3 T_camera_world = Isometry3::Identity();
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  // camera centre, world
  PinholeCamera K;
  TablePlane table;
  // A usable view: finite pose with an orthonormal rotation, positive intrinsics.
  bool valid = false;
};

CameraView make_camera_view(const Isometry3& T_world_camera, const PinholeCamera& K, const TablePlane& table);

struct VisibleCell {
  int index = 0;        // into grid.cells
  int px = 0, py = 0;   // pixel (rounded centre projection)
  double depth = 0.0;   // z of the cell centre in the camera frame, m
};

// Appends the geometrically visible cells of `grid` (object `grid.object_id`) to `out`.
void visible_cells(const SurfaceGrid& grid, const CameraView& view, const SolidSet& solids,
                   const CompletenessOptions& options, std::vector<VisibleCell>* out);

}  // namespace activemap::slam::completeness
