#pragma once
// Term 3 of SPEC 2.6, the tightness term (CubeSLAM's camera-object error): the 2D box of
// the 8 projected cuboid corners against the detection box,
//   r = (min u - x1, min v - y1, max u - x2, max v - y2) / sigma     (4 residuals, px / px)
// sigma = 4 px. A side of the detection within 10 px of the image border (truncated by
// the image), or one an occluder cuts (`occluded`, beyond SPEC), gives a zero residual.
// No robust loss (SPEC gives none).
#include <ceres/autodiff_cost_function.h>

#include <array>

#include "activemap/slam/objects/image_box.hpp"
#include "activemap/slam/objects/object_parameters.hpp"

namespace activemap::slam::objects {

struct TightnessCost {
  TightnessCost(const Isometry3& T_world_camera, const PinholeCamera& camera,
                const ImageBox& detection, double sigma_px = 4.0, double border_px = 10.0,
                const std::array<bool, 4>& occluded = {false, false, false, false})
      : cam(T_world_camera, camera), box(detection), sigma(sigma_px) {
    use[0] = detection.x1 > border_px && !occluded[0];
    use[1] = detection.y1 > border_px && !occluded[1];
    use[2] = detection.x2 < camera.width - 1 - border_px && !occluded[2];
    use[3] = detection.y2 < camera.height - 1 - border_px && !occluded[3];
  }

  template <typename T>
  bool operator()(const T* x, T* r) const {
    using std::exp;
    T R[9];
    detail::rotation_rpy(x[3], x[4], x[5], R);
    const T s[3] = {exp(x[6]), exp(x[7]), exp(x[8])};
    T u[8], v[8];
    for (int i = 0; i < 8; ++i) {
      const T l[3] = {(i & 1) ? s[0] : -s[0], (i & 2) ? s[1] : -s[1], (i & 4) ? s[2] : -s[2]};
      T pw[3];
      for (int k = 0; k < 3; ++k)
        pw[k] = x[k] + R[3 * k] * l[0] + R[3 * k + 1] * l[1] + R[3 * k + 2] * l[2];
      T uv[2];
      cam.project(pw, uv);
      u[i] = uv[0];
      v[i] = uv[1];
    }
    T umin = u[0], vmin = v[0], umax = u[0], vmax = v[0];
    for (int i = 1; i < 8; ++i) {
      if (u[i] < umin) umin = u[i];
      if (v[i] < vmin) vmin = v[i];
      if (u[i] > umax) umax = u[i];
      if (v[i] > vmax) vmax = v[i];
    }
    const T side[4] = {umin - T(box.x1), vmin - T(box.y1), umax - T(box.x2), vmax - T(box.y2)};
    for (int k = 0; k < 4; ++k) r[k] = use[k] ? side[k] / T(sigma) : T(0);
    return true;
  }

  static ceres::CostFunction* create(const Isometry3& T_world_camera, const PinholeCamera& camera,
                                     const ImageBox& detection, double sigma_px = 4.0,
                                     double border_px = 10.0,
                                     const std::array<bool, 4>& occluded = {false, false, false, false}) {
    return new ceres::AutoDiffCostFunction<TightnessCost, 4, kObjectParameterCount>(
        new TightnessCost(T_world_camera, camera, detection, sigma_px, border_px, occluded));
  }

  detail::FixedCamera cam;
  ImageBox box;
  double sigma;
  bool use[4] = {true, true, true, true};  // left, top, right, bottom
};

}  // namespace activemap::slam::objects
