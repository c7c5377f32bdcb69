// Geometric visibility of surface cells: facing, in the image, above the table, not behind
// another solid.
#include "grid_visibility.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::slam::completeness {

CameraView make_camera_view(const Isometry3& T_world_camera, const PinholeCamera& K, const TablePlane& table) {
  CameraView v;
  v.K = K;
  v.table = table;
  const Eigen::Matrix3d R = T_world_camera.linear();
  if (!T_world_camera.matrix().allFinite() || !(R.transpose() * R - Eigen::Matrix3d::Identity()).isZero(1e-6) ||
      !(R.determinant() > 0.0))
    return v;
  if (!(K.width > 0 && K.height > 0 && K.fx > 0.0 && K.fy > 0.0 && std::isfinite(K.fx) && std::isfinite(K.fy) &&
        std::isfinite(K.cx) && std::isfinite(K.cy)))
    return v;
  if (!table.normal.allFinite() || !std::isfinite(table.d)) v.table = TablePlane{};
  v.T_camera_world = T_world_camera.inverse(Eigen::Isometry);
  v.eye = T_world_camera.translation();
  v.valid = true;
  return v;
}

void visible_cells(const SurfaceGrid& grid, const CameraView& view, const SolidSet& solids,
                   const CompletenessOptions& options, std::vector<VisibleCell>* out) {
  if (!view.valid) return;
  const double tol = options.depth_tolerance_m;
  if (view.table.height_at(view.eye) <= 0.0) return;  // the camera under the table sees no cell
  const Eigen::Matrix3d R = view.T_camera_world.linear();
  const Eigen::Vector3d t = view.T_camera_world.translation();
  const PinholeCamera& K = view.K;
  for (int i = 0; i < static_cast<int>(grid.cells.size()); ++i) {
    const SurfaceCell& c = grid.cells[i];
    const Eigen::Vector3d ray = view.eye - c.position;  // cell -> camera
    const double facing = c.normal.dot(ray);
    if (!(facing > options.min_facing_cos * ray.norm())) continue;
    if (view.table.height_at(c.position) < -tol) continue;
    const Eigen::Vector3d p = R * c.position + t;
    if (!(p.z() > 1e-6)) continue;
    const Eigen::Vector2d uv(K.fx * p.x() / p.z() + K.cx, K.fy * p.y() / p.z() + K.cy);
    if (!K.inside(uv)) continue;
    if (solids.occluded(p, uv, grid.object_id, tol)) continue;
    VisibleCell v;
    v.index = i;
    v.px = std::clamp(static_cast<int>(std::lround(uv.x())), 0, K.width - 1);
    v.py = std::clamp(static_cast<int>(std::lround(uv.y())), 0, K.height - 1);
    v.depth = p.z();
    out->push_back(v);
  }
}

}  // namespace activemap::slam::completeness
