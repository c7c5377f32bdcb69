#include "activemap/slam/objects/background_filters.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::slam::objects {

namespace {
// Quantile by linear interpolation between order statistics (R type 7); v sorted.
double quantile_sorted(const std::vector<double>& v, double q) {
  const double h = (static_cast<double>(v.size()) - 1.0) * q;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}
}  // namespace

double boxplot_upper_fence(const std::vector<double>& values, double whisker) {
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double q1 = quantile_sorted(v, 0.25), q3 = quantile_sorted(v, 0.75);
  return q3 + whisker * (q3 - q1);
}

std::vector<char> depth_boxplot_keep(const std::vector<double>& depths, double whisker) {
  const double fence = boxplot_upper_fence(depths, whisker);
  std::vector<char> keep(depths.size(), 0);
  for (size_t i = 0; i < depths.size(); ++i)
    keep[i] = std::isfinite(depths[i]) && depths[i] <= fence;
  return keep;
}

std::vector<char> table_distance_keep(const std::vector<Eigen::Vector3d>& points,
                                      const Eigen::Hyperplane<double, 3>& table,
                                      double min_height) {
  std::vector<char> keep(points.size(), 0);
  const double norm = table.normal().norm();
  if (!(norm > 0.0) || !std::isfinite(norm) || !std::isfinite(table.offset())) return keep;
  for (size_t i = 0; i < points.size(); ++i) {
    const double d = (table.normal().dot(points[i]) + table.offset()) / norm;
    keep[i] = std::isfinite(d) && d >= min_height;
  }
  return keep;
}

}  // namespace activemap::slam::objects
