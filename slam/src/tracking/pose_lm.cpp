#include "activemap/slam/tracking/pose_lm.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace activemap::slam::tracking {

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity() + skew(phi);
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}
}  // namespace

Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d S = skew(phi);
  // 1/theta^2 - (1 + cos) / (2 theta sin), 1/12 + theta^2/720 near 0.
  const double c = theta < 1e-4 ? 1.0 / 12.0 + theta * theta / 720.0
                                : 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() + 0.5 * S + c * S * S;
}

namespace {
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// A Gaussian term on the pose: e = [Log(R_m^T R); t - t_m], 1/2 e^T info e.
struct PoseTerm {
  Eigen::Matrix3d R_m_T;
  Eigen::Vector3d t_m;
  Mat6 information;
};

// One correspondence, prepared: world point, measurement, inverse sigmas, Huber threshold.
struct Term {
  Eigen::Vector3d X_w;
  double u, v, inv_sigma, depth, inv_sigma_z, huber2;  // huber2 = a^2, a = the Huber scale
};

struct Linearisation {
  double cost = 0.0;       // 1/2 sum rho + 1/2 pose terms
  Mat6 H = Mat6::Zero();   // J^T W J (IRLS weights)
  Vec6 g = Vec6::Zero();   // J^T W r
};

// rho(s) (Ceres' HuberLoss): s below a^2, 2 a sqrt(s) - a^2 above; weight rho'(s).
inline void huber(double s, double a2, double* rho, double* w) {
  if (s <= a2) {
    *rho = s;
    *w = 1.0;
  } else {
    const double r = std::sqrt(s), a = std::sqrt(a2);
    *rho = 2.0 * a * r - a2;
    *w = a / r;
  }
}

// The cost at (R, t), and with `jacobians` its IRLS normal equations in (phi, dt):
// R <- R Exp(phi), t <- t + dt.
void evaluate(const std::vector<Term>& terms, const std::vector<PoseTerm>& poses, const PinholeCamera& K,
              const Eigen::Matrix3d& R, const Eigen::Vector3d& t, bool jacobians, Linearisation* out) {
  *out = Linearisation{};
  const Eigen::Matrix3d Rt = R.transpose();
  double sum_rho = 0.0;
  for (const Term& m : terms) {
    const Eigen::Vector3d X = Rt * (m.X_w - t);
    const bool clamped = X.z() < 1e-6;
    const double z = clamped ? 1e-6 : X.z(), iz = 1.0 / z;
    const double ru = (K.fx * X.x() * iz + K.cx - m.u) * m.inv_sigma;
    const double rv = (K.fy * X.y() * iz + K.cy - m.v) * m.inv_sigma;
    const bool d = m.depth > 0.0;
    const double rz = d ? (X.z() - m.depth) * m.inv_sigma_z : 0.0;
    const double s = ru * ru + rv * rv + rz * rz;
    double rho = 0.0, w = 0.0;
    huber(s, m.huber2, &rho, &w);
    sum_rho += rho;
    if (!jacobians) continue;
    // dX/dphi = [X]x, dX/dt = -R^T; residual rows d(r)/dX.
    Eigen::Matrix<double, 3, 3> dr_dX = Eigen::Matrix3d::Zero();
    dr_dX(0, 0) = K.fx * iz * m.inv_sigma;
    dr_dX(1, 1) = K.fy * iz * m.inv_sigma;
    if (!clamped) {
      dr_dX(0, 2) = -K.fx * X.x() * iz * iz * m.inv_sigma;
      dr_dX(1, 2) = -K.fy * X.y() * iz * iz * m.inv_sigma;
    }
    const int rows = d ? 3 : 2;
    if (d) dr_dX(2, 2) = m.inv_sigma_z;
    Eigen::Matrix<double, 3, 6> J;
    J.leftCols<3>() = dr_dX * skew(X);
    J.rightCols<3>() = -dr_dX * Rt;
    const Eigen::Vector3d r(ru, rv, rz);
    const auto Jr = J.topRows(rows);
    out->H.noalias() += w * (Jr.transpose() * Jr);
    out->g.noalias() += w * (Jr.transpose() * r.head(rows));
  }
  double sum_pose = 0.0;
  for (const PoseTerm& p : poses) {
    Vec6 e;
    const Eigen::Vector3d rot = rotation_log(p.R_m_T * R);
    e.head<3>() = rot;
    e.tail<3>() = t - p.t_m;
    sum_pose += e.dot(p.information * e);
    if (!jacobians) continue;
    Mat6 J = Mat6::Identity();
    J.topLeftCorner<3, 3>() = right_jacobian_inverse(rot);
    out->H.noalias() += J.transpose() * p.information * J;
    out->g.noalias() += J.transpose() * (p.information * e);
  }
  out->cost = 0.5 * (sum_rho + sum_pose);
}
}  // namespace

