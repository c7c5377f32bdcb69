#pragma once
// Mass properties of solids of unit density: volume, centre of mass and inertia tensor,
// accumulated over parts (tetrahedra of a convex polyhedron, boxes of a compound).
#include <Eigen/Geometry>
#include <vector>

namespace activemap::physics {

class SolidMoments {
 public:
  // A convex polyhedron given by its vertices and its faces (vertex indices of planar
  // polygons, any winding): decomposed into tetrahedra from an interior point.
  void add_convex_polyhedron(const std::vector<Eigen::Vector3d>& vertices,
                             const std::vector<std::vector<int>>& faces);
  // A box with half extents h at pose T_frame_box.
  void add_box(const Eigen::Isometry3d& T_frame_box, const Eigen::Vector3d& half_extents);

  double volume() const { return volume_; }
  Eigen::Vector3d centre_of_mass() const;
  // Inertia tensor about the centre of mass, unit density (kg m^2 per kg/m^3).
  Eigen::Matrix3d inertia_about_centre() const;

 private:
  double volume_ = 0.0;
  Eigen::Vector3d first_ = Eigen::Vector3d::Zero();   // integral of x dV
  Eigen::Matrix3d second_ = Eigen::Matrix3d::Zero();  // integral of x x^T dV
};

// Principal frame of an inertia tensor: T_frame_principal (origin at the centre of mass,
// axes the principal axes, right-handed) and the principal moments.
struct PrincipalFrame {
  Eigen::Isometry3d T_frame_principal = Eigen::Isometry3d::Identity();
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};
PrincipalFrame principal_frame(const Eigen::Vector3d& centre, const Eigen::Matrix3d& inertia);

}  // namespace activemap::physics
