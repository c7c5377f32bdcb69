#pragma once
// Term 2 of SPEC 2.6, the scale term, for one object point p (world):
//   q = R_world_object^T (p - t)                  (the point in the object frame)
//   r_a = max(|q_a| - s_a, 0) / sigma,  a = x, y, z   (3 residuals, m / m)
// s = exp(x[6..8]) the half extents, sigma = 5 mm. Zero for a point inside the box.
// Robust loss (in optimise_object): Cauchy at 2 cm, i.e. 2 cm / sigma in these units.
#include <ceres/autodiff_cost_function.h>
#include <ceres/jet.h>
#include <ceres/sized_cost_function.h>

#include <array>
#include <cmath>
#include <memory>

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

// The same residuals with their Jacobian written out (issue 18): the optimisation's points
// term is 500 blocks evaluated at the same parameters, and autodiff rebuilt the rotation and
// its derivatives (six sines and cosines of 9-dual numbers) in every one. Here the blocks of
// one problem share a RotationCache: R and its three partial derivatives once per parameter
// value. Equal to PointInsideCost up to rounding (tests/slam/objects/test_cost_functors.cpp).
// The cache is not thread-safe: one problem, one thread (optimise_object solves with one).
class PointInsideAnalyticCost final : public ceres::SizedCostFunction<3, kObjectParameterCount> {
 public:
  struct RotationCache {
    std::array<double, 3> rpy{std::nan(""), std::nan(""), std::nan("")};
    double R[9] = {}, dR[3][9] = {};  // row-major; dR[j]: d R / d (roll, pitch, yaw)[j]
    void update(const double* x) {
      if (x[3] == rpy[0] && x[4] == rpy[1] && x[5] == rpy[2]) return;
      rpy = {x[3], x[4], x[5]};
      const double cr = std::cos(x[3]), sr = std::sin(x[3]), cp = std::cos(x[4]), sp = std::sin(x[4]),
                   cy = std::cos(x[5]), sy = std::sin(x[5]);
      detail::rotation_rpy(x[3], x[4], x[5], R);
      const double droll[9] = {0, cy * sp * cr + sy * sr, -cy * sp * sr + sy * cr, 0, sy * sp * cr - cy * sr,
                               -sy * sp * sr - cy * cr, 0, cp * cr, -cp * sr};
      const double dpitch[9] = {-cy * sp, cy * cp * sr, cy * cp * cr, -sy * sp, sy * cp * sr,
                                sy * cp * cr, -cp, -sp * sr, -sp * cr};
      const double dyaw[9] = {-sy * cp, -sy * sp * sr - cy * cr, -sy * sp * cr + cy * sr, cy * cp,
                              cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, 0, 0, 0};
      for (int k = 0; k < 9; ++k) {
        dR[0][k] = droll[k];
        dR[1][k] = dpitch[k];
        dR[2][k] = dyaw[k];
      }
    }
  };

  PointInsideAnalyticCost(const Eigen::Vector3d& p_world, double sigma_m, std::shared_ptr<RotationCache> cache)
      : p_(p_world), sigma_(sigma_m), cache_(std::move(cache)) {}

  bool Evaluate(double const* const* parameters, double* r, double** jacobians) const override {
    const double* x = parameters[0];
    cache_->update(x);
    const double* R = cache_->R;
    const double d[3] = {p_.x() - x[0], p_.y() - x[1], p_.z() - x[2]};
    for (int a = 0; a < 3; ++a) {
      const double q = R[0 + a] * d[0] + R[3 + a] * d[1] + R[6 + a] * d[2];  // (R^T d)_a
      const double s = std::exp(x[6 + a]);
      const double excess = std::abs(q) - s;
      const bool out = excess > 0.0;
      r[a] = (out ? excess : 0.0) / sigma_;
      if (!jacobians || !jacobians[0]) continue;
      double* J = jacobians[0] + a * kObjectParameterCount;
      for (int k = 0; k < kObjectParameterCount; ++k) J[k] = 0.0;
      if (!out) continue;
      const double g = (q < 0.0 ? -1.0 : 1.0) / sigma_;  // d|q|/dq, as ceres' abs of a Jet
      for (int k = 0; k < 3; ++k) J[k] = -g * R[3 * k + a];
      for (int j = 0; j < 3; ++j) {
        const double* D = cache_->dR[j];
        J[3 + j] = g * (D[0 + a] * d[0] + D[3 + a] * d[1] + D[6 + a] * d[2]);
      }
      J[6 + a] = -s / sigma_;
    }
    return true;
  }

 private:
  Eigen::Vector3d p_;
  double sigma_;
  std::shared_ptr<RotationCache> cache_;
};

}  // namespace activemap::slam::objects
