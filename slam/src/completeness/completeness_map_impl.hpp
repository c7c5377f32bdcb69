#pragma once
// CompletenessMap's state: one surface grid per gridded object, by id. Private.
#include <map>
#include <vector>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "grid_visibility.hpp"
#include "surface_grid.hpp"

namespace activemap::slam::completeness {

struct CompletenessMap::Impl {
  std::map<int, SurfaceGrid> grids;
  std::vector<VisibleCell> scratch;  // update()'s visible-cell buffer
};

ObjectCompleteness grid_stats(const SurfaceGrid& grid);

}  // namespace activemap::slam::completeness
