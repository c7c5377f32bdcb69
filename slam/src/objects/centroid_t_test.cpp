#include "activemap/slam/objects/centroid_t_test.hpp"

#include <cmath>

#include "activemap/slam/objects/student_t.hpp"

namespace activemap::slam::objects {

CentroidTTestResult centroid_t_test(const Eigen::Vector3d& c,
                                    const std::vector<Eigen::Vector3d>& history,
                                    const CentroidTTestOptions& options) {
  CentroidTTestResult r;
  r.t.fill(std::nan(""));
  if (!c.allFinite()) {
    r.status = Status::non_finite_input;
    return r;
  }
  for (const auto& h : history)
    if (!h.allFinite()) {
      r.status = Status::non_finite_input;
      return r;
    }
  const int n = static_cast<int>(history.size());
  if (n < options.min_history || n < 2) {
    r.status = Status::too_few_points;
    return r;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& h : history) mean += h;
  mean /= n;
  Eigen::Vector3d var = Eigen::Vector3d::Zero();
  for (const auto& h : history) var += (h - mean).cwiseAbs2();
  var /= (n - 1);
  r.critical = student_t_quantile(1.0 - options.alpha / 2.0, n - 1);
  r.pass = true;
  for (int a = 0; a < 3; ++a) {
    const double s = std::max(std::sqrt(var[a]), options.min_std);
    r.t[a] = (c[a] - mean[a]) / (s * std::sqrt(1.0 + 1.0 / n));
    if (std::abs(r.t[a]) > r.critical) r.pass = false;
  }
  return r;
}

}  // namespace activemap::slam::objects
