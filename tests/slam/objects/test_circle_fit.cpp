#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <string>

#include "activemap/slam/objects/circle_fit.hpp"

using namespace activemap::slam::objects;

TEST(CircleFit, NoisyArc) {
  // A 120-deg arc of radius 4 cm, 1 mm noise: Kasa is biased on short arcs, the
  // geometric refinement removes most of it.
  std::mt19937_64 rng(21);
  std::normal_distribution<double> n(0.0, 0.001);
  std::uniform_real_distribution<double> a(-M_PI / 3, M_PI / 3);
  const Eigen::Vector2d c(0.35, -0.1);
  const double r = 0.04;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 300; ++i) {
    const double t = a(rng);
    pts.push_back(c + (r + n(rng)) * Eigen::Vector2d(std::cos(t), std::sin(t)));
  }
  const auto kasa = fit_circle_kasa(pts);
  const auto fit = fit_circle(pts);
  ASSERT_EQ(fit.status, Status::ok);
  EXPECT_NEAR(fit.radius, r, 0.002);
  EXPECT_NEAR((fit.centre - c).norm(), 0.0, 0.002);
  EXPECT_NEAR(fit.rms, 0.001, 0.0003);
  EXPECT_LE(fit.rms, kasa.rms + 1e-12);
}

TEST(CircleFit, ExactAndDegenerate) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(1 + 2 * std::cos(i), 3 + 2 * std::sin(i));
  const auto f = fit_circle(pts);
  EXPECT_NEAR(f.radius, 2.0, 1e-9);
  EXPECT_NEAR(f.centre.x(), 1.0, 1e-9);
  EXPECT_EQ(fit_circle({{0, 0}, {1, 1}}).status, Status::too_few_points);
  EXPECT_EQ(fit_circle({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).status, Status::degenerate);
  EXPECT_EQ(fit_circle({{0, 0}, {1, std::nan("")}, {2, 0}, {1, 1}}).status,
            Status::non_finite_input);
}

TEST(CylinderFit, UprightCylinderFromSidePoints) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> n(0.0, 0.0005);
  std::uniform_real_distribution<double> a(-2.0, 1.0), z(0.012, 0.12);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 500; ++i) {
    const double t = a(rng);
    pts.emplace_back(0.3 + 0.035 * std::cos(t) + n(rng), 0.2 + 0.035 * std::sin(t) + n(rng),
                     z(rng));
  }
  const Eigen::Hyperplane<double, 3> table(Eigen::Vector3d::UnitZ(), 0.0);
  const auto c = fit_upright_cylinder(pts, &table);
  ASSERT_EQ(c.status, Status::ok);
  EXPECT_NEAR(c.radius, 0.035, 0.001);
  EXPECT_NEAR(c.centre.x(), 0.3, 0.001);
  EXPECT_NEAR(c.centre.y(), 0.2, 0.001);
  EXPECT_NEAR(c.half_height, 0.06, 0.001);  // from the table to the top
  EXPECT_NEAR(c.centre.z(), 0.06, 0.001);
  const auto free = fit_upright_cylinder(pts);  // no table: from the lowest point
  EXPECT_NEAR(free.half_height, 0.054, 0.001);
}

// A camera above a closed cup sees its top disc (points inside the circle) and a third
// of its wall: the plain fit shrinks the radius, the boundary fit recovers it.
TEST(CylinderFit, TopDiscAndPartOfTheWallGiveTheTrueRadius) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> n(0.0, 0.0012);
  std::uniform_real_distribution<double> u(0.0, 1.0), wall(-1.0, 1.0), z(0.012, 0.10);
  const double r = 0.04, cx = 0.5, cy = -0.1;
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 800; ++i) {  // the top disc, uniform over its area
    const double rr = r * std::sqrt(u(rng)), t = 2.0 * M_PI * u(rng);
    pts.emplace_back(cx + rr * std::cos(t) + n(rng), cy + rr * std::sin(t) + n(rng), 0.10 + n(rng));
  }
  for (int i = 0; i < 400; ++i) {  // 2 rad of the wall
    const double t = wall(rng);
    pts.emplace_back(cx + r * std::cos(t) + n(rng), cy + r * std::sin(t) + n(rng), z(rng));
  }
  std::vector<Eigen::Vector2d> top;
  for (const auto& p : pts) top.push_back(p.head<2>());
  const auto plain = fit_circle(top);
  ASSERT_EQ(plain.status, Status::ok);
  EXPECT_LT(plain.radius, 0.9 * r);  // the bias this fit exists for
  const Eigen::Hyperplane<double, 3> table(Eigen::Vector3d::UnitZ(), 0.0);
  const auto c = fit_upright_cylinder(pts, &table);
  ASSERT_EQ(c.status, Status::ok);
  EXPECT_NEAR(c.radius, r, 0.002);
  EXPECT_NEAR(c.centre.x(), cx, 0.002);
  EXPECT_NEAR(c.centre.y(), cy, 0.002);
  // Points exactly on a circle: the boundary fit is the plain fit.
  std::vector<Eigen::Vector2d> ring;
  for (int i = 0; i < 40; ++i) ring.emplace_back(0.1 * std::cos(0.1 * i), 0.1 * std::sin(0.1 * i));
  const auto b = fit_circle_boundary(ring);
  ASSERT_EQ(b.status, Status::ok);
  EXPECT_NEAR(b.radius, 0.1, 1e-9);
}

