#include "activemap/slam/objects/welch_t_test.hpp"

#include <cmath>
#include <limits>

#include "activemap/slam/objects/student_t.hpp"

namespace activemap::slam::objects {

bool welch_t_statistic(const std::vector<double>& a, const std::vector<double>& b, double* t,
                       double* df, double* p) {
  const size_t na = a.size(), nb = b.size();
  if (na < 2 || nb < 2) return false;
  auto moments = [](const std::vector<double>& v, double* mean, double* var) {
    double m = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    *mean = m;
    *var = s / static_cast<double>(v.size() - 1);
  };
  double ma, va, mb, vb;
  moments(a, &ma, &va);
  moments(b, &mb, &vb);
  if (!std::isfinite(ma) || !std::isfinite(mb) || !std::isfinite(va) || !std::isfinite(vb))
    return false;
  const double qa = va / static_cast<double>(na), qb = vb / static_cast<double>(nb);
  const double se2 = qa + qb;
  if (!(se2 > 0.0)) {
    const bool equal = ma == mb;
    *t = equal ? 0.0 : std::numeric_limits<double>::infinity();
    *df = static_cast<double>(na + nb - 2);
    *p = equal ? 1.0 : 0.0;
    return true;
  }
  *t = (ma - mb) / std::sqrt(se2);
  *df = se2 * se2 / (qa * qa / static_cast<double>(na - 1) + qb * qb / static_cast<double>(nb - 1));
  *p = student_t_two_sided_p(*t, *df);
  return true;
}

WelchTTestResult welch_t_test(const std::vector<Eigen::Vector3d>& a,
                              const std::vector<Eigen::Vector3d>& b, double alpha) {
  WelchTTestResult r;
  r.t.fill(std::nan(""));
  r.df.fill(std::nan(""));
  r.p.fill(std::nan(""));
  for (const auto* v : {&a, &b})
    for (const auto& x : *v)
      if (!x.allFinite()) {
        r.status = Status::non_finite_input;
        return r;
      }
  if (a.size() < 2 || b.size() < 2) {
    r.status = Status::too_few_points;
    return r;
  }
  r.pass = true;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> xa, xb;
    for (const auto& x : a) xa.push_back(x[axis]);
    for (const auto& x : b) xb.push_back(x[axis]);
    welch_t_statistic(xa, xb, &r.t[axis], &r.df[axis], &r.p[axis]);
    if (!(r.p[axis] > alpha)) r.pass = false;
  }
  return r;
}

}  // namespace activemap::slam::objects
