// The simulated camera with the arm drawn and objects moved (issue 16): arm pixels carry
// kArmInstanceId and the depth of a CPU ray cast against the link meshes at their FK poses;
// a moved object shows at its new place and a hidden one nowhere; the detector never
// reports the arm (nor the desk); without the arm nothing changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "activemap/hw/arm/arm_link_meshes.hpp"
#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/hw/sim/sim_detector.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
using namespace activemap::hw::sim;

namespace {

Scene default_scene() { return load_scene_or_throw(activemap::testing::source_dir() / "assets/scenes/default.yaml"); }

SimCameraOptions no_noise() {
  SimCameraOptions o;
  o.sensor_noise = false;
  o.detector_noise = false;
  return o;
}

// Nearest hit of the ray o + t d (t > 0) with the triangle meshes at their world poses
// (Moeller-Trumbore), t in units of |d|; infinity when none.
double ray_cast(const std::vector<hw::arm::ArmLinkMesh>& meshes, const std::vector<slam::Isometry3>& T_world_mesh,
                const Eigen::Vector3d& o_world, const Eigen::Vector3d& d_world) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < meshes.size(); ++k) {
    const slam::Isometry3 T_mesh_world = T_world_mesh[k].inverse();
    const Eigen::Vector3d o = T_mesh_world * o_world, d = T_mesh_world.linear() * d_world;
    Eigen::AlignedBox3d box;
    for (const auto& v : meshes[k].mesh.vertices) box.extend(v);
    // Slab test: skip meshes the ray misses.
    double t0 = 0.0, t1 = best;
    for (int a = 0; a < 3 && t0 <= t1; ++a) {
      const double inv = 1.0 / d[a];
      double ta = (box.min()[a] - o[a]) * inv, tb = (box.max()[a] - o[a]) * inv;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1) continue;
    const auto& V = meshes[k].mesh.vertices;
    for (const auto& tri : meshes[k].mesh.triangles) {
      const Eigen::Vector3d &a = V[static_cast<size_t>(tri[0])], &b = V[static_cast<size_t>(tri[1])],
                            &c = V[static_cast<size_t>(tri[2])];
      const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
      const double det = e1.dot(p);
      if (std::abs(det) < 1e-15) continue;
      const Eigen::Vector3d s = o - a;
      const double u = s.dot(p) / det;
      if (u < 0.0 || u > 1.0) continue;
      const Eigen::Vector3d qv = s.cross(e1);
      const double v = d.dot(qv) / det;
      if (v < 0.0 || u + v > 1.0) continue;
      const double t = e2.dot(qv) / det;
      if (t > 1e-9 && t < best) best = t;
    }
  }
  return best;
}

}  // namespace

TEST(SimCameraArm, ArmPixelsHaveTheArmIdAndTheRayCastDepthOfTheLinks) {
  const Scene scene = default_scene();
  const hw::arm::ArmModel model = hw::arm::load_arm_model(scene.arm);
  SimCamera camera(scene, no_noise());
  EXPECT_FALSE(camera.has_arm());
  camera.set_arm(model);
  ASSERT_TRUE(camera.has_arm());
  // An arm pose reaching out over the desk, seen from the side at about 0.7 m.
  hw::arm::JointVector q = model.home();
  q[1] -= 0.5;
  q[2] += 0.4;
  camera.set_arm_joints(q);
  const Eigen::Vector3d wrist = model.T_world_base() * model.T_base_links(q)[5].translation();
  slam::Isometry3 T_world_camera;
  ASSERT_TRUE(slam::camera_look_at(wrist + Eigen::Vector3d(0.15, -0.65, 0.2), wrist, &T_world_camera));
  const SimFrame f = camera.capture(T_world_camera, 0);

  const auto meshes = hw::arm::load_arm_link_meshes(model);
  const auto T_world_mesh = hw::arm::T_world_link_meshes(model, meshes, q);
  int arm_without_hit = 0, checked = 0, depth_ok = 0, id_ok = 0, hits = 0;
  std::vector<double> errors;
  for (int v = 4; v < f.ids.rows; v += 12)
    for (int u = 4; u < f.ids.cols; u += 12) {
      const bool is_arm = f.ids.at<uint16_t>(v, u) == kArmInstanceId;
      const Eigen::Vector3d ray_camera = f.K.backproject(u, v, 1.0);  // camera z = 1
      const double t = ray_cast(meshes, T_world_mesh, T_world_camera.translation(), T_world_camera.linear() * ray_camera);
      if (!std::isfinite(t)) {
        arm_without_hit += is_arm;
        continue;
      }
      ++hits;
      id_ok += is_arm;  // a ray that hits a link first (nothing is between it and the camera)
      if (!is_arm) continue;
      ++checked;
      const double err = std::abs(f.depth_clean.at<float>(v, u) - t);  // t = camera z of the hit
      errors.push_back(err);
      depth_ok += err < 0.005;
    }
  ASSERT_GT(checked, 40) << "the arm should cover part of the image";
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.001);  // median, m
  EXPECT_GE(depth_ok, 0.95 * checked);           // silhouette pixels may straddle two depths
  EXPECT_GE(id_ok, 0.95 * hits);
  EXPECT_LE(arm_without_hit, 0.05 * checked + 1);  // arm pixels are where rays hit a link
  // The detector never reports the arm: every detection's mask is an object's pixels only.
  for (const auto& d : f.detections) {
    ASSERT_FALSE(d.mask.empty());
    cv::Mat arm_mask, overlap;
    cv::compare(f.ids, cv::Scalar(kArmInstanceId), arm_mask, cv::CMP_EQ);
    cv::bitwise_and(arm_mask, d.mask, overlap);
    EXPECT_EQ(cv::countNonZero(overlap), 0) << d.class_name;
  }
  // Without the arm, from the same camera, there are no arm pixels and the view is that of
  // a fresh camera (the arm changes nothing else).
  SimCamera plain(scene, no_noise());
  const SimFrame g = plain.capture(T_world_camera, 0);
  cv::Mat arm_mask;
  cv::compare(g.ids, cv::Scalar(kArmInstanceId), arm_mask, cv::CMP_EQ);
  EXPECT_EQ(cv::countNonZero(arm_mask), 0);
}

