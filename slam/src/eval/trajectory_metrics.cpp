#include "activemap/slam/eval/trajectory_metrics.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace activemap::slam::eval {

std::optional<Isometry3> align_rigid(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst) {
  if (src.size() != dst.size() || src.size() < 3) return std::nullopt;
  const Eigen::Index n = static_cast<Eigen::Index>(src.size());
  Eigen::Matrix3Xd A(3, n), B(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A.col(i) = src[static_cast<size_t>(i)];
    B.col(i) = dst[static_cast<size_t>(i)];
  }
  // Degenerate (all points on a line): the rotation about that line is not determined.
  const Eigen::Vector3d mean = A.rowwise().mean();
  const Eigen::Matrix3d C = (A.colwise() - mean) * (A.colwise() - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  if (es.eigenvalues()(1) <= 1e-12 * std::max(1.0, es.eigenvalues()(2))) return std::nullopt;
  const Eigen::Matrix4d M = Eigen::umeyama(A, B, false);
  if (!M.allFinite()) return std::nullopt;
  Isometry3 T = Isometry3::Identity();
  T.matrix() = M;
  return T;
}

std::optional<Isometry3> interpolate_pose(const std::vector<StampedPose>& truth, double t, double max_gap_s) {
  if (truth.empty()) return std::nullopt;
  auto it = std::lower_bound(truth.begin(), truth.end(), t, [](const StampedPose& p, double v) { return p.t < v; });
  if (it != truth.end() && std::abs(it->t - t) < 1e-9) return it->T;
  if (it == truth.begin() || it == truth.end()) return std::nullopt;
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  if (b.t - a.t > max_gap_s) return std::nullopt;
  const double s = (t - a.t) / (b.t - a.t);
  Isometry3 T = Isometry3::Identity();
  T.translation() = (1.0 - s) * a.T.translation() + s * b.T.translation();
  T.linear() = Eigen::Quaterniond(a.T.rotation()).slerp(s, Eigen::Quaterniond(b.T.rotation())).toRotationMatrix();
  return T;
}

TrajectoryPair associate(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& truth,
                         double max_gap_s) {
  std::vector<StampedPose> sorted = truth;
  std::sort(sorted.begin(), sorted.end(), [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
  TrajectoryPair p;
  for (const auto& e : estimate) {
    const auto g = interpolate_pose(sorted, e.t, max_gap_s);
    if (!g) continue;
    p.estimate.push_back(e);
    p.truth.push_back({e.t, *g});
  }
  return p;
}

namespace {
double rms(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}
}  // namespace

TrajectoryErrors trajectory_errors(const TrajectoryPair& p) {
  TrajectoryErrors e;
  const size_t n = std::min(p.estimate.size(), p.truth.size());
  e.pairs = static_cast<int>(n);
  if (n == 0) return e;
  std::vector<Eigen::Vector3d> src(n), dst(n);
  for (size_t i = 0; i < n; ++i) {
    src[i] = p.estimate[i].T.translation();
    dst[i] = p.truth[i].T.translation();
  }
  if (auto T = align_rigid(src, dst)) e.T_truth_estimate = *T;
  std::vector<double> err(n), raw(n);
  for (size_t i = 0; i < n; ++i) {
    err[i] = (e.T_truth_estimate * src[i] - dst[i]).norm();
    raw[i] = (src[i] - dst[i]).norm();
  }
  e.ate_rmse_m = rms(err);
  e.ate_unaligned_rmse_m = rms(raw);
  double sum = 0.0;
  for (double x : err) sum += x;
  e.ate_mean_m = sum / static_cast<double>(n);
  e.ate_max_m = *std::max_element(err.begin(), err.end());
  std::vector<double> sorted = err;
  std::sort(sorted.begin(), sorted.end());
  e.ate_median_m = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  std::vector<double> rt, rr;
  for (size_t i = 1; i < n; ++i) {
    const Isometry3 dE = p.estimate[i - 1].T.inverse() * p.estimate[i].T;
    const Isometry3 dG = p.truth[i - 1].T.inverse() * p.truth[i].T;
    const Isometry3 D = dG.inverse() * dE;
    rt.push_back(D.translation().norm());
    rr.push_back(Eigen::AngleAxisd(D.rotation()).angle());
  }
  e.rpe_trans_rmse_m = rms(rt);
  e.rpe_rot_rmse_rad = rms(rr);
  return e;
}

}  // namespace activemap::slam::eval
