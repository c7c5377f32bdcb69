#pragma once
// The points of one map object (SPEC 2.2: the associated points it keeps): one point per
// `cell_m` (4 mm) voxel, the first that falls in it. Beyond SPEC (issue 15, real-size
// objects): a points budget. While the object holds more than `max_points` voxels, the
// share of voxels it keeps halves: a voxel is kept when the top `level` bits of a seeded
// hash of its key are zero (level 0: every voxel). The kept points are therefore exactly
// the unbudgeted points of a seeded random 2^-level share of the voxels, chosen by position
// alone — independent of the order points arrive and of merges — so the cloud keeps its
// density pattern: a surface's points and the stray points around it (floor noise a box-plot
// or table filter left) thin alike, where a coarser voxel grid would keep every isolated
// stray point and merge the surface's, enriching the outliers the isolation forest and the
// slice refinement must reject. With it every per-point stage of the refit (isolation
// forest, tight boxes, slice refinement, Ceres, robust faces) and of the association
// (Mann-Whitney, Welch) is bounded: a grey cabinet seen from 2 m, whose 6 mm depth noise
// fills new 4 mm voxels with every view, keeps as many points as a large desk object.
// An object that never exceeds the budget keeps exactly the points it had without one.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "activemap/slam/geometry/voxel_key.hpp"

namespace activemap::slam {

class ObjectVoxels {
 public:
  // cell_m > 0 (else 4 mm); max_points <= 0: no budget; seed: the voxel hash's.
  explicit ObjectVoxels(double cell_m = 0.004, int max_points = 0, uint64_t seed = 1);

  // Adds the points (one per empty kept voxel, in the given order), then halves the kept
  // share while over budget.
  void add(const std::vector<Eigen::Vector3d>& points);
  // Adds another object's points (a merge), at the smaller kept share of the two.
  void add(const ObjectVoxels& other);

  // The points, sorted by (x, y, z) (a deterministic order); sorted once, then kept sorted
  // as points come and go.
  const std::vector<Eigen::Vector3d>& points() const;
  Eigen::Vector3d centroid() const;
  size_t size() const { return voxels_.size(); }
  bool empty() const { return voxels_.empty(); }
  double cell_m() const { return cell_m_; }
  int level() const { return level_; }  // the kept share of voxels is 2^-level
  bool kept(const VoxelKey& k) const;

 private:
  void thin_to(int level);
  void merge_sorted(std::vector<Eigen::Vector3d> added);
  void enforce_budget();

  double cell_m_;
  int max_points_;
  uint64_t seed_;
  int level_ = 0;
  std::unordered_map<VoxelKey, Eigen::Vector3d, VoxelKeyHash> voxels_;
  mutable std::vector<Eigen::Vector3d> sorted_;
  mutable bool sorted_valid_ = false;
};

}  // namespace activemap::slam
