#include "activemap/slam/nbv/lead_view.hpp"

namespace activemap::slam::nbv {

bool view_takes_in_lead(const ViewLead& lead, const Isometry3& T_world_camera, const PinholeCamera& K,
                        const LeadViewOptions& o) {
  const Eigen::Vector3d grow(o.grow_m, o.grow_m, 0.0);
  const Eigen::Vector3d lo = lead.min - grow, hi = lead.max + grow;
  if (!lo.allFinite() || !hi.allFinite() || (hi - lo).minCoeff() < 0.0) return false;
  const Isometry3 T_camera_world = T_world_camera.inverse();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d p_c = T_camera_world * corner;
    if (p_c.z() < o.min_depth_m || p_c.z() > o.max_depth_m) return false;
    const auto uv = K.project(p_c);
    if (!uv || uv->x() < o.margin_px || uv->y() < o.margin_px || uv->x() > K.width - 1 - o.margin_px ||
        uv->y() > K.height - 1 - o.margin_px)
      return false;
  }
  return true;
}

}  // namespace activemap::slam::nbv
