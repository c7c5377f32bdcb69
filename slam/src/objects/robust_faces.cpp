#include "activemap/slam/objects/robust_faces.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::slam::objects {
namespace {
double median(std::vector<double> v) {
  const size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  if (v.size() % 2 == 1) return v[k];
  const double hi = v[k];
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k)));
}
}  // namespace

RobustFacesResult robust_cuboid_faces(const OrientedBox& box,
                                      const std::vector<Eigen::Vector3d>& points_world,
                                      const RobustFacesOptions& o) {
  RobustFacesResult out;
  out.box = box;
  const Eigen::Vector3d h = box.half_extents;
  if (!h.allFinite() || !(h.minCoeff() > 0.0) || !box.centre.allFinite()) return out;
  std::vector<Eigen::Vector3d> local;
  local.reserve(points_world.size());
  for (const auto& p : points_world)
    if (p.allFinite()) local.push_back(box.R_world_object.transpose() * (p - box.centre));
  // Face bounds in the object frame: lo[a] = -h[a], hi[a] = +h[a]; the bottom (-z) is kept.
  Eigen::Vector3d lo = -h, hi = h;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {+1, -1}) {
      if (axis == 2 && sign < 0) continue;
      const double plane = sign * h[axis];
      const int b = (axis + 1) % 3, c = (axis + 2) % 3;
      std::vector<double> on_face;
      for (const auto& q : local) {
        if (std::abs(q[axis] - plane) > o.band_m) continue;
        if (std::abs(q[b]) > o.inner_fraction * h[b] || std::abs(q[c]) > o.inner_fraction * h[c])
          continue;
        on_face.push_back(q[axis]);
      }
      if (static_cast<int>(on_face.size()) < o.min_points) continue;
      const double m = median(std::move(on_face));
      if (std::abs(m - plane) > o.max_shift_m) continue;
      (sign > 0 ? hi : lo)[axis] = m;
      ++out.faces_moved;
    }
  }
  const Eigen::Vector3d half = 0.5 * (hi - lo);
  if (!(half.minCoeff() >= o.min_half_extent_m)) {
    out.faces_moved = 0;
    return out;
  }
  out.box.half_extents = half;
  out.box.centre = box.centre + box.R_world_object * (0.5 * (hi + lo));
  return out;
}

}  // namespace activemap::slam::objects
