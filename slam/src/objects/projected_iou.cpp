#include "activemap/slam/objects/projected_iou.hpp"

#include <algorithm>
#include <limits>

namespace activemap::slam::objects {

namespace {
template <typename Range>
std::optional<ImageBox> bounds(const Range& points, const Isometry3& T_world_camera,
                               const PinholeCamera& camera) {
  const Isometry3 T_camera_world = T_world_camera.inverse();
  double x1 = std::numeric_limits<double>::infinity(), y1 = x1, x2 = -x1, y2 = -x1;
  bool any = false;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    const auto uv = camera.project(T_camera_world * p);
    if (!uv) continue;
    any = true;
    x1 = std::min(x1, uv->x());
    y1 = std::min(y1, uv->y());
    x2 = std::max(x2, uv->x());
    y2 = std::max(y2, uv->y());
  }
  if (!any) return std::nullopt;
  ImageBox b{std::clamp(x1, 0.0, camera.width - 1.0), std::clamp(y1, 0.0, camera.height - 1.0),
             std::clamp(x2, 0.0, camera.width - 1.0), std::clamp(y2, 0.0, camera.height - 1.0)};
  return b;
}
}  // namespace

std::optional<ImageBox> project_points_box(const std::vector<Eigen::Vector3d>& points_world,
                                           const Isometry3& T_world_camera,
                                           const PinholeCamera& camera) {
  return bounds(points_world, T_world_camera, camera);
}

std::optional<ImageBox> project_box_corners(const OrientedBox& box, const Isometry3& T_world_camera,
                                            const PinholeCamera& camera) {
  return bounds(box.corners_world(), T_world_camera, camera);
}

ProjectedIouResult projected_iou_test(const std::optional<ImageBox>& projected,
                                      const ImageBox& detection, double min_iou) {
  ProjectedIouResult r;
  if (!projected) return r;
  r.projected = true;
  r.iou = box_iou(*projected, detection);
  r.pass = r.iou >= min_iou;
  return r;
}

}  // namespace activemap::slam::objects
