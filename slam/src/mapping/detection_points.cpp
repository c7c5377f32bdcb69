#include "activemap/slam/mapping/detection_points.hpp"

#include <algorithm>
#include <cmath>

#include "activemap/slam/mapping/box_segmentation.hpp"
#include "activemap/slam/objects/background_filters.hpp"

namespace activemap::slam {

DetectionPoints detection_points(const RgbdFrame& frame, const Isometry3& T_world_camera,
                                 const Detection& det, const TablePlane& table, const DetectionPointsOptions& o) {
  DetectionPoints out;
  if (frame.depth.empty() || frame.depth.type() != CV_32FC1) {
    out.why_empty = "no metric depth image";
    return out;
  }
  if (!std::isfinite(det.x1) || !std::isfinite(det.y1) || !std::isfinite(det.x2) || !std::isfinite(det.y2)) {
    out.why_empty = "detection box is not finite";
    return out;
  }
  const int W = frame.depth.cols, H = frame.depth.rows;
  const int u0 = std::max(0, static_cast<int>(std::ceil(det.x1))), v0 = std::max(0, static_cast<int>(std::ceil(det.y1)));
  const int u1 = std::min(W - 1, static_cast<int>(std::floor(det.x2)));
  const int v1 = std::min(H - 1, static_cast<int>(std::floor(det.y2)));
  if (u1 < u0 || v1 < v0) {
    out.why_empty = "detection box lies outside the image";
    return out;
  }
  const bool use_mask = !det.mask.empty() && det.mask.type() == CV_8UC1 && det.mask.rows == H && det.mask.cols == W;
  const int stride = std::max(1, o.pixel_stride);
  std::vector<Eigen::Vector3d> cam;
  std::vector<double> depths;
  std::vector<BoxSample> grid;  // pixel and depth of each sample, for the box segmentation
  for (int v = v0; v <= v1; v += stride) {
    const float* drow = frame.depth.ptr<float>(v);
    const uint8_t* mrow = use_mask ? det.mask.ptr<uint8_t>(v) : nullptr;
    for (int u = u0; u <= u1; u += stride) {
      if (mrow && !mrow[u]) continue;
      ++out.pixels_in_box;
      const float z = drow[u];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      ++out.valid_depth;
      cam.push_back(frame.K.backproject(u, v, z));
      depths.push_back(z);
      grid.push_back({u, v, z});
    }
  }
  if (cam.empty()) {
    out.why_empty = "no valid depth inside the detection";
    return out;
  }
  const std::vector<char> near_enough = objects::depth_boxplot_keep(depths, o.boxplot_whisker);
  std::vector<Eigen::Vector3d> world;
  std::vector<BoxSample> kept_grid;
  world.reserve(cam.size());
  for (size_t i = 0; i < cam.size(); ++i)
    if (near_enough[i]) {
      world.push_back(T_world_camera * cam[i]);
      kept_grid.push_back(grid[i]);
    }
  if (o.use_table) {
    const Eigen::Hyperplane<double, 3> plane(table.normal, table.d);
    const std::vector<char> above = objects::table_distance_keep(world, plane, o.min_height_m);
    world = objects::select_kept(world, above);
    std::vector<BoxSample> g;
    for (size_t i = 0; i < above.size(); ++i)
      if (above[i]) g.push_back(kept_grid[i]);
    kept_grid = std::move(g);
  }
  // A box without a mask: the depth-connected region that fills it (the desk is gone, so
  // objects standing side by side no longer connect through it).
  if (!use_mask && o.segment_box && world.size() == kept_grid.size())
    world = objects::select_kept(world, segment_box(kept_grid, u0, v0, u1, v1, stride, o.segmentation));
  out.points_world = std::move(world);
  if (out.points_world.empty()) out.why_empty = "every point was background (table or far side)";
  return out;
}

}  // namespace activemap::slam
