#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/objects/object_parameters.hpp"
#include "activemap/slam/objects/optimise_object.hpp"
#include "activemap/slam/objects/observation_consistency.hpp"
#include "activemap/slam/objects/projected_iou.hpp"
#include "synthetic.hpp"

using namespace activemap::slam;
using namespace activemap::slam::objects;
using test::kDeg;

namespace {
double yaw_error_mod90(double a, double b) {
  double d = std::fmod(std::abs(a - b), M_PI / 2);
  return std::min(d, M_PI / 2 - d);
}

// Exact detections of `truth` from the four views around it.
std::vector<ObjectObservation> exact_observations(const OrientedBox& truth, const PinholeCamera& cam) {
  std::vector<ObjectObservation> obs;
  for (const auto& T : test::views_around(truth.centre, 0.35, 0.3)) {
    ObjectObservation o;
    o.T_world_camera = T;
    o.camera = cam;
    o.detection = *project_box_corners(truth, T, cam);
    obs.push_back(o);
  }
  return obs;
}
}  // namespace

TEST(ObjectParameters, RoundTrip) {
  OrientedBox b;
  b.centre = {0.1, 0.2, 0.3};
  b.R_world_object = rotation_from_rpy(0.02, -0.03, 0.7);
  b.half_extents = {0.05, 0.04, 0.03};
  const OrientedBox c = box_from_object_parameters(object_parameters_from_box(b));
  EXPECT_NEAR((c.centre - b.centre).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.R_world_object - b.R_world_object).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.half_extents - b.half_extents).norm(), 0.0, 1e-12);
}

TEST(OptimiseObject, FourViewsConvergeToTheTruth) {
  const PinholeCamera cam;
  const auto truth = test::upright_box({0.42, 0.05, 0.05}, 20 * kDeg, {0.06, 0.04, 0.05});
  const std::vector<ObjectObservation> obs = exact_observations(truth, cam);
  const auto pts = test::face_points(truth, 200, 0.001, 17);
  std::vector<double> line_yaws;
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n(0.0, 0.5 * kDeg);
  for (int i = 0; i < 8; ++i) line_yaws.push_back(20 * kDeg + (i % 2) * 90 * kDeg + n(rng));

  OrientedBox init = truth;
  init.centre += Eigen::Vector3d(0.012, -0.009, 0.006);
  init.R_world_object = rotation_from_rpy(1.5 * kDeg, -1 * kDeg, 25 * kDeg);
  init.half_extents += Eigen::Vector3d(0.012, -0.006, 0.008);

  const auto r = optimise_object(init, obs, pts, line_yaws, Eigen::Vector3d::UnitZ());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_LE(r.iterations, 20);
  EXPECT_LT(r.final_cost, r.initial_cost);
  EXPECT_LT((r.box.centre - truth.centre).norm(), 0.005) << r.message;
  const Eigen::Vector3d rpy = rpy_from_rotation(r.box.R_world_object);
  EXPECT_LT(yaw_error_mod90(rpy.z(), 20 * kDeg), 2 * kDeg);
  EXPECT_LT(std::abs(rpy.x()), 1 * kDeg);
  EXPECT_LT(std::abs(rpy.y()), 1 * kDeg);
  EXPECT_LT((r.box.half_extents - truth.half_extents).cwiseAbs().maxCoeff(), 0.005)
      << r.box.half_extents.transpose();
}

TEST(OptimiseObject, RandomStartsConverge) {
  // Random starts up to 1.5 cm, 6 deg of yaw, 1.5 deg of roll/pitch, 1.2 cm of size off;
  // noisy detection boxes (+-2 px per side).
  const PinholeCamera cam;
  const auto truth = test::upright_box({0.42, 0.05, 0.05}, 20 * kDeg, {0.06, 0.04, 0.05});
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<ObjectObservation> obs = exact_observations(truth, cam);
    for (auto& o : obs)
      o.detection = {o.detection.x1 + 2 * u(rng), o.detection.y1 + 2 * u(rng),
                     o.detection.x2 + 2 * u(rng), o.detection.y2 + 2 * u(rng)};
    const auto pts = test::face_points(truth, 200, 0.001, seed);
    std::vector<double> yaws;
    for (int i = 0; i < 8; ++i)
      yaws.push_back(20 * kDeg + (i % 2) * 90 * kDeg + 0.5 * kDeg * u(rng));
    OrientedBox init = truth;
    init.centre += 0.015 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    init.R_world_object =
        rotation_from_rpy(1.5 * kDeg * u(rng), 1.5 * kDeg * u(rng), (20 + 6 * u(rng)) * kDeg);
    init.half_extents += 0.012 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const auto r = optimise_object(init, obs, pts, yaws, Eigen::Vector3d::UnitZ());
    ASSERT_EQ(r.status, Status::ok) << r.message;
    EXPECT_LT((r.box.centre - truth.centre).norm(), 0.005) << seed;
    EXPECT_LT(yaw_error_mod90(rpy_from_rotation(r.box.R_world_object).z(), 20 * kDeg), 2 * kDeg)
        << seed;
    EXPECT_LT((r.box.half_extents - truth.half_extents).cwiseAbs().maxCoeff(), 0.005) << seed;
  }
}

