#pragma once
// Term 2 of SPEC 2.6, the scale term, for one object point p (world):
//   q = R_world_object^T (p - t)                  (the point in the object frame)
//   r_a = max(|q_a| - s_a, 0) / sigma,  a = x, y, z   (3 residuals, m / m)
// s = exp(x[6..8]) the half extents, sigma = 5 mm. Zero for a point inside the box.
// Robust loss (in optimise_object): Cauchy at 2 cm, i.e. 2 cm / sigma in these units.
#include <ceres/autodiff_cost_function.h>
#include <ceres/jet.h>

#include "activemap/slam/objects/object_parameters.hpp"

namespace activemap::slam::objects {

struct PointInsideCost {
  explicit PointInsideCost(const Eigen::Vector3d& p_world, double sigma_m = 0.005)
      : p(p_world), sigma(sigma_m) {}

  template <typename T>
  bool operator()(const T* x, T* r) const {
    using std::abs;
    using std::exp;
    T R[9];
    detail::rotation_rpy(x[3], x[4], x[5], R);
    const T d[3] = {T(p.x()) - x[0], T(p.y()) - x[1], T(p.z()) - x[2]};
    for (int a = 0; a < 3; ++a) {
      const T q = R[0 + a] * d[0] + R[3 + a] * d[1] + R[6 + a] * d[2];  // (R^T d)_a
      const T excess = abs(q) - exp(x[6 + a]);
      r[a] = (excess > T(0) ? excess : T(0)) / T(sigma);
    }
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector3d& p_world, double sigma_m = 0.005) {
    return new ceres::AutoDiffCostFunction<PointInsideCost, 3, kObjectParameterCount>(
        new PointInsideCost(p_world, sigma_m));
  }

  Eigen::Vector3d p;
  double sigma;
};

}  // namespace activemap::slam::objects
