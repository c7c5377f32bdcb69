#include "activemap/slam/mapping/object_voxels.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::slam {

namespace {
bool less_xyz(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() < b.x() || (a.x() == b.x() && (a.y() < b.y() || (a.y() == b.y() && a.z() < b.z())));
}

// splitmix64's finaliser: every bit of the result depends on every bit of the input.
uint64_t mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

uint64_t voxel_hash(const VoxelKey& k, uint64_t seed) {
  uint64_t h = mix(seed + 0x9E3779B97F4A7C15ull);
  for (int64_t c : {k.x, k.y, k.z}) h = mix(h ^ static_cast<uint64_t>(c));
  return h;
}

constexpr int kMaxLevel = 40;  // a 2^-40 share: no finite cloud keeps more than a few points
}  // namespace

ObjectVoxels::ObjectVoxels(double cell_m, int max_points, uint64_t seed)
    : cell_m_(cell_m > 0.0 && std::isfinite(cell_m) ? cell_m : 0.004),
      max_points_(max_points),
      seed_(seed) {}

bool ObjectVoxels::kept(const VoxelKey& k) const {
  return level_ == 0 || (voxel_hash(k, seed_) >> (64 - level_)) == 0;
}

void ObjectVoxels::add(const std::vector<Eigen::Vector3d>& points) {
  const double inv = 1.0 / cell_m_;
  std::vector<Eigen::Vector3d> added;
  for (const auto& p : points) {
    const VoxelKey k = VoxelKey::of(p, inv);
    if (kept(k) && voxels_.try_emplace(k, p).second && sorted_valid_) added.push_back(p);
  }
  merge_sorted(std::move(added));
  enforce_budget();
}

// Issue 18: the sorted points kept up to date (the new ones sorted and merged in) rather than
// sorted afresh at the next points(): the same order, in O(N + n log n).
void ObjectVoxels::merge_sorted(std::vector<Eigen::Vector3d> added) {
  if (!sorted_valid_ || added.empty()) return;
  std::sort(added.begin(), added.end(), less_xyz);
  const auto mid = static_cast<std::ptrdiff_t>(sorted_.size());
  sorted_.insert(sorted_.end(), added.begin(), added.end());
  std::inplace_merge(sorted_.begin(), sorted_.begin() + mid, sorted_.end(), less_xyz);
}

void ObjectVoxels::add(const ObjectVoxels& other) {
  thin_to(std::max(level_, other.level_));
  const double inv = 1.0 / cell_m_;
  if (other.cell_m_ == cell_m_) {
    for (const auto& [k, v] : other.voxels_)
      if (kept(k)) voxels_.try_emplace(k, v);
  } else {  // another grid: its points on this one, in their sorted order
    for (const auto& p : other.points()) {
      const VoxelKey k = VoxelKey::of(p, inv);
      if (kept(k)) voxels_.try_emplace(k, p);
    }
  }
  sorted_valid_ = false;
  enforce_budget();
}

const std::vector<Eigen::Vector3d>& ObjectVoxels::points() const {
  if (!sorted_valid_) {
    sorted_.clear();
    sorted_.reserve(voxels_.size());
    for (const auto& [k, v] : voxels_) sorted_.push_back(v);
    std::sort(sorted_.begin(), sorted_.end(), less_xyz);
    sorted_valid_ = true;
  }
  return sorted_;
}

Eigen::Vector3d ObjectVoxels::centroid() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& [k, v] : voxels_) c += v;
  return voxels_.empty() ? c : Eigen::Vector3d(c / static_cast<double>(voxels_.size()));
}

void ObjectVoxels::enforce_budget() {
  if (max_points_ <= 0) return;
  while (static_cast<int>(voxels_.size()) > max_points_ && level_ < kMaxLevel) thin_to(level_ + 1);
}

void ObjectVoxels::thin_to(int level) {
  level = std::min(level, kMaxLevel);
  if (level <= level_) return;
  level_ = level;
  std::erase_if(voxels_, [&](const auto& kv) { return !kept(kv.first); });
  // Every point lies in the voxel it keys (add computes the key from the point).
  const double inv = 1.0 / cell_m_;
  if (sorted_valid_) std::erase_if(sorted_, [&](const Eigen::Vector3d& p) { return !kept(VoxelKey::of(p, inv)); });
}

}  // namespace activemap::slam
