#include "activemap/slam/objects/tight_box.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "activemap/slam/geometry/footprint.hpp"

namespace activemap::slam::objects {

std::vector<double> yaw_candidates(int n, double lo, double hi) {
  std::vector<double> out;
  if (n <= 0) return out;
  out.reserve(n);
  for (int k = 0; k < n; ++k) out.push_back(lo + (hi - lo) * k / n);
  return out;
}

Eigen::Matrix3d table_aligned_rotation(const Eigen::Vector3d& table_normal, double yaw) {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  if (table_normal.allFinite() && table_normal.norm() > 1e-12) n = table_normal.normalized();
  const Eigen::Matrix3d R_min =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
  return R_min * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

bool stand_on_table(OrientedBox* b, const Eigen::Vector3d& n, double d) {
  const Eigen::Vector3d up = b->R_world_object.col(2);
  const double height = n.dot(b->centre) + d;  // of the centre above the table
  const double top = height + b->half_extents.z();
  if (!(top > 0.0) || !(up.dot(n) > 1e-9)) return false;
  const double half = 0.5 * top;
  b->centre += (half - height) * up / up.dot(n);
  b->half_extents.z() = half;
  return true;
}

std::optional<OrientedBox> tight_box(const std::vector<Eigen::Vector3d>& points_world,
                                     const Eigen::Matrix3d& R) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  bool any = false;
  for (const auto& p : points_world) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = R.transpose() * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    any = true;
  }
  if (!any || !R.allFinite()) return std::nullopt;
  OrientedBox b;
  b.R_world_object = R;
  b.centre = R * (0.5 * (lo + hi));
  b.half_extents = 0.5 * (hi - lo);
  return b;
}

std::optional<double> min_area_rect_yaw(const std::vector<Eigen::Vector3d>& points_world,
                                        const Eigen::Vector3d& table_normal) {
  const Eigen::Matrix3d R_t = table_aligned_rotation(table_normal, 0.0);
  std::vector<Eigen::Vector2d> top;
  for (const auto& p : points_world)
    if (p.allFinite()) top.push_back((R_t.transpose() * p).head<2>());
  if (top.size() < 3) return std::nullopt;
  const OrientedRect2 rect = min_area_rect(top);
  if (!std::isfinite(rect.yaw)) return std::nullopt;
  return rect.yaw;
}

}  // namespace activemap::slam::objects
