#include "activemap/slam/map/desk_occupancy.hpp"

#include <algorithm>
#include <cmath>


namespace activemap::slam {

DeskOccupancy::DeskOccupancy(DeskOccupancyOptions options) : options_(options) {
  const Eigen::Vector2d span = (options_.max - options_.min).cwiseMax(Eigen::Vector2d::Zero());
  const double cell = std::max(options_.cell_m, 1e-3);
  options_.cell_m = cell;
  cols_ = std::clamp(static_cast<int>(std::ceil(span.x() / cell)), 1, 2000);
  rows_ = std::clamp(static_cast<int>(std::ceil(span.y() / cell)), 1, 2000);
  count_.assign(static_cast<size_t>(cols_) * rows_, 0);
  top_.assign(count_.size(), 0.0);
}

Eigen::Vector2d DeskOccupancy::cell_centre(int col, int row) const {
  return options_.min + options_.cell_m * Eigen::Vector2d(col + 0.5, row + 0.5);
}

void DeskOccupancy::add(const RgbdFrame& f, const Isometry3& T_wc, const TablePlane& table) {
  table_ = table;
  if (f.depth.empty() || f.depth.type() != CV_32F || !T_wc.matrix().allFinite()) return;
  const int step = std::max(1, options_.pixel_step);
  for (int v = 0; v < f.depth.rows; v += step)
    for (int u = 0; u < f.depth.cols; u += step) {
      const float z = f.depth.at<float>(v, u);
      if (!std::isfinite(z) || z < options_.min_range_m || z > options_.max_range_m) continue;
      const Eigen::Vector3d p = T_wc * f.K.backproject(u, v, z);
      const double h = table.height_at(p);
      if (!p.allFinite() || !(h >= options_.min_height_m) || !(h <= options_.max_height_m)) continue;
      const Eigen::Vector2d g = (p.head<2>() - options_.min) / options_.cell_m;
      const int c = static_cast<int>(std::floor(g.x())), r = static_cast<int>(std::floor(g.y()));
      if (c < 0 || r < 0 || c >= cols_ || r >= rows_) continue;
      ++count_[index(c, r)];
      top_[index(c, r)] = std::max(top_[index(c, r)], h);
    }
}

std::vector<DeskBox> DeskOccupancy::unexplained_boxes(const ObjectMap& map, double margin, int min_cells) const {
  std::vector<char> free_or_explained(count_.size(), 1);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      if (!occupied(c, r)) continue;
      const Eigen::Vector2d q = cell_centre(c, r);
      const Eigen::Vector3d p(q.x(), q.y(), 0.0);
      bool explained = false;
      for (const auto& o : map.objects) explained = explained || (valid_object(o) && footprint_holds(o, p, margin));
      free_or_explained[index(c, r)] = explained;
    }
  std::vector<DeskBox> boxes;
  std::vector<int> stack;
  std::vector<Eigen::Vector2d> centres;
  for (int r0 = 0; r0 < rows_; ++r0)
    for (int c0 = 0; c0 < cols_; ++c0) {
      if (free_or_explained[index(c0, r0)]) continue;
      // Flood fill an 8-connected component; the centres of its cells.
      int cells = 0;
      double top = 0.0;
      centres.clear();
      stack.assign(1, static_cast<int>(index(c0, r0)));
      free_or_explained[index(c0, r0)] = 1;
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        const int c = i % cols_, r = i / cols_;
        ++cells;
        top = std::max(top, top_[static_cast<size_t>(i)]);
        centres.push_back(cell_centre(c, r));
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            const int cc = c + dc, rr = r + dr;
            if (cc < 0 || rr < 0 || cc >= cols_ || rr >= rows_ || free_or_explained[index(cc, rr)]) continue;
            free_or_explained[index(cc, rr)] = 1;
            stack.push_back(static_cast<int>(index(cc, rr)));
          }
      }
      if (cells < min_cells) continue;
      DeskBox b;
      b.cells = cells;
      // The samples of a cell lie within half a cell of its centre.
      b.footprint = min_area_rect(centres);
      b.footprint.half_extent.array() += 0.5 * options_.cell_m;
      const Eigen::Vector2d& c = b.footprint.centre;
      // The table's height at the box centre: z on the plane n.x + d = 0 (level enough: |n_z| > 0.5).
      const double nz = std::abs(table_.normal.z()) > 0.5 ? table_.normal.z() : 1.0;
      b.bottom_z = -(table_.d + table_.normal.x() * c.x() + table_.normal.y() * c.y()) / nz;
      b.top_z = b.bottom_z + top;
      boxes.push_back(b);
    }
  return boxes;
}

}  // namespace activemap::slam
