#pragma once
// Ceres cost functors of tracking and local bundle adjustment (auto-differentiated).
// A camera pose is 6 parameters: the rotation vector (angle-axis, rad) and translation (m)
// of T_world_camera, p = [w; t]; a point is its world position X_w (m).
// Camera coordinates: X_c = R(w)^T (X_w - t); projection: u = fx x_c / z_c + cx, v = fy y_c / z_c + cy.
#include <Eigen/Core>
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::tracking {

using PoseParams = Eigen::Matrix<double, 6, 1>;
PoseParams pose_to_params(const Isometry3& T_world_camera);
Isometry3 params_to_pose(const PoseParams& p);

template <typename T>
void world_to_camera(const T* pose, const T* X_w, T* X_c) {
  const T d[3] = {X_w[0] - pose[3], X_w[1] - pose[4], X_w[2] - pose[5]};
  const T w_inv[3] = {-pose[0], -pose[1], -pose[2]};
  ceres::AngleAxisRotatePoint(w_inv, d, X_c);
}

// Reprojection residual of one observation without depth, r (2):
//   r = [(fx x_c/z_c + cx - u) / sigma_px, (fy y_c/z_c + cy - v) / sigma_px]
// Parameters: pose (6), point (3).
struct ReprojectionCost {
  ReprojectionCost(const PinholeCamera& K, double u, double v, double sigma_px)
      : fx(K.fx), fy(K.fy), cx(K.cx), cy(K.cy), u(u), v(v), inv_sigma(1.0 / sigma_px) {}
  template <typename T>
  bool operator()(const T* pose, const T* X_w, T* r) const {
    T X_c[3];
    world_to_camera(pose, X_w, X_c);
    if (X_c[2] < T(1e-6)) X_c[2] = T(1e-6);  // behind the camera: large but finite residual
    r[0] = (T(fx) * X_c[0] / X_c[2] + T(cx) - T(u)) * T(inv_sigma);
    r[1] = (T(fy) * X_c[1] / X_c[2] + T(cy) - T(v)) * T(inv_sigma);
    return true;
  }
  static ceres::CostFunction* create(const PinholeCamera& K, double u, double v, double sigma_px) {
    return new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 6, 3>(new ReprojectionCost(K, u, v, sigma_px));
  }
  double fx, fy, cx, cy, u, v, inv_sigma;
};

// Reprojection residual with measured depth d (m), r (3):
//   r = [(fx x_c/z_c + cx - u) / sigma_px, (fy y_c/z_c + cy - v) / sigma_px, (z_c - d) / sigma_z]
// Parameters: pose (6), point (3).
struct ReprojectionDepthCost {
  ReprojectionDepthCost(const PinholeCamera& K, double u, double v, double d, double sigma_px, double sigma_z)
      : fx(K.fx), fy(K.fy), cx(K.cx), cy(K.cy), u(u), v(v), d(d), inv_sigma(1.0 / sigma_px),
        inv_sigma_z(1.0 / sigma_z) {}
  template <typename T>
  bool operator()(const T* pose, const T* X_w, T* r) const {
    T X_c[3];
    world_to_camera(pose, X_w, X_c);
    const T z = X_c[2] < T(1e-6) ? T(1e-6) : X_c[2];
    r[0] = (T(fx) * X_c[0] / z + T(cx) - T(u)) * T(inv_sigma);
    r[1] = (T(fy) * X_c[1] / z + T(cy) - T(v)) * T(inv_sigma);
    r[2] = (X_c[2] - T(d)) * T(inv_sigma_z);
    return true;
  }
  static ceres::CostFunction* create(const PinholeCamera& K, double u, double v, double d, double sigma_px,
                                     double sigma_z) {
    return new ceres::AutoDiffCostFunction<ReprojectionDepthCost, 3, 6, 3>(
        new ReprojectionDepthCost(K, u, v, d, sigma_px, sigma_z));
  }
  double fx, fy, cx, cy, u, v, d, inv_sigma, inv_sigma_z;
};

// Odometry prior on a pose, r (6):
//   e = [Log(R_p^T R(w)) (rad); t - t_p (m)],   r = L e,   L^T L = covariance^-1
// Parameters: pose (6).
struct PosePriorCost {
  PosePriorCost(const Isometry3& T_prior, const Eigen::Matrix<double, 6, 6>& covariance);
  template <typename T>
  bool operator()(const T* pose, T* r) const {
    T q[4], qp_inv[4], dq[4], e[6];
    ceres::AngleAxisToQuaternion(pose, q);
    for (int k = 0; k < 4; ++k) qp_inv[k] = T(q_prior_inv[k]);
    ceres::QuaternionProduct(qp_inv, q, dq);  // R_p^T R
    if (dq[0] < T(0)) for (int k = 0; k < 4; ++k) dq[k] = -dq[k];
    ceres::QuaternionToAngleAxis(dq, e);
    for (int k = 0; k < 3; ++k) e[3 + k] = pose[3 + k] - T(t_prior[k]);
    for (int i = 0; i < 6; ++i) {
      r[i] = T(0);
      for (int j = 0; j < 6; ++j) r[i] += T(L(i, j)) * e[j];
    }
    return true;
  }
  static ceres::CostFunction* create(const Isometry3& T_prior, const Eigen::Matrix<double, 6, 6>& covariance) {
    return new ceres::AutoDiffCostFunction<PosePriorCost, 6, 6>(new PosePriorCost(T_prior, covariance));
  }
  // The same residual from the information matrix (covariance^-1), which may be singular
  // (a depth alignment that leaves directions unconstrained): L = sqrt(Lambda) V^T with
  // information = V Lambda V^T, negative eigenvalues clamped to 0.
  static ceres::CostFunction* create_from_information(const Isometry3& T_prior,
                                                      const Eigen::Matrix<double, 6, 6>& information);
  double q_prior_inv[4];  // w x y z
  double t_prior[3];
  Eigen::Matrix<double, 6, 6> L;

 private:
  PosePriorCost() = default;
  void set_prior(const Isometry3& T_prior);
};

// A measured relative pose between two keyframes a and b (the depth alignment of b to a),
// r (6):
//   T_ab = T_a^-1 T_b = (R_a^T R_b, R_a^T (t_b - t_a)),
//   e = [Log(R_m^T R_ab) (rad, b's frame); t_ab - t_m (m, a's frame)],   r = L e
// with the measurement T_m = (R_m, t_m) and L^T L its information matrix.
// Parameters: pose a (6), pose b (6).
struct RelativePoseCost {
  RelativePoseCost(const Isometry3& T_a_b_measured, const Eigen::Matrix<double, 6, 6>& information);
  template <typename T>
  bool operator()(const T* pa, const T* pb, T* r) const {
    T qa[4], qb[4], qa_inv[4], qab[4], qm_inv[4], dq[4], e[6];
    ceres::AngleAxisToQuaternion(pa, qa);
    ceres::AngleAxisToQuaternion(pb, qb);
    qa_inv[0] = qa[0];
    for (int k = 1; k < 4; ++k) qa_inv[k] = -qa[k];
    ceres::QuaternionProduct(qa_inv, qb, qab);  // R_a^T R_b
    for (int k = 0; k < 4; ++k) qm_inv[k] = T(q_measured_inv[k]);
    ceres::QuaternionProduct(qm_inv, qab, dq);  // R_m^T R_ab
    if (dq[0] < T(0)) for (int k = 0; k < 4; ++k) dq[k] = -dq[k];
    ceres::QuaternionToAngleAxis(dq, e);
    const T d[3] = {pb[3] - pa[3], pb[4] - pa[4], pb[5] - pa[5]};
    T t_ab[3];
    ceres::QuaternionRotatePoint(qa_inv, d, t_ab);
    for (int k = 0; k < 3; ++k) e[3 + k] = t_ab[k] - T(t_measured[k]);
    for (int i = 0; i < 6; ++i) {
      r[i] = T(0);
      for (int j = 0; j < 6; ++j) r[i] += T(L(i, j)) * e[j];
    }
    return true;
  }
  static ceres::CostFunction* create(const Isometry3& T_a_b_measured, const Eigen::Matrix<double, 6, 6>& information) {
    return new ceres::AutoDiffCostFunction<RelativePoseCost, 6, 6, 6>(
        new RelativePoseCost(T_a_b_measured, information));
  }
  double q_measured_inv[4];  // w x y z
  double t_measured[3];
  Eigen::Matrix<double, 6, 6> L;
};

// sqrt(information) as an upper factor: L^T L = information (PSD; negative eigenvalues
// clamped to 0).
Eigen::Matrix<double, 6, 6> information_sqrt(const Eigen::Matrix<double, 6, 6>& information);

// Depth noise model for the depth residual: sigma_z(d) = a + b d^2 (m). The default is
// looser than a Kinect's noise (about 1.5 mm + 2.8 mm/m^2): it also absorbs the RGB/depth
// time offset and registration error (docs/tracking.md, measured on TUM fr1).
struct DepthNoise {
  double a = 0.005, b = 0.02;
  double sigma(double d) const { return a + b * d * d; }
};

}  // namespace activemap::slam::tracking
