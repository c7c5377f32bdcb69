#pragma once
// Term 5 of SPEC 2.6, the roll/pitch term: the object's z axis z_o = R_world_object e_z
// against the table normal n (unit),
//   r = (z_o x n) / sigma                         (3 residuals; |r| = sin(angle) / sigma)
// sigma = 1 deg (in rad). The cross product is smooth at zero angle, where the angle
// itself (acos) is not; sin(angle) ~ angle for the small angles this term sees.
#include <ceres/autodiff_cost_function.h>

#include <numbers>

#include "activemap/slam/objects/object_parameters.hpp"

namespace activemap::slam::objects {

struct TableNormalCost {
  explicit TableNormalCost(const Eigen::Vector3d& table_normal,
                           double sigma_rad = std::numbers::pi / 180.0)
      : n(table_normal.normalized()), sigma(sigma_rad) {}

  template <typename T>
  bool operator()(const T* x, T* r) const {
    T R[9];
    detail::rotation_rpy(x[3], x[4], x[5], R);
    const T z[3] = {R[2], R[5], R[8]};  // third column
    r[0] = (z[1] * T(n.z()) - z[2] * T(n.y())) / T(sigma);
    r[1] = (z[2] * T(n.x()) - z[0] * T(n.z())) / T(sigma);
    r[2] = (z[0] * T(n.y()) - z[1] * T(n.x())) / T(sigma);
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector3d& table_normal,
                                     double sigma_rad = std::numbers::pi / 180.0) {
    return new ceres::AutoDiffCostFunction<TableNormalCost, 3, kObjectParameterCount>(
        new TableNormalCost(table_normal, sigma_rad));
  }

  Eigen::Vector3d n;
  double sigma;
};

}  // namespace activemap::slam::objects
