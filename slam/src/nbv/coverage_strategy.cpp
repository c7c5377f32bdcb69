// `coverage`: a boustrophedon sweep over the desk at a fixed height, one sweep point per
// step; the fall-backs of a point are the same point seen more steeply and higher/lower.
#include <algorithm>
#include <cmath>

#include "strategies.hpp"

namespace activemap::slam::nbv {

namespace {
Isometry3 sweep_view(const StrategyOptions& o, const Eigen::Vector2d& p, double height, double tilt) {
  const Eigen::Vector2d eye = p + tilt * (o.base_xy - p);
  Isometry3 T = Isometry3::Identity();
  camera_look_at({eye.x(), eye.y(), o.desk_z + height}, {p.x(), p.y(), o.desk_z}, &T);
  return T;
}

std::vector<Eigen::Vector2d> sweep_points(const StrategyOptions& o, int n) {
  std::vector<Eigen::Vector2d> pts;
  if (n <= 0) return pts;
  const Eigen::Vector2d size = o.desk_max - o.desk_min;
  const Eigen::Vector2d lo = o.desk_min + o.coverage_margin * size, hi = o.desk_max - o.coverage_margin * size;
  const Eigen::Vector2d w = (hi - lo).cwiseMax(1e-6);
  // Lanes along y, stacked along x: the divisor of n whose lane spacing best matches the
  // spacing of the points along a lane (the lanes are full: lanes * per_lane = n).
  const double ideal = std::sqrt(n * w.x() / w.y());
  int lanes = 1;
  double best = 1e18;
  for (int d = 1; d <= n; ++d) {
    if (n % d) continue;
    const double e = std::abs(std::log(d / std::max(ideal, 1e-9)));
    if (e < best) best = e, lanes = d;
  }
  const int per_lane = n / lanes;
  for (int l = 0; l < lanes; ++l) {
    const double x = lanes == 1 ? 0.5 * (lo.x() + hi.x()) : lo.x() + w.x() * l / (lanes - 1);
    for (int k = 0; k < per_lane; ++k) {
      const int kk = (l % 2 == 0) ? k : per_lane - 1 - k;  // alternate the direction
      const double y = per_lane == 1 ? 0.5 * (lo.y() + hi.y()) : lo.y() + w.y() * kk / (per_lane - 1);
      pts.emplace_back(x, y);
    }
  }
  return pts;
}
}  // namespace

std::vector<Isometry3> coverage_sweep(const StrategyOptions& o, int n) {
  std::vector<Isometry3> out;
  for (const auto& p : sweep_points(o, n)) out.push_back(sweep_view(o, p, o.coverage_height_m, o.coverage_tilt));
  return out;
}

namespace detail {
namespace {
class CoverageStrategy final : public Strategy {
 public:
  explicit CoverageStrategy(const StrategyOptions& o) : o_(o), points_(sweep_points(o, o.max_steps)) {}
  std::string name() const override { return "coverage"; }
  bool uses_candidates() const override { return false; }
  StrategyStep propose(const StrategyContext& ctx) override {
    StrategyStep s;
    if (ctx.step >= o_.max_steps || ctx.step >= static_cast<int>(points_.size())) {
      s.stop = true;
      s.why = "sweep done";
      return s;
    }
    const Eigen::Vector2d& p = points_[static_cast<size_t>(ctx.step)];
    const double h = o_.coverage_height_m, t = o_.coverage_tilt;
    for (const auto& [hh, tt] : {std::pair{h, t}, {h, t + 0.15}, {h + 0.05, t + 0.15}, {h - 0.05, t + 0.15}}) {
      ViewProposal v;
      v.T_world_camera = sweep_view(o_, p, hh, tt);
      s.ranked.push_back(v);
    }
    return s;
  }

 private:
  StrategyOptions o_;
  std::vector<Eigen::Vector2d> points_;
};
}  // namespace

std::unique_ptr<Strategy> make_coverage_strategy(const StrategyOptions& o) {
  return std::make_unique<CoverageStrategy>(o);
}
}  // namespace detail

}  // namespace activemap::slam::nbv
