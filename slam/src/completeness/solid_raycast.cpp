// Ray casting of the map's solids for occlusion tests, and their image boxes.
#include "solid_raycast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace activemap::slam::completeness {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Slab interval of o + t d on |x_axis| <= h; false when empty.
bool slab(double o, double d, double h, double* t0, double* t1) {
  if (std::abs(d) < 1e-15) return std::abs(o) <= h;
  double a = (-h - o) / d, b = (h - o) / d;
  if (a > b) std::swap(a, b);
  *t0 = std::max(*t0, a);
  *t1 = std::min(*t1, b);
  return *t0 <= *t1;
}

}  // namespace

bool ray_solid_interval(const SolidInView& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t0,
                        double* t1) {
  *t0 = -kInf;
  *t1 = kInf;
  if (!s.cylinder) {
    return slab(o.x(), d.x(), s.half.x(), t0, t1) && slab(o.y(), d.y(), s.half.y(), t0, t1) &&
           slab(o.z(), d.z(), s.half.z(), t0, t1);
  }
  if (!slab(o.z(), d.z(), s.half.z(), t0, t1)) return false;
  const double r = s.half.x();
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a < 1e-24) return c <= 0.0;
  const double b = o.x() * d.x() + o.y() * d.y();  // half of the linear coefficient
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double q = std::sqrt(disc);
  *t0 = std::max(*t0, (-b - q) / a);
  *t1 = std::min(*t1, (-b + q) / a);
  return *t0 <= *t1;
}

SolidSet::SolidSet(const ObjectMap& map, const Isometry3& T_camera_world, const PinholeCamera& K) {
  solids_.reserve(map.objects.size());
  for (const auto& o : map.objects) {
    if (!valid_object(o)) continue;
    SolidInView s;
    s.object_id = o.id;
    s.cylinder = o.shape == ObjectShape::cylinder;
    s.half = s.cylinder ? Eigen::Vector3d(o.radius(), o.radius(), o.half_height()) : o.half_extents;
    const Isometry3 T_co = T_camera_world * o.T_world_object();
    s.R_oc = T_co.linear().transpose();
    s.eye_o = -(s.R_oc * T_co.translation());
    s.u0 = s.v0 = kInf;
    s.u1 = s.v1 = -kInf;
    s.min_depth = kInf;
    s.use_box = true;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner((i & 1 ? 1 : -1) * s.half.x(), (i & 2 ? 1 : -1) * s.half.y(),
                                   (i & 4 ? 1 : -1) * s.half.z());
      const Eigen::Vector3d p = T_co * corner;
      s.min_depth = std::min(s.min_depth, p.z());
      if (p.z() <= 1e-9) {
        s.use_box = false;
        continue;
      }
      const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
      s.u0 = std::min(s.u0, u);
      s.u1 = std::max(s.u1, u);
      s.v0 = std::min(s.v0, v);
      s.v1 = std::max(s.v1, v);
    }
    solids_.push_back(s);
  }
}

bool SolidSet::occluded(const Eigen::Vector3d& p_c, const Eigen::Vector2d& uv, int skip_id,
                        double tolerance_m) const {
  const double length = p_c.norm();
  if (!(length > 0.0)) return false;
  const double t_max = 1.0 - tolerance_m / length;
  if (t_max <= 0.0) return false;
  for (const auto& s : solids_) {
    if (s.object_id == skip_id) continue;
    // Every point of the segment before the cell is nearer than the cell in z, and all of
    // it projects onto uv: a solid wholly deeper, or whose image box misses uv, is no
    // obstacle.
    if (s.min_depth >= p_c.z()) continue;
    if (s.use_box && (uv.x() < s.u0 - 1.0 || uv.x() > s.u1 + 1.0 || uv.y() < s.v0 - 1.0 || uv.y() > s.v1 + 1.0))
      continue;
    double t0 = 0, t1 = 0;
    if (!ray_solid_interval(s, s.eye_o, s.R_oc * p_c, &t0, &t1)) continue;
    if (t1 > 0.0 && t0 < t_max) return true;
  }
  return false;
}

bool solid_image_box(const MapObject& object, const Isometry3& T_camera_world, const PinholeCamera& K, double* x1,
                     double* y1, double* x2, double* y2) {
  if (!valid_object(object)) return false;
  const Isometry3 T_co = T_camera_world * object.T_world_object();
  double a = kInf, b = kInf, c = -kInf, d = -kInf;
  bool any = false;
  auto add = [&](const Eigen::Vector3d& p_o) {
    const Eigen::Vector3d p = T_co * p_o;
    if (p.z() <= 1e-6) return;
    const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
    a = std::min(a, u);
    b = std::min(b, v);
    c = std::max(c, u);
    d = std::max(d, v);
    any = true;
  };
  if (object.shape == ObjectShape::cylinder) {
    const double r = object.radius(), h = object.half_height();
    for (int i = 0; i < 24; ++i) {
      const double t = i * 2.0 * std::numbers::pi / 24.0;
      add({r * std::cos(t), r * std::sin(t), h});
      add({r * std::cos(t), r * std::sin(t), -h});
    }
  } else {
    const Eigen::Vector3d& h = object.half_extents;
    for (int i = 0; i < 8; ++i)
      add({(i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z()});
  }
  if (!any) return false;
  *x1 = std::clamp(a, 0.0, static_cast<double>(K.width));
  *y1 = std::clamp(b, 0.0, static_cast<double>(K.height));
  *x2 = std::clamp(c, 0.0, static_cast<double>(K.width));
  *y2 = std::clamp(d, 0.0, static_cast<double>(K.height));
  return *x2 > *x1 && *y2 > *y1;
}

}  // namespace activemap::slam::completeness
