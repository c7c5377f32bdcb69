// Volume, centre of mass and inertia of solids of unit density against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mass_properties.hpp"

namespace activemap::physics {
namespace {

std::vector<Eigen::Vector3d> box_corners(const Eigen::Isometry3d& T, const Eigen::Vector3d& h) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i)
    v.push_back(T * Eigen::Vector3d((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z()));
  return v;
}

// The 6 faces of box_corners' vertices, mixed windings.
std::vector<std::vector<int>> box_faces() {
  return {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
}

Eigen::Matrix3d box_inertia(const Eigen::Vector3d& h) {  // about the centre, unit density
  const double m = 8 * h.x() * h.y() * h.z();
  const Eigen::Vector3d s = 2 * h;
  return (m / 12.0 * Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                                     s.x() * s.x() + s.y() * s.y()))
      .asDiagonal();
}

TEST(MassProperties, TetrahedronVolumeAndCentroid) {
  SolidMoments m;
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.add_convex_polyhedron(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
  EXPECT_NEAR(m.volume(), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR((m.centre_of_mass() - Eigen::Vector3d(0.25, 0.25, 0.25)).norm(), 0.0, 1e-12);
  // Canonical tetrahedron: integral of x^2 = 1/60, of x y = 1/120 (about the origin);
  // about the centroid: Ixx = 2 (1/60) - 2 V (1/4)^2 ... written out:
  const double V = 1.0 / 6.0, c = 0.25;
  const double sxx = 1.0 / 60 - V * c * c, sxy = 1.0 / 120 - V * c * c;
  const Eigen::Matrix3d I = m.inertia_about_centre();
  EXPECT_NEAR(I(0, 0), 2 * sxx, 1e-12);
  EXPECT_NEAR(I(0, 1), -sxy, 1e-12);
}

TEST(MassProperties, RotatedOffsetBoxAsPolyhedronAndAsBox) {
  const Eigen::Vector3d h(0.05, 0.1, 0.02);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
  const Eigen::Matrix3d expected = T.linear() * box_inertia(h) * T.linear().transpose();

  SolidMoments poly;
  poly.add_convex_polyhedron(box_corners(T, h), box_faces());
  SolidMoments box;
  box.add_box(T, h);
  for (const SolidMoments* m : {&poly, &box}) {
    EXPECT_NEAR(m->volume(), 8 * h.prod(), 1e-12);
    EXPECT_NEAR((m->centre_of_mass() - T.translation()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((m->inertia_about_centre() - expected).norm(), 0.0, 1e-12);
  }
  const PrincipalFrame f = principal_frame(box.centre_of_mass(), box.inertia_about_centre());
  EXPECT_NEAR(f.T_frame_principal.linear().determinant(), 1.0, 1e-12);
  const Eigen::Vector3d d = box_inertia(h).diagonal();
  std::vector<double> want = {d.x(), d.y(), d.z()};
  std::sort(want.begin(), want.end());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.moments[i], want[i], 1e-12);
}

TEST(MassProperties, TwoBoxesParallelAxis) {
  // Two unit cubes side by side along x = one 2 x 1 x 1 box.
  SolidMoments two;
  const Eigen::Vector3d h(0.5, 0.5, 0.5);
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity(), right = Eigen::Isometry3d::Identity();
  left.translation() = Eigen::Vector3d(-0.5, 0, 0);
  right.translation() = Eigen::Vector3d(0.5, 0, 0);
  two.add_box(left, h);
  two.add_box(right, h);
  EXPECT_NEAR(two.volume(), 2.0, 1e-12);
  EXPECT_NEAR(two.centre_of_mass().norm(), 0.0, 1e-12);
  EXPECT_NEAR((two.inertia_about_centre() - box_inertia(Eigen::Vector3d(1, 0.5, 0.5))).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace activemap::physics
