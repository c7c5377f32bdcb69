// CompletenessMap: re-grid, per-keyframe log-odds updates, statistics, annotation.
#include <algorithm>
#include <cmath>
#include <set>

#include "completeness_map_impl.hpp"

namespace activemap::slam::completeness {

namespace {

CompletenessOptions sanitised(CompletenessOptions o) {
  const CompletenessOptions d;
  if (!(o.cell_m > 1e-4 && std::isfinite(o.cell_m))) o.cell_m = d.cell_m;
  if (!std::isfinite(o.log_odds_occupied)) o.log_odds_occupied = d.log_odds_occupied;
  if (!std::isfinite(o.log_odds_free)) o.log_odds_free = d.log_odds_free;
  if (!(std::isfinite(o.log_odds_min) && std::isfinite(o.log_odds_max) && o.log_odds_min <= 0.0 &&
        o.log_odds_max >= 0.0)) {
    o.log_odds_min = d.log_odds_min;
    o.log_odds_max = d.log_odds_max;
  }
  if (!(o.depth_tolerance_m >= 0.0 && std::isfinite(o.depth_tolerance_m))) o.depth_tolerance_m = d.depth_tolerance_m;
  if (!std::isfinite(o.min_facing_cos)) o.min_facing_cos = d.min_facing_cos;
  o.min_facing_cos = std::clamp(o.min_facing_cos, 0.0, 0.99);
  return o;
}

// Brings the grids in line with the map: drops the grids of objects gone, lays out grids
// for new valid objects, re-grids changed ones with carry-over. An object present but
// invalid (e.g. zero size) keeps its old grid untouched.
void sync_grids(std::map<int, SurfaceGrid>& grids, const ObjectMap& map, double cell_m) {
  std::set<int> present;
  for (const auto& o : map.objects) present.insert(o.id);
  for (auto it = grids.begin(); it != grids.end();) it = present.count(it->first) ? std::next(it) : grids.erase(it);
  std::set<int> done;
  for (const auto& o : map.objects) {
    if (!done.insert(o.id).second || !valid_object(o)) continue;
    auto it = grids.find(o.id);
    if (it == grids.end()) {
      grids.emplace(o.id, make_surface_grid(o, cell_m));
    } else if (solid_changed(it->second, o)) {
      SurfaceGrid g = make_surface_grid(o, cell_m);
      carry_over(it->second, g, cell_m);
      it->second = std::move(g);
    }
  }
}

}  // namespace

ObjectCompleteness grid_stats(const SurfaceGrid& grid) {
  ObjectCompleteness s;
  s.object_id = grid.object_id;
  s.cells = static_cast<int>(grid.cells.size());
  for (const auto& c : grid.cells) {
    if (c.log_odds > 0.0f)
      ++s.occupied;
    else if (c.log_odds < 0.0f)
      ++s.free;
    else
      ++s.unknown;
    s.entropy += c.entropy;
  }
  if (s.cells > 0) {
    s.normalised_entropy = s.entropy / s.cells;
    s.occupied_ratio = static_cast<double>(s.occupied) / s.cells;
  }
  return s;
}

CompletenessMap::CompletenessMap(CompletenessOptions options)
    : options_(sanitised(options)), impl_(std::make_shared<Impl>()) {}

void CompletenessMap::update(const ObjectMap& map, const RgbdFrame& frame, const Isometry3& T_world_camera) {
  if (impl_.use_count() > 1) impl_ = std::make_shared<Impl>(*impl_);  // copies keep their own grids
  sync_grids(impl_->grids, map, options_.cell_m);

  const cv::Mat& depth = frame.depth;
  if (depth.empty() || depth.type() != CV_32FC1 || depth.cols != frame.K.width || depth.rows != frame.K.height)
    return;
  const CameraView view = make_camera_view(T_world_camera, frame.K, map.table);
  if (!view.valid) return;
  const SolidSet solids(map, view.T_camera_world, frame.K);
  const double tol = options_.depth_tolerance_m;
  const float occ = static_cast<float>(options_.log_odds_occupied), fre = static_cast<float>(options_.log_odds_free);
  const float lo = static_cast<float>(options_.log_odds_min), hi = static_cast<float>(options_.log_odds_max);
  std::set<int> done;
  for (const auto& o : map.objects) {
    if (!done.insert(o.id).second || !valid_object(o)) continue;
    auto it = impl_->grids.find(o.id);
    if (it == impl_->grids.end()) continue;
    SurfaceGrid& grid = it->second;
    auto& visible = impl_->scratch;
    visible.clear();
    visible_cells(grid, view, solids, options_, &visible);
    for (const auto& v : visible) {
      const float d = depth.at<float>(v.py, v.px);
      if (!(std::isfinite(d) && d > 0.0f)) continue;  // no valid depth: not visible
      if (d < v.depth - tol) continue;                // a nearer surface hides the cell
      SurfaceCell& c = grid.cells[v.index];
      const float step = d <= v.depth + tol ? occ : fre;  // surface in the cell, or seen through
      c.log_odds = std::clamp(c.log_odds + step, lo, hi);
      refresh_entropy(c);
    }
  }
}

std::vector<ObjectCompleteness> CompletenessMap::stats() const {
  std::vector<ObjectCompleteness> out;
  out.reserve(impl_->grids.size());
  for (const auto& [id, g] : impl_->grids) out.push_back(grid_stats(g));
  return out;
}

std::optional<ObjectCompleteness> CompletenessMap::stats(int object_id) const {
  const auto it = impl_->grids.find(object_id);
  if (it == impl_->grids.end()) return std::nullopt;
  return grid_stats(it->second);
}

void CompletenessMap::annotate(ObjectMap& map) const {
  for (auto& o : map.objects) {
    const auto it = impl_->grids.find(o.id);
    if (it == impl_->grids.end()) continue;
    const ObjectCompleteness s = grid_stats(it->second);
    o.entropy = s.entropy;
    o.completeness = s.occupied_ratio;
  }
}

}  // namespace activemap::slam::completeness
