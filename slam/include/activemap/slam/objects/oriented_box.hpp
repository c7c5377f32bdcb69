#pragma once
// A cuboid in the world: centre, rotation R_world_object (R = Rz(yaw) Ry(pitch) Rx(roll)),
// half extents (object frame), metres.
#include <Eigen/Core>
#include <array>
#include <utility>

namespace activemap::slam::objects {

struct OrientedBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_world_object = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();

  // Corner i has signs (bit0 -> x, bit1 -> y, bit2 -> z): -1 when the bit is 0.
  std::array<Eigen::Vector3d, 8> corners_world() const {
    std::array<Eigen::Vector3d, 8> c;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
      c[i] = centre + R_world_object * s.cwiseProduct(half_extents);
    }
    return c;
  }
};

// The 12 edges as corner index pairs: 4 along x, 4 along y (the "horizontal" edges of an
// upright box), then 4 along z.
inline constexpr std::array<std::pair<int, int>, 12> kBoxEdges = {{
    {0, 1},
    {2, 3},
    {4, 5},
    {6, 7},  // along x
    {0, 2},
    {1, 3},
    {4, 6},
    {5, 7},  // along y
    {0, 4},
    {1, 5},
    {2, 6},
    {3, 7},  // along z
}};

}  // namespace activemap::slam::objects
