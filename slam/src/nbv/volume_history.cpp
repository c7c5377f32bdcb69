// Volume history of each object and its Gaussian likelihood p_V (SPEC 4).
#include <cmath>

#include "activemap/slam/nbv/view_utility.hpp"

namespace activemap::slam::nbv {

void VolumeHistory::add(const ObjectMap& map) {
  for (const auto& o : map.objects) {
    if (!valid_object(o)) continue;
    const double v = o.volume();
    if (std::isfinite(v) && v > 0.0) volumes_[o.id].push_back(v);
  }
}

int VolumeHistory::count(int object_id) const {
  const auto it = volumes_.find(object_id);
  return it == volumes_.end() ? 0 : static_cast<int>(it->second.size());
}

// p_V = exp(-z^2 / 2), z = (V_t - mean(V_0..t-1)) / (0.1 mean(V_0..t-1)).
double VolumeHistory::p_v(int object_id) const {
  const auto it = volumes_.find(object_id);
  if (it == volumes_.end() || it->second.size() < 2) return 0.0;
  const auto& v = it->second;
  double mean = 0.0;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) mean += v[i];
  mean /= static_cast<double>(v.size() - 1);
  if (!(mean > 0.0)) return 0.0;
  const double z = (v.back() - mean) / (0.1 * mean);
  return std::exp(-0.5 * z * z);
}

}  // namespace activemap::slam::nbv
