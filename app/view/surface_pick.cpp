#include "surface_pick.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace activemap::app::view {

const char* source_name(SurfaceHit::Source s) {
  return s == SurfaceHit::Source::depth ? "depth" : s == SurfaceHit::Source::map_object ? "map object" : "table";
}

std::optional<double> ray_hits_object(const Eigen::Vector3d& o_world, const Eigen::Vector3d& d_world,
                                      const slam::MapObject& object) {
  if (!slam::valid_object(object) || object.shape == slam::ObjectShape::unknown) return std::nullopt;
  const slam::Isometry3 T_object_world = object.T_world_object().inverse();
  const Eigen::Vector3d o = T_object_world * o_world;
  const Eigen::Vector3d d = T_object_world.linear() * d_world;
  const Eigen::Vector3d& h = object.half_extents;
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  // Slabs: x, y, z for a cuboid; z only for a cylinder (then its round side).
  const int slabs_from = object.shape == slam::ObjectShape::cylinder ? 2 : 0;
  for (int k = slabs_from; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(o[k]) > h[k]) return std::nullopt;
      continue;
    }
    double t0 = (-h[k] - o[k]) / d[k], t1 = (h[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  if (object.shape == slam::ObjectShape::cylinder) {
    // |o_xy + t d_xy| <= r
    const double r = object.radius();
    const double a = d.head<2>().squaredNorm(), b = 2.0 * o.head<2>().dot(d.head<2>()),
                 c = o.head<2>().squaredNorm() - r * r;
    if (a < 1e-12) {
      if (c > 0.0) return std::nullopt;
    } else {
      const double disc = b * b - 4.0 * a * c;
      if (disc < 0.0) return std::nullopt;
      const double s = std::sqrt(disc);
      t_near = std::max(t_near, (-b - s) / (2.0 * a));
      t_far = std::min(t_far, (-b + s) / (2.0 * a));
    }
  }
  if (t_near > t_far || t_near <= 0.0) return std::nullopt;
  return t_near;
}

std::optional<SurfaceHit> surface_at_pixel(const slam::PinholeCamera& K, const slam::Isometry3& T_world_camera,
                                           const cv::Mat& depth, const slam::ObjectMap& map, double u, double v,
                                           const SurfacePickOptions& opt) {
  if (!std::isfinite(u) || !std::isfinite(v) || u < -0.5 || v < -0.5 || u >= K.width - 0.5 || v >= K.height - 0.5)
    return std::nullopt;
  const Eigen::Vector3d ray_c = K.backproject(u, v, 1.0);  // z = 1
  const Eigen::Vector3d origin = T_world_camera.translation();
  const Eigen::Vector3d dir = (T_world_camera.linear() * ray_c).normalized();
  if (opt.use_depth && depth.type() == CV_32FC1 && depth.cols == K.width && depth.rows == K.height) {
    const int x = std::clamp(static_cast<int>(std::lround(u)), 0, K.width - 1);
    const int y = std::clamp(static_cast<int>(std::lround(v)), 0, K.height - 1);
    const float z = depth.at<float>(y, x);
    if (std::isfinite(z) && z >= opt.min_depth_m && z <= opt.max_depth_m) {
      SurfaceHit hit;
      hit.source = SurfaceHit::Source::depth;
      hit.point_world = T_world_camera * (ray_c * static_cast<double>(z));
      hit.range_m = (hit.point_world - origin).norm();
      return hit;
    }
  }
  std::optional<SurfaceHit> best;
  for (const slam::MapObject& o : map.objects) {
    const auto t = ray_hits_object(origin, dir, o);
    if (!t || (best && *t >= best->range_m)) continue;
    best = SurfaceHit{SurfaceHit::Source::map_object, origin + *t * dir, *t, o.id};
  }
  if (opt.have_table) {
    const double n_dot_d = map.table.normal.dot(dir);
    const double h0 = map.table.height_at(origin);
    if (std::abs(n_dot_d) > 1e-12) {
      const double t = -h0 / n_dot_d;
      if (t > 0.0 && (!best || t < best->range_m))
        best = SurfaceHit{SurfaceHit::Source::table, origin + t * dir, t, -1};
    }
  }
  return best;
}

}  // namespace activemap::app::view
