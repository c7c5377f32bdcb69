#include "activemap/slam/tracking/local_map.hpp"

#include <algorithm>

namespace activemap::slam::tracking {

uint64_t LocalMap::add_point(const Eigen::Vector3d& p_world, const cv::Mat& descriptor, cv::Vec3b colour,
                             uint64_t keyframe_id) {
  MapPoint p;
  p.id = next_point_++;
  p.p_world = p_world;
  p.descriptor = descriptor.clone();
  p.colour = colour;
  p.first_keyframe = keyframe_id;
  points_.emplace(p.id, std::move(p));
  return next_point_ - 1;
}

Keyframe& LocalMap::add_keyframe(Keyframe kf) {
  kf.id = keyframes_.empty() ? 0 : keyframes_.back().id + 1;
  if (kf.point_of_keypoint.size() != kf.features.size()) kf.point_of_keypoint.assign(kf.features.size(), -1);
  keyframes_.push_back(std::move(kf));
  return keyframes_.back();
}

void LocalMap::add_observation(Keyframe& kf, uint64_t point_id, int keypoint) {
  MapPoint* p = point(point_id);
  if (!p || keypoint < 0 || static_cast<size_t>(keypoint) >= kf.features.size()) return;
  if (kf.point_of_keypoint[static_cast<size_t>(keypoint)] >= 0) return;
  Observation o;
  o.point_id = point_id;
  o.keypoint = keypoint;
  o.uv = kf.features.uv[static_cast<size_t>(keypoint)];
  o.depth = kf.features.depth[static_cast<size_t>(keypoint)];
  kf.observations.push_back(o);
  kf.point_of_keypoint[static_cast<size_t>(keypoint)] = static_cast<int64_t>(point_id);
  ++p->keyframe_observations;
}

void LocalMap::remove_point(uint64_t point_id) {
  if (points_.erase(point_id) == 0) return;
  for (auto& kf : keyframes_) {
    auto& obs = kf.observations;
    for (const auto& o : obs)
      if (o.point_id == point_id) kf.point_of_keypoint[static_cast<size_t>(o.keypoint)] = -1;
    obs.erase(std::remove_if(obs.begin(), obs.end(), [&](const Observation& o) { return o.point_id == point_id; }),
              obs.end());
  }
}

MapPoint* LocalMap::point(uint64_t id) {
  auto it = points_.find(id);
  return it == points_.end() ? nullptr : &it->second;
}

std::vector<size_t> LocalMap::window(size_t n) const {
  std::vector<size_t> w;
  const size_t start = keyframes_.size() > n ? keyframes_.size() - n : 0;
  for (size_t i = start; i < keyframes_.size(); ++i) w.push_back(i);
  return w;
}

std::vector<uint64_t> LocalMap::points_seen_by(const std::vector<size_t>& kfs) const {
  std::vector<uint64_t> ids;
  for (size_t k : kfs)
    for (const auto& o : keyframes_[k].observations) ids.push_back(o.point_id);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace activemap::slam::tracking
