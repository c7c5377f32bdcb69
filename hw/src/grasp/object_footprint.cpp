#include "object_footprint.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::hw::grasp {

UprightSolid upright_solid(const slam::MapObject& o) {
  UprightSolid s;
  const Eigen::Matrix3d R = o.T_world_object().linear();
  const Eigen::Vector3d& h = o.half_extents;
  int up = 2;
  if (o.shape != slam::ObjectShape::cylinder) {
    for (int i = 0; i < 3; ++i)
      if (std::abs(R(2, i)) > std::abs(R(2, up))) up = i;
  }
  s.half_height = h[up];
  s.top_z = o.centre.z();
  for (int i = 0; i < 3; ++i) s.top_z += std::abs(R(2, i)) * h[i];
  if (o.shape == slam::ObjectShape::cylinder) {
    s.horizontal_axis[0] = Eigen::Vector2d(1, 0);
    s.horizontal_axis[1] = Eigen::Vector2d(0, 1);
    s.horizontal_half[0] = s.horizontal_half[1] = o.radius();
    return s;
  }
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    if (i == up) continue;
    Eigen::Vector2d a(R(0, i), R(1, i));
    if (a.norm() < 1e-9) a = Eigen::Vector2d(1, 0);
    s.horizontal_axis[k] = a.normalized();
    s.horizontal_half[k] = h[i];
    ++k;
  }
  return s;
}

FootprintShape footprint_of(const slam::MapObject& o) {
  FootprintShape f;
  f.centre = o.centre.head<2>();
  if (o.shape == slam::ObjectShape::cylinder) {
    f.disc = true;
    f.half[0] = o.radius();
    return f;
  }
  const UprightSolid s = upright_solid(o);
  for (int i = 0; i < 2; ++i) {
    f.axis[i] = s.horizontal_axis[i];
    f.half[i] = s.horizontal_half[i];
  }
  return f;
}

double distance_to_footprint(const Eigen::Vector2d& p, const FootprintShape& f) {
  const Eigen::Vector2d d = p - f.centre;
  if (f.disc) return std::max(0.0, d.norm() - f.half[0]);
  const double u = std::max(0.0, std::abs(d.dot(f.axis[0])) - f.half[0]);
  const double v = std::max(0.0, std::abs(d.dot(f.axis[1])) - f.half[1]);
  return std::hypot(u, v);
}

double finger_clearance(const slam::Isometry3& T_world_ee, const GripperGeometry& g,
                        const std::vector<FootprintShape>& neighbours) {
  double best = 1.0;
  const double x_in = 0.5 * g.max_opening_m;
  const double x_out = x_in + g.pad_thickness_m;
  const double y0 = g.pad_centre_y_m - 0.5 * g.pad_width_m, y1 = g.pad_centre_y_m + 0.5 * g.pad_width_m;
  const double z = g.pad_front_z_m - 0.5 * g.pad_length_m;
  for (double sign : {-1.0, 1.0}) {
    for (double x : {x_in, 0.5 * (x_in + x_out), x_out}) {
      for (double y : {y0, 0.5 * (y0 + y1), y1}) {
        const Eigen::Vector3d p = T_world_ee * Eigen::Vector3d(sign * x, y, z);
        for (const auto& n : neighbours) best = std::min(best, distance_to_footprint(p.head<2>(), n));
      }
    }
  }
  return best;
}

}  // namespace activemap::hw::grasp
