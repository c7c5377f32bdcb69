// Re-grid carry-over (SPEC 3): new cells take the log-odds of the nearest old cell by
// position, looked up through a voxel hash of the old cells.
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <vector>

#include "surface_grid.hpp"

namespace activemap::slam::completeness {

namespace {

int64_t voxel_key(int64_t x, int64_t y, int64_t z) {
  constexpr int64_t mask = (int64_t{1} << 21) - 1;
  return ((x & mask) << 42) | ((y & mask) << 21) | (z & mask);
}

}  // namespace

void carry_over(const SurfaceGrid& old_grid, SurfaceGrid& grid, double cell_m) {
  if (old_grid.cells.empty() || grid.cells.empty() || !(cell_m > 0.0)) return;
  const double max_normal = 2.0 * cell_m, max_plane = cell_m * (1.0 + 1e-6);
  const double min_cos = std::cos(std::numbers::pi / 4.0);
  // Voxels at least as large as the search radius sqrt(max_normal^2 + max_plane^2), so the
  // 27 around a new cell hold every candidate.
  const double voxel = 2.5 * cell_m;
  auto index = [&](double v) { return static_cast<int64_t>(std::floor(v / voxel)); };
  std::unordered_map<int64_t, std::vector<int>> hash;  // built on first need
  // Fast path for a solid that barely moved (the mapper refines every keyframe): compatible
  // old cells are at least ~0.7 cell_m apart (a face split into n >= 2 cells has cells of
  // at least 0.75 cell_m; cells on other faces fail the normal test), so an old cell
  // closer than 0.3 cell_m is, by the triangle inequality, the nearest one.
  const double sure2 = 0.09 * cell_m * cell_m;
  for (std::size_t k = 0; k < grid.cells.size(); ++k) {
    SurfaceCell& cell = grid.cells[k];
    if (k < old_grid.cells.size()) {
      const SurfaceCell& same = old_grid.cells[k];
      if (same.kind == cell.kind && same.normal.dot(cell.normal) >= min_cos &&
          (same.position - cell.position).squaredNorm() < sure2) {
        cell.log_odds = same.log_odds;
        cell.entropy = same.entropy;
        continue;
      }
    }
    if (hash.empty()) {
      hash.reserve(old_grid.cells.size());
      for (int i = 0; i < static_cast<int>(old_grid.cells.size()); ++i) {
        const auto& p = old_grid.cells[i].position;
        hash[voxel_key(index(p.x()), index(p.y()), index(p.z()))].push_back(i);
      }
    }
    const int64_t cx = index(cell.position.x()), cy = index(cell.position.y()), cz = index(cell.position.z());
    double best = std::numeric_limits<double>::infinity();
    const SurfaceCell* match = nullptr;
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = hash.find(voxel_key(cx + dx, cy + dy, cz + dz));
          if (it == hash.end()) continue;
          for (int i : it->second) {
            const SurfaceCell& old = old_grid.cells[i];
            if (old.kind != cell.kind || old.normal.dot(cell.normal) < min_cos) continue;
            const Eigen::Vector3d d = old.position - cell.position;
            const double along = d.dot(cell.normal);
            if (std::abs(along) > max_normal) continue;
            const double d2 = d.squaredNorm();
            if (d2 - along * along > max_plane * max_plane) continue;
            if (d2 < best) {
              best = d2;
              match = &old;
            }
          }
        }
    if (match) {
      cell.log_odds = match->log_odds;
      cell.entropy = match->entropy;
    }
  }
}

}  // namespace activemap::slam::completeness
