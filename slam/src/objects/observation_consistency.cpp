#include "activemap/slam/objects/observation_consistency.hpp"

#include <algorithm>

#include "activemap/slam/objects/image_box.hpp"
#include "activemap/slam/objects/projected_iou.hpp"

namespace activemap::slam::objects {

double observation_consistency(const OrientedBox& box, const std::vector<ObjectObservation>& observations) {
  if (observations.empty()) return 0.0;
  double sum = 0.0;
  for (const ObjectObservation& o : observations) {
    std::optional<ImageBox> p = project_box_corners(box, o.T_world_camera, o.camera);
    if (!p) continue;
    const double W = o.camera.width - 1.0, H = o.camera.height - 1.0;
    p->x1 = std::clamp(p->x1, 0.0, W);
    p->x2 = std::clamp(p->x2, 0.0, W);
    p->y1 = std::clamp(p->y1, 0.0, H);
    p->y2 = std::clamp(p->y2, 0.0, H);
    sum += box_iou(*p, o.detection);
  }
  return sum / static_cast<double>(observations.size());
}

double fraction_inside(const OrientedBox& box, const std::vector<Eigen::Vector3d>& points, double margin_m) {
  if (points.empty()) return 0.0;
  const Eigen::Vector3d reach = box.half_extents.array() + margin_m;
  size_t inside = 0;
  for (const auto& p : points) {
    const Eigen::Vector3d q = box.R_world_object.transpose() * (p - box.centre);
    inside += (q.cwiseAbs().array() <= reach.array()).all();
  }
  return static_cast<double>(inside) / static_cast<double>(points.size());
}

}  // namespace activemap::slam::objects
