#include "activemap/slam/objects/initial_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "activemap/slam/objects/tight_box.hpp"

namespace activemap::slam::objects {

namespace {
// Issue 18: the points that can bound a tight box of any yaw about the table normal: the
// corners of the convex hull of the top view (the extremes of a linear function over the
// points lie there) and the lowest and the highest point along the normal. The 32 candidate
// boxes are then computed over some 50 points instead of all of them (8000 on an object seen
// from all around), with the same bounds (up to the rounding of the yaw's rotation).
std::vector<Eigen::Vector3d> bounding_points(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& normal) {
  const Eigen::Matrix3d R_t = table_aligned_rotation(normal, 0.0);
  std::vector<Eigen::Vector3d> local;
  local.reserve(pts.size());
  for (const auto& p : pts) local.push_back(R_t.transpose() * p);
  std::vector<size_t> order(pts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return local[a].x() < local[b].x() || (local[a].x() == local[b].x() && local[a].y() < local[b].y());
  });
  auto cross = [&](size_t o, size_t a, size_t b) {
    return (local[a].x() - local[o].x()) * (local[b].y() - local[o].y()) -
           (local[a].y() - local[o].y()) * (local[b].x() - local[o].x());
  };
  // Andrew's monotone chain over the indices; collinear points on an edge are left out (they
  // bound no more than the edge's corners).
  std::vector<size_t> hull(2 * order.size() + 1);
  size_t k = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], order[i]) <= 0) --k;
    hull[k++] = order[i];
  }
  for (size_t i = order.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], order[i - 1]) <= 0) --k;
    hull[k++] = order[i - 1];
  }
  hull.resize(k);
  size_t lowest = 0, highest = 0;
  for (size_t i = 1; i < local.size(); ++i) {
    if (local[i].z() < local[lowest].z()) lowest = i;
    if (local[i].z() > local[highest].z()) highest = i;
  }
  hull.push_back(lowest);
  hull.push_back(highest);
  std::sort(hull.begin(), hull.end());
  hull.erase(std::unique(hull.begin(), hull.end()), hull.end());
  std::vector<Eigen::Vector3d> out;
  out.reserve(hull.size());
  for (size_t i : hull) out.push_back(pts[i]);
  return out;
}
}  // namespace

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
  const std::vector<Eigen::Vector3d> bounds = bounding_points(pts, table_normal);
  for (size_t k = 0; k < out.candidate_yaws.size(); ++k) {
    const auto box = tight_box(bounds, table_aligned_rotation(table_normal, out.candidate_yaws[k]));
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
