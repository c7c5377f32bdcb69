#include "activemap/slam/objects/mann_whitney.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace activemap::slam::objects {

double mann_whitney_z(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n1 = a.size(), n2 = b.size();
  if (n1 == 0 || n2 == 0) return std::nan("");
  // Ranks of the pooled sample, ties get their average rank.
  std::vector<std::pair<double, int>> pooled;
  pooled.reserve(n1 + n2);
  for (double v : a) pooled.emplace_back(v, 0);
  for (double v : b) pooled.emplace_back(v, 1);
  std::sort(pooled.begin(), pooled.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  const double n = static_cast<double>(n1 + n2);
  double rank_sum_a = 0.0, tie_term = 0.0;
  for (size_t i = 0; i < pooled.size();) {
    size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double t = static_cast<double>(j - i);
    const double avg_rank = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j));
    for (size_t k = i; k < j; ++k)
      if (pooled[k].second == 0) rank_sum_a += avg_rank;
    tie_term += t * t * t - t;
    i = j;
  }
  const double dn1 = static_cast<double>(n1), dn2 = static_cast<double>(n2);
  const double u = rank_sum_a - dn1 * (dn1 + 1.0) / 2.0;
  const double mean = dn1 * dn2 / 2.0;
  const double var = dn1 * dn2 / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0)));
  if (!(var > 0.0)) return std::nan("");
  return (u - mean) / std::sqrt(var);
}

MannWhitneyResult mann_whitney_test(const std::vector<Eigen::Vector3d>& P,
                                    const std::vector<Eigen::Vector3d>& Q,
                                    const MannWhitneyOptions& options) {
  MannWhitneyResult r;
  r.z.fill(std::nan(""));
  for (const auto* cloud : {&P, &Q})
    for (const auto& p : *cloud)
      if (!p.allFinite()) {
        r.status = Status::non_finite_input;
        return r;
      }
  if (static_cast<int>(P.size()) < options.min_points ||
      static_cast<int>(Q.size()) < options.min_points) {
    r.status = Status::too_few_points;
    return r;
  }
  // Subsample Q (without replacement, seeded) to at most max_q_per_p |P| points.
  std::vector<size_t> qi(Q.size());
  std::iota(qi.begin(), qi.end(), size_t{0});
  const size_t q_max =
      static_cast<size_t>(std::floor(options.max_q_per_p * static_cast<double>(P.size())));
  if (qi.size() > q_max) {
    std::mt19937_64 rng(options.seed);
    for (size_t i = 0; i < q_max; ++i) {
      std::uniform_int_distribution<size_t> pick(i, qi.size() - 1);
      std::swap(qi[i], qi[pick(rng)]);
    }
    qi.resize(q_max);
  }
  r.pass = true;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> a, b;
    a.reserve(P.size());
    b.reserve(qi.size());
    for (const auto& p : P) a.push_back(p[axis]);
    for (size_t i : qi) b.push_back(Q[i][axis]);
    r.z[axis] = mann_whitney_z(a, b);
    // All values tied on this axis: the samples are identical there.
    const bool same = std::isnan(r.z[axis]);
    if (same) r.z[axis] = 0.0;
    if (std::abs(r.z[axis]) > options.z_threshold) r.pass = false;
  }
  return r;
}

}  // namespace activemap::slam::objects
