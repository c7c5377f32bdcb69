#pragma once
// Integer voxel coordinates of a point on a grid of `cell` metres, hashable: the key of
// "one point per voxel" point sets.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace activemap::slam {

struct VoxelKey {
  int64_t x = 0, y = 0, z = 0;
  bool operator==(const VoxelKey& o) const { return x == o.x && y == o.y && z == o.z; }
  // inv_cell = 1 / cell size (1/m).
  static VoxelKey of(const Eigen::Vector3d& p, double inv_cell) {
    return {static_cast<int64_t>(std::floor(p.x() * inv_cell)), static_cast<int64_t>(std::floor(p.y() * inv_cell)),
            static_cast<int64_t>(std::floor(p.z() * inv_cell))};
  }
};

struct VoxelKeyHash {
  size_t operator()(const VoxelKey& k) const {
    return static_cast<size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};

}  // namespace activemap::slam
