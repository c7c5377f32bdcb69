#include "activemap/slam/objects/top_view_outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace activemap::slam::objects {

std::vector<Eigen::Vector2d> top_view_outline(const std::vector<Eigen::Vector2d>& top) {
  std::vector<Eigen::Vector2d> outline;
  if (top.empty()) return outline;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : top) centroid += p;
  centroid /= static_cast<double>(top.size());
  constexpr int kSectors = 72;
  std::vector<int> far(kSectors, -1);
  std::vector<double> far_d(kSectors, -1.0);
  for (size_t i = 0; i < top.size(); ++i) {
    const Eigen::Vector2d d = top[i] - centroid;
    const double a = std::atan2(d.y(), d.x()) + std::numbers::pi;
    const int k = std::clamp(static_cast<int>(a / (2.0 * std::numbers::pi) * kSectors), 0, kSectors - 1);
    if (d.norm() > far_d[static_cast<size_t>(k)]) {
      far_d[static_cast<size_t>(k)] = d.norm();
      far[static_cast<size_t>(k)] = static_cast<int>(i);
    }
  }
  for (int i : far)
    if (i >= 0) outline.push_back(top[static_cast<size_t>(i)]);
  return outline;
}

}  // namespace activemap::slam::objects
