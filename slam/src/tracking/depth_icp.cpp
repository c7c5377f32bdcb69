#include "activemap/slam/tracking/depth_icp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace activemap::slam::tracking {

double PointToPlane::residual(const Isometry3& T) const { return n_w.dot(T * p_c - v_w); }

Eigen::Matrix<double, 1, 6> PointToPlane::jacobian(const Isometry3& T) const {
  Eigen::Matrix<double, 1, 6> J;
  J.head<3>() = p_c.cross(T.rotation().transpose() * n_w).transpose();
  J.tail<3>() = n_w.transpose();
  return J;
}

Isometry3 apply_pose_update(const Isometry3& T, const Vector6& delta) {
  Isometry3 out = T;
  const Eigen::Vector3d w = delta.head<3>();
  const double angle = w.norm();
  if (angle > 1e-15) out.linear() = T.rotation() * Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  out.translation() = T.translation() + delta.tail<3>();
  return out;
}

namespace {
struct Accumulated {
  Matrix6 H = Matrix6::Zero();
  Vector6 g = Vector6::Zero();
  int inliers = 0, candidates = 0;
  double sq_sum = 0.0;  // of the inliers' residuals, m^2
};

// One Gauss-Newton linearisation at T over the pairs of one level.
Accumulated linearise(const DepthLevel& ref, const Isometry3& T_world_ref, const DepthLevel& cur,
                      const Isometry3& T, double max_dist, const DepthIcpOptions& o) {
  Accumulated a;
  const Isometry3 T_ref_cur = T_world_ref.inverse() * T;
  const Eigen::Matrix3d R_ref_cur = T_ref_cur.rotation();
  const Eigen::Matrix3d R_w_ref = T_world_ref.rotation();
  const Eigen::Matrix3d Rt = T.rotation().transpose();
  const double cos_max = std::cos(o.max_normal_angle_rad);
  const auto& K = ref.K;
  const int stride = std::max(1, o.pixel_stride);
  for (int y = 0; y < cur.vertex.rows; y += stride) {
    const auto* pv = cur.vertex.ptr<cv::Vec3f>(y);
    const auto* pn = cur.normal.ptr<cv::Vec3f>(y);
    for (int x = 0; x < cur.vertex.cols; x += stride) {
      if (!std::isfinite(pn[x][0])) continue;
      ++a.candidates;
      const Eigen::Vector3d p_c(pv[x][0], pv[x][1], pv[x][2]);
      const Eigen::Vector3d q = T_ref_cur * p_c;
      if (q.z() <= 1e-6) continue;
      const int u = static_cast<int>(std::lround(K.fx * q.x() / q.z() + K.cx));
      const int v = static_cast<int>(std::lround(K.fy * q.y() / q.z() + K.cy));
      if (u < 0 || v < 0 || u >= ref.vertex.cols || v >= ref.vertex.rows) continue;
      const cv::Vec3f rn = ref.normal.at<cv::Vec3f>(v, u);
      if (!std::isfinite(rn[0])) continue;
      const cv::Vec3f rv = ref.vertex.at<cv::Vec3f>(v, u);
      const Eigen::Vector3d v_ref(rv[0], rv[1], rv[2]), n_ref(rn[0], rn[1], rn[2]);
      if ((q - v_ref).norm() > max_dist) continue;
      const Eigen::Vector3d n_c(pn[x][0], pn[x][1], pn[x][2]);
      if ((R_ref_cur * n_c).dot(n_ref) < cos_max) continue;
      const double r = n_ref.dot(q - v_ref);
      const double sigma = o.sigma_a_m + o.sigma_b_per_m * p_c.z() * p_c.z();
      const double e = std::abs(r) / sigma;
      const double w = (e <= o.huber ? 1.0 : o.huber / e) / (sigma * sigma);
      const Eigen::Vector3d n_w = R_w_ref * n_ref;
      Eigen::Matrix<double, 6, 1> J;
      J.head<3>() = p_c.cross(Rt * n_w);
      J.tail<3>() = n_w;
      a.H.noalias() += w * J * J.transpose();
      a.g.noalias() += w * r * J;
      ++a.inliers;
      a.sq_sum += r * r;
    }
  }
  return a;
}

template <typename V>
double at_level(const V& v, size_t level, double fallback) {
  if (v.empty()) return fallback;
  return static_cast<double>(v[std::min(level, v.size() - 1)]);
}
}  // namespace

DepthIcpResult align_depth(const DepthPyramid& reference, const Isometry3& T_world_reference,
                           const DepthPyramid& current, const Isometry3& T_initial, const DepthIcpOptions& o) {
  DepthIcpResult out;
  out.T_world_camera = T_initial;
  const size_t levels = std::min(reference.levels.size(), current.levels.size());
  if (levels == 0) {
    out.why = "no depth";
    return out;
  }
  Isometry3 T = T_initial;
  Accumulated last;
  for (size_t l = levels; l-- > 0;) {
    const DepthLevel& ref = reference.levels[l];
    const DepthLevel& cur = current.levels[l];
    if (ref.vertex.size() != cur.vertex.size()) {
      out.why = "depth pyramids of different sizes";
      return out;
    }
    const int iterations = static_cast<int>(at_level(o.iterations, l, 5));
    const double max_dist = at_level(o.max_distance_m, l, 0.05);
    for (int it = 0; it < iterations; ++it) {
      const Accumulated a = linearise(ref, T_world_reference, cur, T, max_dist, o);
      if (a.inliers < 6) {
        last = a;
        break;
      }
      // Levenberg damping keeps a poorly constrained direction from jumping.
      Matrix6 A = a.H;
      A.diagonal() += 1e-6 * a.H.diagonal().cwiseMax(1.0);
      const Vector6 delta = A.ldlt().solve(-a.g);
      if (!delta.allFinite()) {
        out.why = "diverged";
        return out;
      }
      T = apply_pose_update(T, delta);
      last = a;
      if (delta.norm() < o.converged_step) break;
    }
  }
  // The information at the final pose, finest level.
  last = linearise(reference.levels[0], T_world_reference, current.levels[0], T, at_level(o.max_distance_m, 0, 0.05), o);
  out.T_world_camera = T;
  out.inliers = last.inliers;
  out.candidates = last.candidates;
  out.inlier_fraction = last.candidates > 0 ? static_cast<double>(last.inliers) / last.candidates : 0.0;
  out.rms_m = last.inliers > 0 ? std::sqrt(last.sq_sum / last.inliers) : 0.0;
  const double scale = last.inliers > o.effective_samples ? o.effective_samples / last.inliers : 1.0;
  out.information = scale * 0.5 * (last.H + last.H.transpose());
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig(out.information);
  out.min_eigenvalue = eig.eigenvalues().minCoeff();
  if (!T.matrix().allFinite()) {
    out.why = "diverged";
  } else if (last.inliers < o.min_inliers) {
    out.why = "too few depth pairs";
  } else if (out.inlier_fraction < o.min_inlier_fraction) {
    out.why = "too little overlap";
  } else if (!(out.min_eigenvalue >= o.min_eigenvalue)) {
    out.why = "geometry too plain (degenerate)";
  } else {
    out.ok = true;
  }
  return out;
}

}  // namespace activemap::slam::tracking
