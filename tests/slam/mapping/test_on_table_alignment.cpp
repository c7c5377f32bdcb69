// align_on_table on a case whose answer is known: a view of a box's two visible sides and
// top, moved by a known turn about the table normal and a shift along the table, is taken
// back onto the box's full surface.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "activemap/slam/mapping/on_table_alignment.hpp"

using namespace activemap::slam;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Points every 3 mm on the surface of an upright box (centre c, half extents h, yaw 0), its
// bottom on z = 0; `visible_only`: the -x, -y faces and the top (what one view sees).
std::vector<Eigen::Vector3d> box_surface(const Eigen::Vector3d& c, const Eigen::Vector3d& h, bool visible_only) {
  std::vector<Eigen::Vector3d> pts;
  const double s = 0.003;
  for (double a = -h.x(); a <= h.x(); a += s)
    for (double b = -h.y(); b <= h.y(); b += s) pts.push_back(c + Eigen::Vector3d(a, b, h.z()));  // top
  for (double a = -h.x(); a <= h.x(); a += s)
    for (double z = -h.z(); z <= h.z(); z += s) {
      pts.push_back(c + Eigen::Vector3d(a, -h.y(), z));
      if (!visible_only) pts.push_back(c + Eigen::Vector3d(a, h.y(), z));
    }
  for (double b = -h.y(); b <= h.y(); b += s)
    for (double z = -h.z(); z <= h.z(); z += s) {
      pts.push_back(c + Eigen::Vector3d(-h.x(), b, z));
      if (!visible_only) pts.push_back(c + Eigen::Vector3d(h.x(), b, z));
    }
  return pts;
}

Isometry3 turn_and_shift(double yaw, const Eigen::Vector2d& shift, const Eigen::Vector3d& about) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = about - T.linear() * about + Eigen::Vector3d(shift.x(), shift.y(), 0.0);
  return T;
}
}  // namespace

TEST(OnTableAlignment, RecoversAKnownTurnAndShiftOfAPartialView) {
  const Eigen::Vector3d c(0.45, 0.1, 0.06), h(0.05, 0.035, 0.06);
  const auto model = box_surface(c, h, false);
  // The object really stands turned by 6 deg and shifted by (9, -6) mm from where the model
  // believes: the view sees it there.
  const Isometry3 T_true_model = turn_and_shift(6.0 * kDeg, {0.009, -0.006}, c);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 0.001);
  std::vector<Eigen::Vector3d> view;
  for (const auto& p : box_surface(c, h, true))
    view.push_back(T_true_model * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  const OnTableAlignment a = align_on_table(view, model, Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(a.ok) << a.why;
  // T_model_source should be the inverse of the true motion.
  const Isometry3 E = a.T_model_source * T_true_model;
  EXPECT_LT(E.translation().norm() + (E.linear() * c - c).norm(), 0.0015);
  EXPECT_LT(Eigen::AngleAxisd(E.linear()).angle(), 0.3 * kDeg);
  EXPECT_GT(a.pairs, 100);
  EXPECT_LT(a.rms_m, 0.002);
  EXPECT_NEAR(a.turn_rad, 6.0 * kDeg, 0.3 * kDeg);
}

TEST(OnTableAlignment, TheIdentityStaysTheIdentity) {
  const Eigen::Vector3d c(0.4, -0.1, 0.05), h(0.04, 0.04, 0.05);
  const OnTableAlignment a = align_on_table(box_surface(c, h, true), box_surface(c, h, false), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(a.ok) << a.why;
  EXPECT_LT(a.shift_m, 1e-4);
  EXPECT_LT(a.turn_rad, 0.05 * kDeg);
}

TEST(OnTableAlignment, FarApartOrTooFewPointsIsNoAlignment) {
  const Eigen::Vector3d c(0.4, -0.1, 0.05), h(0.04, 0.04, 0.05);
  const auto model = box_surface(c, h, false);
  std::vector<Eigen::Vector3d> far;
  for (const auto& p : box_surface(c, h, true)) far.push_back(p + Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_FALSE(align_on_table(far, model, Eigen::Vector3d::UnitZ()).ok);
  EXPECT_FALSE(align_on_table({c, c}, model, Eigen::Vector3d::UnitZ()).ok);
  EXPECT_FALSE(align_on_table(model, model, Eigen::Vector3d::Zero()).ok);
}
