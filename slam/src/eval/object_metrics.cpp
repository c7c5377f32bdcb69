#include "activemap/slam/eval/object_metrics.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "activemap/slam/eval/hungarian.hpp"
#include "activemap/slam/eval/iou_footprint.hpp"
#include "activemap/slam/eval/iou_solid.hpp"

namespace activemap::slam::eval {

double long_axis_yaw(const ObjectSolid& s) {
  // A box of extents (a, b) at yaw y is the same solid as (b, a) at y + 90 deg.
  return s.half_extents.x() >= s.half_extents.y() ? s.yaw() : s.yaw() + 0.5 * std::numbers::pi;
}

YawSymmetry yaw_symmetry(const ObjectSolid& truth, double tol) {
  if (truth.is_cylinder()) return YawSymmetry::none;
  const double sx = truth.half_extents.x(), sy = truth.half_extents.y();
  if (std::abs(sx - sy) <= tol * std::max(sx, sy)) return YawSymmetry::quarter;
  return YawSymmetry::half;
}

double yaw_error_deg(double yaw_est, double yaw_true, YawSymmetry symmetry) {
  if (!std::isfinite(yaw_est) || !std::isfinite(yaw_true)) return std::nan("");
  if (symmetry == YawSymmetry::none) return 0.0;
  const double period =
      symmetry == YawSymmetry::quarter ? 0.5 * std::numbers::pi : std::numbers::pi;
  double d = std::fmod(std::abs(yaw_est - yaw_true), period);  // [0, period)
  d = std::min(d, period - d);
  return d * 180.0 / std::numbers::pi;
}

double centre_distance_error_cm(const ObjectSolid& est, const ObjectSolid& truth) {
  return 100.0 * (est.centre - truth.centre).norm();
}

std::vector<int> match_objects(const std::vector<ObjectSolid>& estimated,
                               const std::vector<ObjectSolid>& truth, double max_match_distance) {
  std::vector<int> match(truth.size(), -1);
  // Group by class; one assignment per class.
  std::map<std::string, std::pair<std::vector<int>, std::vector<int>>> groups;  // truth, est
  for (size_t i = 0; i < truth.size(); ++i)
    if (truth[i].valid()) groups[truth[i].class_name].first.push_back(static_cast<int>(i));
  for (size_t j = 0; j < estimated.size(); ++j)
    if (estimated[j].valid()) groups[estimated[j].class_name].second.push_back(static_cast<int>(j));
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [cls, ids] : groups) {
    (void)cls;
    const auto& [ti, ej] = ids;
    if (ti.empty() || ej.empty()) continue;
    Eigen::MatrixXd cost(ti.size(), ej.size());
    for (size_t r = 0; r < ti.size(); ++r)
      for (size_t c = 0; c < ej.size(); ++c) {
        const double d = (truth[ti[r]].centre - estimated[ej[c]].centre).norm();
        cost(r, c) = d <= max_match_distance ? d : inf;
      }
    const std::vector<int> a = hungarian_assignment(cost);
    for (size_t r = 0; r < ti.size(); ++r)
      if (a[r] >= 0) match[ti[r]] = ej[a[r]];
  }
  return match;
}

SceneObjectMetrics evaluate_objects(const std::vector<ObjectSolid>& estimated,
                                    const std::vector<ObjectSolid>& truth,
                                    const ObjectMetricOptions& options) {
  SceneObjectMetrics m;
  for (const auto& s : estimated) m.invalid += s.valid() ? 0 : 1;
  for (const auto& s : truth) m.invalid += s.valid() ? 0 : 1;
  const std::vector<int> match = match_objects(estimated, truth, options.max_match_distance);
  std::vector<char> used(estimated.size(), 0);
  int n_yae = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const ObjectSolid& t = truth[i];
    ObjectMetricRow row;
    row.name = t.name;
    row.class_name = t.class_name;
    row.shape = t.shape;
    if (match[i] >= 0) {
      const ObjectSolid& e = estimated[match[i]];
      used[match[i]] = 1;
      row.matched = true;
      row.estimated_name = e.name;
      row.iou3d = iou_3d(e, t);
      row.iou2d = iou_2d(e, t);
      row.cde_cm = centre_distance_error_cm(e, t);
      const YawSymmetry sym = yaw_symmetry(t, options.square_tolerance_rel);
      if (sym != YawSymmetry::none && !e.is_cylinder())
        row.yae_deg = yaw_error_deg(long_axis_yaw(e), long_axis_yaw(t), sym);
      ++m.matched;
      m.mean_cde_cm += *row.cde_cm;
      if (row.yae_deg) {
        m.mean_yae_deg += *row.yae_deg;
        ++n_yae;
      }
    } else {
      ++m.missed;
    }
    m.mean_iou3d += row.iou3d;
    m.mean_iou2d += row.iou2d;
    m.rows.push_back(std::move(row));
  }
  for (size_t j = 0; j < estimated.size(); ++j)
    if (!used[j] && estimated[j].valid()) ++m.false_positives;
  if (!truth.empty()) {
    m.mean_iou3d /= static_cast<double>(truth.size());
    m.mean_iou2d /= static_cast<double>(truth.size());
  }
  if (m.matched > 0) m.mean_cde_cm /= m.matched;
  if (n_yae > 0) m.mean_yae_deg /= n_yae;
  return m;
}

}  // namespace activemap::slam::eval
