#pragma once
// Projected-IoU test of data association (SPEC 2.2): the map object's points (or its
// cuboid) projected into the frame must overlap the detection box, IoU >= 0.25.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/objects/image_box.hpp"
#include "activemap/slam/objects/oriented_box.hpp"

namespace activemap::slam::objects {

// Bounding box (px) of the projections of the points in front of the camera, clipped to
// the image. nullopt when no finite point projects in front of the camera.
std::optional<ImageBox> project_points_box(const std::vector<Eigen::Vector3d>& points_world,
                                           const Isometry3& T_world_camera,
                                           const PinholeCamera& camera);
// Same for the 8 corners of a box.
std::optional<ImageBox> project_box_corners(const OrientedBox& box, const Isometry3& T_world_camera,
                                            const PinholeCamera& camera);

struct ProjectedIouResult {
  bool pass = false;
  double iou = 0.0;
  bool projected = false;  // false: nothing projected in front of the camera
};

ProjectedIouResult projected_iou_test(const std::optional<ImageBox>& projected,
                                      const ImageBox& detection, double min_iou = 0.25);

}  // namespace activemap::slam::objects