// A camera above a solid cylinder sees thousands of noisy points of its top disc: the
// highest lies about 3 sigma above the true top, the robust top (the disc's median) within
// a millimetre; an open cup (its inside bottom seen deep below the rim) keeps the rim.
TEST(CylinderFit, RobustTopOfClosedAndOpenCylinders) {
  std::mt19937_64 rng(33);
  std::normal_distribution<double> n(0.0, 0.0015);
  std::uniform_real_distribution<double> u(0.0, 1.0), z(0.012, 0.12);
  const double r = 0.035, top = 0.12;
  std::vector<Eigen::Vector3d> wall, disc, inside;
  for (int i = 0; i < 1500; ++i) {
    const double t = 2.0 * M_PI * u(rng);
    wall.emplace_back(0.4 + r * std::cos(t) + n(rng), 0.1 + r * std::sin(t) + n(rng), z(rng));
  }
  for (int i = 0; i < 2000; ++i) {
    const double rr = r * std::sqrt(u(rng)), t = 2.0 * M_PI * u(rng);
    disc.emplace_back(0.4 + rr * std::cos(t), 0.1 + rr * std::sin(t), top + n(rng));
    inside.emplace_back(0.4 + 0.8 * rr * std::cos(t), 0.1 + 0.8 * rr * std::sin(t), 0.02 + n(rng));
  }
  const Eigen::Hyperplane<double, 3> table(Eigen::Vector3d::UnitZ(), 0.0);
  std::vector<Eigen::Vector3d> closed = wall;
  closed.insert(closed.end(), disc.begin(), disc.end());
  const auto highest = fit_upright_cylinder(closed, &table);
  ASSERT_EQ(highest.status, Status::ok);
  EXPECT_GT(2.0 * highest.half_height - top, 0.004);  // the bias of the maximum
  const auto robust = fit_upright_cylinder(closed, &table, CylinderTop::robust);
  ASSERT_EQ(robust.status, Status::ok);
  EXPECT_NEAR(2.0 * robust.half_height, top, 0.0005);
  EXPECT_NEAR(robust.centre.z(), top / 2, 0.0003);
  EXPECT_NEAR(robust.radius, highest.radius, 1e-12);  // the circle does not depend on it
  std::vector<Eigen::Vector3d> open = wall;
  open.insert(open.end(), inside.begin(), inside.end());
  const auto cup = fit_upright_cylinder(open, &table, CylinderTop::robust);
  ASSERT_EQ(cup.status, Status::ok);
  // The rim, not the inside bottom (10 cm below it): the 99th percentile of the wall sits
  // a few mm under the rim.
  EXPECT_NEAR(2.0 * cup.half_height, top, 0.005);
  EXPECT_TRUE(std::isnan(robust_cylinder_top({}, {}, Eigen::Vector2d::Zero(), 0.1)));
}

