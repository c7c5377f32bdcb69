#include "activemap/slam/objects/slice_refinement.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::slam::objects {

std::pair<int, int> kept_slice_range(const std::vector<int>& n, double ratio, bool keep_low_end,
                                     bool keep_high_end) {
  const int K = static_cast<int>(n.size());
  if (K == 0) return {0, -1};
  int first = 0, last = K - 1;
  // Lower half, walking up: drop n_i < ratio * n_{i+1}.
  if (!keep_low_end)
    while (first < K / 2 && first < last && n[first] < ratio * n[first + 1]) ++first;
  // Upper half, walking down: drop n_i < ratio * n_{i-1}.
  if (!keep_high_end)
    while (last > (K - 1) / 2 && last > first && n[last] < ratio * n[last - 1]) --last;
  return {first, last};
}

SliceRefinementResult refine_by_slice_sparsity(const std::vector<Eigen::Vector3d>& points,
                                               const Eigen::Vector3d& half_extents,
                                               const SliceRefinementOptions& options) {
  SliceRefinementResult r;
  r.half_extents = half_extents;
  r.keep.assign(points.size(), 0);
  if (!half_extents.allFinite() || !(options.cell > 0.0)) {
    r.status = Status::non_finite_input;
    return r;
  }
  if ((half_extents.array() <= 0.0).any()) {
    r.status = Status::degenerate;
    return r;
  }
  std::array<int, 3> dims;
  for (int a = 0; a < 3; ++a) {
    dims[a] = std::max(1, static_cast<int>(std::ceil(2.0 * half_extents[a] / options.cell - 1e-9)));
    if (dims[a] > options.max_cells_per_axis) {
      r.status = Status::degenerate;
      return r;
    }
  }
  // Occupied cells (unique), as (ix, iy, iz).
  std::vector<std::array<int, 3>> cells;
  cells.reserve(points.size());
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    std::array<int, 3> c;
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      const double u = (p[a] + half_extents[a]) / options.cell;
      if (u < 0.0 || p[a] > half_extents[a]) {
        inside = false;
        break;
      }
      c[a] = std::min(dims[a] - 1, static_cast<int>(std::floor(u)));
    }
    if (inside) cells.push_back(c);
  }
  if (cells.empty()) {
    r.status = Status::too_few_points;
    return r;
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  Eigen::Vector3d lo = -half_extents, hi = half_extents;
  for (int a = 0; a < 3; ++a) {
    std::vector<int> counts(dims[a], 0);
    for (const auto& c : cells) ++counts[c[a]];
    const bool keep_low = options.keep_bottom && a == 2;
    const auto [first, last] = kept_slice_range(counts, options.ratio, keep_low, false);
    r.dropped_low[a] = first;
    r.dropped_high[a] = dims[a] - 1 - last;
    lo[a] = -half_extents[a] + first * options.cell;
    hi[a] = std::min(half_extents[a], -half_extents[a] + (last + 1) * options.cell);
    std::erase_if(cells, [&](const std::array<int, 3>& c) { return c[a] < first || c[a] > last; });
  }
  r.centre = 0.5 * (lo + hi);
  r.half_extents = 0.5 * (hi - lo);
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    r.keep[i] = p.allFinite() && (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  return r;
}

}  // namespace activemap::slam::objects
