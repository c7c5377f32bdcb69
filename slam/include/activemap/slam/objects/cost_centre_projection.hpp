#pragma once
// Term 1 of SPEC 2.6, the position term:
//   r = (pi(T_camera_world t) - o) / sigma        (2 residuals, px / px)
// t = the object centre (x[0..2]), o = the detection box centre, sigma = 4 px.
// Robust loss (in optimise_object): Huber at 10 px, i.e. 10 / sigma in these units.
#include <ceres/autodiff_cost_function.h>

#include "activemap/slam/objects/object_parameters.hpp"

namespace activemap::slam::objects {

struct CentreProjectionCost {
  CentreProjectionCost(const Isometry3& T_world_camera, const PinholeCamera& camera,
                       const Eigen::Vector2d& box_centre_px, double sigma_px = 4.0)
      : cam(T_world_camera, camera), o(box_centre_px), sigma(sigma_px) {}

  template <typename T>
  bool operator()(const T* x, T* r) const {
    T uv[2];
    cam.project(x, uv);
    r[0] = (uv[0] - T(o.x())) / T(sigma);
    r[1] = (uv[1] - T(o.y())) / T(sigma);
    return true;
  }

  static ceres::CostFunction* create(const Isometry3& T_world_camera, const PinholeCamera& camera,
                                     const Eigen::Vector2d& box_centre_px, double sigma_px = 4.0) {
    return new ceres::AutoDiffCostFunction<CentreProjectionCost, 2, kObjectParameterCount>(
        new CentreProjectionCost(T_world_camera, camera, box_centre_px, sigma_px));
  }

  detail::FixedCamera cam;
  Eigen::Vector2d o;
  double sigma;
};

}  // namespace activemap::slam::objects