// A camera on the arm's side sees a closed cylinder's top disc and the near half of its
// wall. The boundary fit keeps the disc's rim (up to its 2 mm margin inside the circle),
// which pulls the circle in and towards the seen wall; on the wall points alone the circle
// is the true one.
TEST(CylinderFit, WallCircleIsNotPulledInByTheTopRim) {
  std::mt19937_64 rng(41);
  std::normal_distribution<double> n(0.0, 0.0012);
  std::uniform_real_distribution<double> u(0.0, 1.0), z(0.012, 0.09), near_half(M_PI / 2, 3 * M_PI / 2);
  const Eigen::Vector2d c(0.5, -0.05);
  const double r = 0.04, top = 0.10;
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 800; ++i) {
    const double t = near_half(rng), rr = r + n(rng);
    pts.emplace_back(c.x() + rr * std::cos(t), c.y() + rr * std::sin(t), z(rng));
  }
  for (int i = 0; i < 2500; ++i) {
    const double rr = r * std::sqrt(u(rng)), t = 2.0 * M_PI * u(rng);
    pts.emplace_back(c.x() + rr * std::cos(t), c.y() + rr * std::sin(t), top + n(rng));
  }
  const Eigen::Hyperplane<double, 3> table(Eigen::Vector3d::UnitZ(), 0.0);
  const auto boundary = fit_upright_cylinder(pts, &table, CylinderTop::robust, false);
  const auto wall = fit_upright_cylinder(pts, &table, CylinderTop::robust, true);
  ASSERT_EQ(boundary.status, Status::ok);
  ASSERT_EQ(wall.status, Status::ok);
  EXPECT_LT(boundary.radius, r - 0.0007);  // the rim's pull
  EXPECT_LT(boundary.centre.x(), c.x() - 0.0005);
  EXPECT_NEAR(wall.radius, r, 0.0005);
  EXPECT_NEAR((wall.centre.head<2>() - c).norm(), 0.0, 0.0005);
  EXPECT_NEAR(2.0 * wall.half_height, top, 0.0005);  // the top is the disc's either way
  // Too few wall points (a cylinder seen from straight above): the boundary fit stays.
  std::vector<Eigen::Vector3d> disc_only(pts.begin() + 800, pts.end());
  for (int i = 0; i < 10; ++i) disc_only.push_back(pts[static_cast<size_t>(i)]);
  const auto a = fit_upright_cylinder(disc_only, &table, CylinderTop::robust, false);
  const auto b = fit_upright_cylinder(disc_only, &table, CylinderTop::robust, true);
  ASSERT_EQ(b.status, Status::ok);
  EXPECT_EQ(a.radius, b.radius);
}

// A regression case from the simulator (scene 7, object strategy, seed 3): 117 points of a
// 9 cm mug's near wall, over 8 x 3 cm. The plain fit is an 8.3 cm circle, and the boundary
// rounds from it ran off to over 30 cm; that mug's solid then covered a cup, the class-confusion merge gave the cup its
// points, and the cup's circle grew to 13 cm and swallowed the book. Such a circle is now
// degenerate: no solid until the points say more.
TEST(CircleFit, ACircleFarLargerThanItsPointsIsDegenerate) {
  std::ifstream in(std::string(ACTIVEMAP_SOURCE_DIR) + "/tests/slam/objects/data/mug_arc_top_view.txt");
  ASSERT_TRUE(in.good());
  std::vector<Eigen::Vector2d> pts;
  double x, y;
  while (in >> x >> y) pts.emplace_back(x, y);
  ASSERT_EQ(pts.size(), 117u);
  EXPECT_GT(fit_circle(pts).radius, 0.08);  // above 0.75 of the 8.7 cm diagonal
  EXPECT_EQ(fit_circle_boundary(pts).status, Status::degenerate);
  // A clean 90 deg arc and a half circle still fit.
  for (double span : {M_PI / 2, M_PI}) {
    std::vector<Eigen::Vector2d> arc;
    for (int i = 0; i <= 60; ++i) {
      const double t = -0.5 * span + span * i / 60.0;
      arc.emplace_back(0.5 + 0.045 * std::cos(t), 0.08 + 0.045 * std::sin(t));
    }
    const auto f = fit_circle_boundary(arc);
    ASSERT_EQ(f.status, Status::ok) << span;
    EXPECT_NEAR(f.radius, 0.045, 1e-6);
  }
}

