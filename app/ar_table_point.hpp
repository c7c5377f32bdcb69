#pragma once
// A point on the table plane from a pixel of a recorded frame (`activemap ar
// --place-on-table u v`): the pixel back-projected with its depth and the frame's pose,
// then projected along the table's normal onto the plane.
#include <Eigen/Core>

#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::app {

// u, v: pixel (column, row) of frame.bgr; the depth of the nearest pixel. Bad input naming
// the pixel when it lies outside the image, has no depth (0 or not finite), or sees a
// point more than max_off_table_m from the plane (not the table: an object on it, the floor).
Result<Eigen::Vector3d> table_point_at_pixel(const slam::RgbdFrame& frame,
                                             const slam::Isometry3& T_world_camera,
                                             const slam::TablePlane& table, double u, double v,
                                             double max_off_table_m = 0.02);

}  // namespace activemap::app
