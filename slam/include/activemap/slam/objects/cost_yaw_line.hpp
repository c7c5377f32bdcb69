#pragma once
// Term 4 of SPEC 2.6, the yaw term, for one supporting line whose world direction has
// yaw theta_l (supporting_line_yaws: the image segment back-projected onto the plane of
// the horizontal cube edge it matched):
//   r = wrap_90(yaw - theta_l) / sigma,   wrap_90 to [-45 deg, 45 deg)   (1 residual, rad / rad)
// Taken mod 90 deg because a cuboid's x and y edges both give lines. sigma = 2 deg.
// Robust loss (in optimise_object): Huber at 5 deg, i.e. 5 / 2 in these units.
#include <ceres/autodiff_cost_function.h>

#include <cmath>
#include <numbers>

#include "activemap/slam/objects/object_parameters.hpp"

namespace activemap::slam::objects {

namespace detail {
inline double scalar_part(double v) { return v; }
template <typename J>
double scalar_part(const J& v) {
  return v.a;
}
}  // namespace detail

struct YawLineCost {
  explicit YawLineCost(double line_yaw_world, double sigma_rad = 2.0 * std::numbers::pi / 180.0)
      : theta_l(line_yaw_world), sigma(sigma_rad) {}

  template <typename T>
  bool operator()(const T* x, T* r) const {
    constexpr double quarter = 0.5 * std::numbers::pi;
    const T d = x[5] - T(theta_l);
    // Whole quarter turns from the value (piecewise constant: no derivative).
    const double k = std::floor((detail::scalar_part(d) + 0.5 * quarter) / quarter);
    r[0] = (d - T(k * quarter)) / T(sigma);
    return true;
  }

  static ceres::CostFunction* create(double line_yaw_world,
                                     double sigma_rad = 2.0 * std::numbers::pi / 180.0) {
    return new ceres::AutoDiffCostFunction<YawLineCost, 1, kObjectParameterCount>(
        new YawLineCost(line_yaw_world, sigma_rad));
  }

  double theta_l;
  double sigma;
};

}  // namespace activemap::slam::objects