// A tapered cup (radius 3 cm at the foot, 4 cm at the rim, 10 cm tall) seen all round: the
// plain fit takes the mean wall; the tapered envelope takes the widest band (the rim's,
// within the band's half height of taper: 4 cm - 0.75 cm * 1/10 = 3.93 cm). A straight
// cylinder keeps its radius.
TEST(CircleFit, TaperedCupIsAsWideAsItsRim) {
  std::vector<Eigen::Vector3d> cup, can;
  for (int k = 0; k < 60; ++k) {
    const double z = 0.001 + 0.099 * k / 59.0;
    for (int a = 0; a < 72; ++a) {
      const double t = a * 2.0 * M_PI / 72.0;
      const double r = 0.03 + 0.01 * z / 0.1;
      cup.emplace_back(0.4 + r * std::cos(t), 0.1 + r * std::sin(t), z);
      can.emplace_back(0.4 + 0.035 * std::cos(t), 0.1 + 0.035 * std::sin(t), z);
    }
  }
  const Eigen::Hyperplane<double, 3> table(Eigen::Vector3d::UnitZ(), 0.0);
  const auto plain = fit_upright_cylinder(cup, &table, CylinderTop::robust, true, false);
  const auto envelope = fit_upright_cylinder(cup, &table, CylinderTop::robust, true, true);
  ASSERT_EQ(envelope.status, Status::ok);
  EXPECT_LT(plain.radius, 0.038);
  EXPECT_NEAR(envelope.radius, 0.0393, 0.001);
  const auto straight = fit_upright_cylinder(can, &table, CylinderTop::robust, true, true);
  EXPECT_NEAR(straight.radius, 0.035, 1e-4);
  EXPECT_TRUE(std::isnan(widest_band_radius({}, {}, Eigen::Vector2d::Zero(), 0.0, 0.1)));
}

// Issue 18: the boundary fit warm-started from the last keyframe's circle, and the cylinder
// fit that keeps its circles: a second view adds points; from the first view's circle the
// rounds reach the cold fit's circle (within 0.3 mm); a start far off is not used.
TEST(CylinderFit, BoundaryFitFromTheLastCircleMatchesTheColdFit) {
  std::mt19937_64 rng(22);
  std::normal_distribution<double> n(0.0, 0.0015);
  std::uniform_real_distribution<double> u(0.0, 1.0), z(0.012, 0.10);
  const double r = 0.04, cx = 0.5, cy = -0.1;
  auto view = [&](double from_rad, double to_rad, std::vector<Eigen::Vector3d>* pts) {
    for (int i = 0; i < 600; ++i) {  // the top disc
      const double rr = r * std::sqrt(u(rng)), t = 2.0 * M_PI * u(rng);
      pts->emplace_back(cx + rr * std::cos(t) + n(rng), cy + rr * std::sin(t) + n(rng), 0.10 + n(rng));
    }
    for (int i = 0; i < 500; ++i) {  // a stretch of the wall
      const double t = from_rad + (to_rad - from_rad) * u(rng);
      pts->emplace_back(cx + r * std::cos(t) + n(rng), cy + r * std::sin(t) + n(rng), z(rng));
    }
  };
  std::vector<Eigen::Vector3d> pts;
  view(-1.0, 1.0, &pts);
  const Eigen::Hyperplane<double, 3> table(Eigen::Vector3d::UnitZ(), 0.0);
  CylinderCircles circles;
  const auto first = fit_upright_cylinder(pts, &table, CylinderTop::robust, true, true, &circles);
  ASSERT_EQ(first.status, Status::ok);
  ASSERT_EQ(circles.top.status, Status::ok);
  view(0.5, 2.5, &pts);  // the second view
  const auto warm = fit_upright_cylinder(pts, &table, CylinderTop::robust, true, true, &circles);
  const auto cold = fit_upright_cylinder(pts, &table, CylinderTop::robust, true, true);
  ASSERT_EQ(warm.status, Status::ok);
  ASSERT_EQ(cold.status, Status::ok);
  EXPECT_NEAR(warm.radius, cold.radius, 3e-4);
  EXPECT_NEAR((warm.centre - cold.centre).norm(), 0.0, 3e-4);
  EXPECT_NEAR(warm.radius, r, 0.002);

  std::vector<Eigen::Vector2d> top;
  for (const auto& p : pts) top.push_back(p.head<2>());
  const CircleFit plain_boundary = fit_circle_boundary(top);
  const CircleFit from_last = fit_circle_boundary_from(top, circles.top);
  EXPECT_NEAR(from_last.radius, plain_boundary.radius, 3e-4);
  // A start 5 cm away is not used: the rounds begin at the plain fit, as without one.
  CircleFit far = circles.top;
  far.centre += Eigen::Vector2d(0.05, 0.0);
  const CircleFit from_far = fit_circle_boundary_from(top, far);
  EXPECT_EQ(from_far.radius, plain_boundary.radius);
  EXPECT_EQ(from_far.centre, plain_boundary.centre);
}