TEST(OptimiseObject, BadInput) {
  OrientedBox b;
  b.half_extents = {0.05, 0.05, 0.05};
  EXPECT_EQ(optimise_object(b, {}, {}, {}, std::nullopt).status, Status::too_few_points);
  OrientedBox nan_box = b;
  nan_box.centre.x() = std::nan("");
  EXPECT_EQ(optimise_object(nan_box, {}, {{0, 0, 0}}, {}, std::nullopt).status,
            Status::non_finite_input);
  OrientedBox flat = b;
  flat.half_extents.z() = 0.0;
  EXPECT_EQ(optimise_object(flat, {}, {{0, 0, 0}}, {}, std::nullopt).status, Status::degenerate);
}

// An occluder cuts the right side of every detection box by 30 %: the box ends where the
// occluder begins. Taken at face value, the tightness and centre terms pull the object
// towards its visible part; with those sides marked occluded they leave it to the points
// and the other sides.
TEST(OptimiseObject, OccludedSidesDoNotPullTheBoxIn) {
  const PinholeCamera cam;
  const auto truth = test::upright_box({0.42, 0.05, 0.05}, 0.0, {0.06, 0.04, 0.05});
  // Few points, on the top face only (a flat object seen from above at a distance).
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : test::face_points(truth, 40, 0.001, 17))
    if (p.z() > truth.centre.z() + truth.half_extents.z() - 0.003) pts.push_back(p);
  auto run = [&](bool mark) {
    std::vector<ObjectObservation> obs = exact_observations(truth, cam);
    for (auto& o : obs) {
      o.detection.x2 -= 0.3 * o.detection.width();
      if (mark) o.occluded = {false, false, true, false};
    }
    return optimise_object(truth, obs, pts, {}, Eigen::Vector3d::UnitZ());
  };
  const auto cut = run(false), marked = run(true);
  ASSERT_EQ(cut.status, Status::ok) << cut.message;
  ASSERT_EQ(marked.status, Status::ok) << marked.message;
  const double v_true = truth.half_extents.prod();
  // Taken at face value the cut boxes move the object towards its visible part (6 mm) and
  // distort its size (+21 % of volume here).
  EXPECT_GT(std::abs(cut.box.half_extents.prod() / v_true - 1.0), 0.1);
  EXPECT_GT((cut.box.centre - truth.centre).norm(), 0.003);
  EXPECT_NEAR(marked.box.half_extents.prod() / v_true, 1.0, 0.05);
  EXPECT_LT((marked.box.centre - truth.centre).norm(), 0.002);
}

// The solid whose projection is the detection scores 1 in that view; one moved sideways by
// half its width scores the IoU of the shifted boxes; a view behind the camera scores 0.
TEST(ObservationConsistency, MeanProjectedBoxIouOverTheViews) {
  OrientedBox b;
  b.centre = {0.0, 0.0, 1.0};
  b.half_extents = {0.1, 0.1, 0.1};
  ObjectObservation o;  // camera at the origin looking along +z
  o.detection = *project_box_corners(b, o.T_world_camera, o.camera);
  EXPECT_NEAR(observation_consistency(b, {o}), 1.0, 1e-12);
  OrientedBox shifted = b;
  const double w = o.detection.x2 - o.detection.x1;
  shifted.centre.x() += 0.1;  // half a width at the front face: the projected box moves by ...
  const ImageBox ps = *project_box_corners(shifted, o.T_world_camera, o.camera);
  const double expected = box_iou(ps, o.detection);
  EXPECT_LT(expected, 0.8);
  EXPECT_GT(w, 0.0);
  EXPECT_NEAR(observation_consistency(shifted, {o}), expected, 1e-12);
  ObjectObservation behind = o;
  behind.T_world_camera.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(observation_consistency(b, {o, behind}), 0.5, 1e-12);
  EXPECT_EQ(observation_consistency(b, {}), 0.0);
}

// Eight corners and the centre of a unit box: all inside it; a box half as wide in x keeps
// the centre and none of the corners (they lie 0.25 m out), and with a 0.3 m margin all.
TEST(ObservationConsistency, FractionOfThePointsInsideABox) {
  OrientedBox b;
  b.centre = {1.0, 2.0, 0.5};
  b.half_extents = {0.5, 0.5, 0.5};
  std::vector<Eigen::Vector3d> pts{b.centre};
  for (int i = 0; i < 8; ++i)
    pts.push_back(b.centre + Eigen::Vector3d(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5));
  EXPECT_DOUBLE_EQ(fraction_inside(b, pts, 0.0), 1.0);
  OrientedBox thin = b;
  thin.half_extents.x() = 0.25;
  EXPECT_DOUBLE_EQ(fraction_inside(thin, pts, 0.005), 1.0 / 9.0);
  EXPECT_DOUBLE_EQ(fraction_inside(thin, pts, 0.3), 1.0);
  EXPECT_EQ(fraction_inside(b, {}, 0.0), 0.0);
}
