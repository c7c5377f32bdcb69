// Binary entropy of a cell (SPEC 3) and the log-odds -> probability map.
#include <cmath>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "surface_grid.hpp"

namespace activemap::slam::completeness {

double cell_entropy(double p) {
  if (!(p > 0.0 && p < 1.0)) return 0.0;  // also NaN
  return -p * std::log(p) - (1.0 - p) * std::log1p(-p);
}

double cell_probability(double log_odds) { return 1.0 / (1.0 + std::exp(-log_odds)); }

void refresh_entropy(SurfaceCell& cell) {
  cell.entropy = static_cast<float>(cell_entropy(cell_probability(cell.log_odds)));
}

}  // namespace activemap::slam::completeness
