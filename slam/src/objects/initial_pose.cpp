#include "activemap/slam/objects/initial_pose.hpp"

#include <cmath>
#include <limits>

#include "activemap/slam/objects/tight_box.hpp"

namespace activemap::slam::objects {

InitialCuboid initial_cuboid(const std::vector<Eigen::Vector3d>& points_world,
                             const Eigen::Vector3d& table_normal,
                             const std::vector<LineView>& views,
                             const InitialPoseOptions& options) {
  InitialCuboid out;
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(points_world.size());
  for (const auto& p : points_world)
    if (p.allFinite()) pts.push_back(p);
  if (pts.size() < 4) {
    out.status = Status::too_few_points;
    return out;
  }
  out.candidate_yaws = yaw_candidates(options.yaw_samples);
  int rect_index = -1;
  if (options.try_min_area_rect) {
    if (const auto y = min_area_rect_yaw(pts, table_normal)) {
      rect_index = static_cast<int>(out.candidate_yaws.size());
      out.candidate_yaws.push_back(*y);
    }
  }
  // Each view's object lines once.
  std::vector<std::vector<LineSegment2>> lines(views.size());
  for (size_t v = 0; v < views.size(); ++v)
    lines[v] = select_object_lines(views[v].lines, views[v].detection, options.lines);

  std::vector<OrientedBox> boxes;
  std::vector<double> areas;
  double smallest_area = std::numeric_limits<double>::infinity();
  int smallest = -1;
  for (size_t k = 0; k < out.candidate_yaws.size(); ++k) {
    const auto box = tight_box(pts, table_aligned_rotation(table_normal, out.candidate_yaws[k]));
    boxes.push_back(*box);  // pts are finite: always a box
    areas.push_back(box->half_extents.x() * box->half_extents.y());
    if (areas.back() < smallest_area) {
      smallest_area = areas.back();
      smallest = static_cast<int>(k);
    }
  }
  int best = -1;
  double best_score = 0.0;
  for (size_t k = 0; k < out.candidate_yaws.size(); ++k) {
    double score = 0.0;
    for (size_t v = 0; v < views.size(); ++v)
      score +=
          line_yaw_score(boxes[k], views[v].T_world_camera, views[v].camera, lines[v], options.lines)
              .score;
    out.candidate_scores.push_back(score);
    const bool tight = options.max_footprint_excess < 0.0 ||
                       areas[k] <= (1.0 + options.max_footprint_excess) * smallest_area;
    if (tight && score > best_score) {
      best_score = score;
      best = static_cast<int>(k);
    }
  }
  out.from_lines = best >= 0;
  const int choice = best >= 0 ? best : (rect_index >= 0 ? rect_index : smallest);
  out.box = boxes[choice];
  out.yaw = out.candidate_yaws[choice];
  out.score = out.candidate_scores[choice];
  return out;
}

}  // namespace activemap::slam::objects