Isometry3 minimise_pose_lm(const std::vector<PoseCorrespondence>& c, const std::vector<bool>& active,
                           const PinholeCamera& K, const Isometry3& T_initial, const OdometryPrior* prior,
                           const InformationPrior* depth, const RefineOptions& options, PoseLmReport* report) {
  std::vector<Term> terms;
  terms.reserve(c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    if (!active.empty() && !active[i]) continue;
    const bool d = options.use_depth && c[i].depth > 0.0;
    terms.push_back({c[i].p_world, c[i].uv.x(), c[i].uv.y(), 1.0 / c[i].sigma_px, d ? c[i].depth : 0.0,
                     d ? 1.0 / options.depth_noise.sigma(c[i].depth) : 0.0, d ? options.chi2_3dof : options.chi2_2dof});
  }
  std::vector<PoseTerm> poses;
  if (prior) {
    const Mat6 info = prior->covariance.inverse();
    poses.push_back({prior->T_world_camera.rotation().transpose(), prior->T_world_camera.translation(),
                     0.5 * (info + info.transpose())});
  }
  if (depth) {
    const Mat6 L = information_sqrt(depth->information);
    poses.push_back({depth->T_world_camera.rotation().transpose(), depth->T_world_camera.translation(),
                     L.transpose() * L});
  }
  Eigen::Matrix3d R = T_initial.rotation();
  Eigen::Vector3d t = T_initial.translation();
  Linearisation lin;
  evaluate(terms, poses, K, R, t, true, &lin);
  if (report) *report = PoseLmReport{0, lin.cost, lin.cost};
  if (!std::isfinite(lin.cost) || (terms.empty() && poses.empty())) return T_initial;

  // Levenberg-Marquardt as Ceres runs it: trust-region radius 1e4 (damping 1 / radius on
  // diag(H), clamped to [1e-6, 1e32]), radius x max(1/3, 1 - (2 rho - 1)^3) after a step that
  // decreases the cost, / v (v doubling) after one that does not.
  double radius = 1e4, v = 2.0;
  int it = 0;
  for (; it < options.iterations; ++it) {
    Mat6 A = lin.H;
    for (int k = 0; k < 6; ++k) A(k, k) += std::clamp(lin.H(k, k), 1e-6, 1e32) / radius;
    const Vec6 step = A.ldlt().solve(-lin.g);
    if (!step.allFinite()) break;
    const Eigen::Matrix3d R_new = R * exp_so3(step.head<3>());
    const Eigen::Vector3d t_new = t + step.tail<3>();
    Linearisation next;
    evaluate(terms, poses, K, R_new, t_new, true, &next);
    const double model_decrease = -(lin.g.dot(step) + 0.5 * step.dot(lin.H * step));
    const double decrease = lin.cost - next.cost;
    const bool small_step = step.norm() <= 1e-8 * (std::hypot(rotation_log(R).norm(), t.norm()) + 1e-8);
    if (std::isfinite(next.cost) && decrease > 0.0 && model_decrease > 0.0) {
      const double rho = decrease / model_decrease;
      R = R_new;
      t = t_new;
      const double before = lin.cost;
      lin = next;
      radius /= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      v = 2.0;
      if (decrease <= 1e-6 * before || small_step) {
        ++it;
        break;
      }
    } else {
      if (small_step) {
        ++it;
        break;
      }
      radius /= v;
      v *= 2.0;
    }
  }
  if (report) {
    report->iterations = it;
    report->final_cost = lin.cost;
  }
  Isometry3 T = Isometry3::Identity();
  T.linear() = R;
  T.translation() = t;
  return T.matrix().allFinite() ? T : T_initial;
}

}  // namespace activemap::slam::tracking