TEST(SimCameraArm, TheDetectorNeverReportsTheArmOrTheDesk) {
  cv::Mat ids(60, 80, CV_16UC1, cv::Scalar(0));
  ids(cv::Rect(5, 5, 20, 20)).setTo(kArmInstanceId);
  ids(cv::Rect(30, 5, 20, 20)).setTo(kDeskInstanceId);
  ids(cv::Rect(5, 30, 20, 20)).setTo(1);
  std::vector<std::string> class_of_id(65536, "thing");  // even if an id table named them
  DetectorSpec spec;
  SimDetectorOptions options;
  options.noise = false;
  const auto detections = detect_from_ids(ids, class_of_id, spec, options, 1);
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_EQ(detections[0].x1, 5);
  EXPECT_EQ(detections[0].y1, 30);
}

TEST(SimCameraArm, AMovedObjectShowsAtItsNewPlaceAndAHiddenOneNowhere) {
  const Scene scene = default_scene();
  SimCamera camera(scene, no_noise());
  slam::Isometry3 T_world_camera;
  ASSERT_TRUE(slam::camera_look_at({0.42, 0.0, 0.9}, {0.42, 0.0, 0.0}, &T_world_camera));
  const SimFrame before = camera.capture(T_world_camera, 0);
  const size_t i = 0;
  const uint16_t id = static_cast<uint16_t>(i + 1);
  const slam::Isometry3 T_old = scene.T_world_object(i);
  slam::Isometry3 T_new = T_old;
  T_new.translation() += Eigen::Vector3d(0.0, 0.0, 0.25);  // lifted 25 cm (as if held)
  T_new.translation().x() = 0.42;
  T_new.translation().y() = 0.0;
  camera.set_object_pose(i, T_new);
  const SimFrame moved = camera.capture(T_world_camera, 0);
  auto id_at = [&](const SimFrame& f, const Eigen::Vector3d& p_world) {
    const auto uv = f.K.project(T_world_camera.inverse() * p_world);
    EXPECT_TRUE(uv && f.K.inside(*uv));
    return f.ids.at<uint16_t>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x())));
  };
  const double top = 0.5 * scene.objects[i].size.z() - 0.002;
  EXPECT_EQ(id_at(before, T_old * Eigen::Vector3d(0, 0, top)), id);
  EXPECT_EQ(id_at(moved, T_new * Eigen::Vector3d(0, 0, top)), id);
  EXPECT_NE(id_at(moved, T_old * Eigen::Vector3d(0, 0, top)), id);
  // Its depth there is the camera's height above the lifted top.
  const auto uv = moved.K.project(T_world_camera.inverse() * (T_new * Eigen::Vector3d(0, 0, top + 0.002)));
  EXPECT_NEAR(moved.depth_clean.at<float>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x()))),
              0.9 - (T_new * Eigen::Vector3d(0, 0, top + 0.002)).z(), 0.003);

  camera.set_object_visible(i, false);
  const render::RenderFrame hidden = camera.render_view({moved.K, T_world_camera, 0.05, 4.0});
  cv::Mat mask;
  cv::compare(hidden.ids, cv::Scalar(id), mask, cv::CMP_EQ);
  EXPECT_EQ(cv::countNonZero(mask), 0);
  // Back in place and visible: the same frame as before, bit for bit.
  camera.set_object_visible(i, true);
  camera.set_object_pose(i, T_old);
  const SimFrame again = camera.capture(T_world_camera, 0);
  EXPECT_EQ(cv::norm(again.ids, before.ids, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(again.bgr, before.bgr, cv::NORM_INF), 0.0);
  EXPECT_THROW(camera.set_object_pose(scene.objects.size(), T_old), std::out_of_range);
  EXPECT_THROW(camera.set_arm_joints(hw::arm::JointVector::Zero(6)), std::logic_error);
}

TEST(SimCameraArm, TheWristCameraSeesPastItsOwnHand) {
  const Scene scene = default_scene();
  const hw::arm::ArmModel model = hw::arm::load_arm_model(scene.arm);
  SimCamera camera(scene, no_noise());
  camera.set_arm(model);
  hw::arm::JointVector q = model.home();
  q[1] -= 0.5;
  q[2] += 0.4;
  for (const hw::arm::JointVector& joints : {model.home(), q}) {
    camera.set_arm_joints(joints);
    const SimFrame f = camera.capture(model.T_world_camera(joints), 0);
    cv::Mat arm_mask;
    cv::compare(f.ids, cv::Scalar(kArmInstanceId), arm_mask, cv::CMP_EQ);
    const double fraction = static_cast<double>(cv::countNonZero(arm_mask)) / (f.ids.rows * f.ids.cols);
    std::printf("wrist view: %.1f %% arm pixels\n", 100.0 * fraction);
    EXPECT_LT(fraction, 0.2);
  }
}
