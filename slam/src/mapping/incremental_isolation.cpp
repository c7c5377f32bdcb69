#include "activemap/slam/mapping/incremental_isolation.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace activemap::slam {

namespace {
uint64_t mix(uint64_t z) {  // splitmix64's finaliser
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
}  // namespace

size_t IncrementalIsolation::PointBitsHash::operator()(const PointBits& b) const {
  return static_cast<size_t>(mix(b.x ^ mix(b.y ^ mix(b.z))));
}

IncrementalIsolation::PointBits IncrementalIsolation::bits_of(const Eigen::Vector3d& p) {
  PointBits b;
  std::memcpy(&b.x, &p.x(), sizeof(double));
  std::memcpy(&b.y, &p.y(), sizeof(double));
  std::memcpy(&b.z, &p.z(), sizeof(double));
  return b;
}

void IncrementalIsolation::reset() {
  model_ = {};
  fitted_points_ = 0;
  scores_.clear();
}

std::vector<double> IncrementalIsolation::fit(const std::vector<Eigen::Vector3d>& points,
                                              const IncrementalIsolationOptions& options) {
  model_ = objects::IsolationForestModel::fit(points, options.forest);
  ++fits_;
  fitted_last_ = true;
  fitted_points_ = points.size();
  scores_.clear();
  lo_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  hi_ = -lo_;
  for (const auto& p : points) {
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
  std::vector<double> s = model_.scores(points);  // all NaN when empty (every point kept)
  if (model_.empty()) return s;
  scores_.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) scores_.emplace(bits_of(points[i]), s[i]);
  scored_last_ = points.size();
  return s;
}

std::vector<Eigen::Vector3d> IncrementalIsolation::inliers(const std::vector<Eigen::Vector3d>& input,
                                                           const IncrementalIsolationOptions& options) {
  scored_last_ = 0;
  fitted_last_ = false;
  std::vector<Eigen::Vector3d> points;
  points.reserve(input.size());
  for (const auto& p : input)
    if (p.allFinite()) points.push_back(p);
  if (static_cast<int>(points.size()) < std::max(4, options.forest.min_points) || options.forest.trees <= 0) {
    reset();
    return points;  // the forest's skip rule: every finite point kept
  }
  // Each point's cached score (one lookup per point); the points not scored yet, and how many
  // of them lie outside the fitted points' box.
  std::vector<double> score(points.size(), std::nan(""));
  std::vector<size_t> fresh;
  size_t outside = 0;
  const Eigen::Vector3d m = Eigen::Vector3d::Constant(options.outside_margin_m);
  const Eigen::Vector3d lo = lo_ - m, hi = hi_ + m;
  for (size_t i = 0; i < points.size(); ++i) {
    const auto it = scores_.find(bits_of(points[i]));
    if (it != scores_.end()) {
      score[i] = it->second;
      continue;
    }
    fresh.push_back(i);
    const Eigen::Vector3d& p = points[i];
    outside += ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) ? 1 : 0;
  }
  const bool refit = model_.empty() ||
                     static_cast<double>(points.size()) > options.refit_growth * static_cast<double>(fitted_points_) ||
                     (static_cast<int>(outside) >= options.refit_outside_min &&
                      static_cast<double>(outside) > options.refit_outside_fraction * static_cast<double>(fresh.size()));
  if (refit) {
    score = fit(points, options);
  } else if (!fresh.empty()) {
    std::vector<Eigen::Vector3d> fresh_points;
    fresh_points.reserve(fresh.size());
    for (size_t i : fresh) fresh_points.push_back(points[i]);
    const std::vector<double> s = model_.scores(fresh_points);
    for (size_t k = 0; k < fresh.size(); ++k) {
      score[fresh[k]] = s[k];
      scores_.emplace(bits_of(fresh_points[k]), s[k]);
    }
    scored_last_ = fresh.size();
    // Points the object no longer holds (a budget thinned them) leave the cache now and then.
    if (scores_.size() > 2 * points.size()) {
      std::unordered_map<PointBits, double, PointBitsHash> kept;
      kept.reserve(points.size());
      for (size_t i = 0; i < points.size(); ++i) kept.emplace(bits_of(points[i]), score[i]);
      scores_.swap(kept);
    }
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    if (!(score[i] > options.forest.threshold)) out.push_back(points[i]);
  return out;
}

}  // namespace activemap::slam
