#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "activemap/slam/objects/robust_faces.hpp"
#include "activemap/slam/objects/tight_box.hpp"

using namespace activemap::slam::objects;

namespace {
// Noisy points on the top, -x and -y faces of a box (object frame centred, rotated by yaw
// about z, standing on z = 0): what a camera in the -x, -y quadrant above it sees.
std::vector<Eigen::Vector3d> seen_faces(const Eigen::Vector3d& centre, const Eigen::Vector3d& h,
                                        double yaw, double sigma, int per_face, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Matrix3d R = table_aligned_rotation(Eigen::Vector3d::UnitZ(), yaw);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < per_face; ++i) {
    pts.push_back(centre + R * Eigen::Vector3d(u(rng) * h.x(), u(rng) * h.y(), h.z() + n(rng)));
    pts.push_back(centre + R * Eigen::Vector3d(-h.x() + n(rng), u(rng) * h.y(), u(rng) * h.z()));
    pts.push_back(centre + R * Eigen::Vector3d(u(rng) * h.x(), -h.y() + n(rng), u(rng) * h.z()));
  }
  return pts;
}
}  // namespace

// The tight box of noisy face points lies at their extremes, about 3 sigma outside each
// seen face; the robust faces are the faces' medians, the unseen +x and +y faces and the
// bottom stay where the box had them.
TEST(RobustFaces, SeenFacesMoveToTheirPointsMedian) {
  const Eigen::Vector3d centre(0.45, 0.1, 0.04), h(0.05, 0.03, 0.04);
  const double yaw = 0.4, sigma = 0.0015;
  const Eigen::Matrix3d R = table_aligned_rotation(Eigen::Vector3d::UnitZ(), yaw);
  const auto pts = seen_faces(centre, h, yaw, sigma, 600, 5);
  auto tight = tight_box(pts, R);
  ASSERT_TRUE(tight.has_value());
  const Eigen::Vector3d tight_top =
      tight->centre + R * Eigen::Vector3d(0, 0, tight->half_extents.z());
  EXPECT_GT(tight_top.z() - 0.08, 2.0 * sigma);  // the maximum's bias
  // The tight box's +x / +y faces are the points' extremes too: put them at the truth
  // plus 1 mm, as the optimisation would leave an unseen face, and the bottom on z = 0.
  OrientedBox b;
  b.R_world_object = R;
  const Eigen::Vector3d lo_local = R.transpose() * (tight->centre - centre) - tight->half_extents;
  const Eigen::Vector3d hi_local(
      h.x() + 0.001, h.y() + 0.001,
      tight->half_extents.z() + (R.transpose() * (tight->centre - centre)).z());
  const Eigen::Vector3d lo(lo_local.x(), lo_local.y(), -h.z());
  b.half_extents = 0.5 * (hi_local - lo);
  b.centre = centre + R * (0.5 * (hi_local + lo));
  const RobustFacesResult r = robust_cuboid_faces(b, pts);
  EXPECT_EQ(r.faces_moved, 3);  // top, -x, -y
  const Eigen::Vector3d c_local = R.transpose() * (r.box.centre - centre);
  const Eigen::Vector3d lo_r = c_local - r.box.half_extents, hi_r = c_local + r.box.half_extents;
  EXPECT_NEAR(hi_r.z(), h.z(), 0.0004);
  EXPECT_NEAR(lo_r.x(), -h.x(), 0.0004);
  EXPECT_NEAR(lo_r.y(), -h.y(), 0.0004);
  EXPECT_NEAR(hi_r.x(), h.x() + 0.001, 1e-9);  // unseen: kept
  EXPECT_NEAR(hi_r.y(), h.y() + 0.001, 1e-9);
  EXPECT_NEAR(lo_r.z(), -h.z(), 1e-9);  // the bottom: kept
  const Eigen::Vector3d expected =
      centre + R * Eigen::Vector3d(0.0005, 0.0005, 0.0);  // the kept faces' 1 mm
  EXPECT_LT((r.box.centre - expected).norm(), 0.0005);
  EXPECT_GT((b.centre - expected).norm(), 0.0015);
}

TEST(RobustFaces, FewPointsOrABigShiftLeaveTheBox) {
  const Eigen::Vector3d centre(0.4, 0.0, 0.03), h(0.03, 0.03, 0.03);
  OrientedBox b;
  b.centre = centre;
  b.half_extents = h;
  const auto few = seen_faces(centre, h, 0.0, 0.001, 10, 9);  // 10 per face, of 20 needed
  RobustFacesResult r = robust_cuboid_faces(b, few);
  EXPECT_EQ(r.faces_moved, 0);
  EXPECT_EQ(r.box.centre, b.centre);
  EXPECT_EQ(r.box.half_extents, b.half_extents);
  // Points 8 mm inside the top (inside the band, beyond max_shift 5 mm): kept.
  std::vector<Eigen::Vector3d> low_top;
  for (int i = 0; i < 50; ++i)
    low_top.emplace_back(0.4 + 0.0005 * (i % 10), 0.0005 * (i / 10), 0.052);
  RobustFacesOptions o;
  o.max_shift_m = 0.005;
  r = robust_cuboid_faces(b, low_top, o);
  EXPECT_EQ(r.faces_moved, 0);
  o.max_shift_m = 0.01;
  r = robust_cuboid_faces(b, low_top, o);
  EXPECT_EQ(r.faces_moved, 1);
  EXPECT_NEAR(r.box.centre.z() + r.box.half_extents.z(), 0.052, 1e-12);
  // Nothing finite: nothing moves.
  r = robust_cuboid_faces(b, {Eigen::Vector3d::Constant(std::nan(""))});
  EXPECT_EQ(r.faces_moved, 0);
}
