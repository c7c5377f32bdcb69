// Occlusion by the arm (issue 16): a virtual cube behind the MICO's forearm, seen frontally
// by an observer camera. The cube's front face projects to a square whose area is known
// analytically (side fx s / Z); the forearm, drawn by the simulated camera at the same
// joints, covers some of those pixels. The AR compositor, with the arm's link meshes at
// forward kinematics as occluders, must show exactly the square minus the arm's pixels
// (within 2 %); without the occluders, the whole square.
#include <gtest/gtest.h>

#include "activemap/hw/arm/arm_link_meshes.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/render/ar_compositor.hpp"
#include "activemap/render/mesh_data.hpp"
#include "grasp_test_util.hpp"

namespace activemap {
namespace {

using hw::grasp::test::mico;

TEST(ArmOcclusion, TheVisibleCubeIsItsAnalyticSquareMinusTheArmsPixels) {
  hw::sim::Scene scene = hw::sim::load_scene_or_throw("assets/scenes/default.yaml");
  scene.objects.clear();
  hw::sim::SimCamera camera(scene);
  camera.set_arm(mico());
  const hw::arm::JointVector q = mico().home();
  camera.set_arm_joints(q);
  const auto meshes = hw::arm::load_arm_link_meshes(mico());
  const auto poses = hw::arm::T_world_link_meshes(mico(), meshes, q);
  // The camera looks horizontally at the forearm's mesh origin from 0.6 m (along world -y).
  int forearm = -1;
  for (size_t i = 0; i < meshes.size(); ++i)
    if (meshes[i].link.find("link_3") != std::string::npos) forearm = static_cast<int>(i);
  ASSERT_GE(forearm, 0);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : meshes[static_cast<size_t>(forearm)].mesh.vertices) c += v;
  c = poses[static_cast<size_t>(forearm)] * (c / static_cast<double>(meshes[static_cast<size_t>(forearm)].mesh.vertices.size()));
  render::RenderCamera rc;
  rc.K = scene.camera.intrinsics;
  const Eigen::Vector3d eye = c + Eigen::Vector3d(0.0, -0.6, 0.0);
  slam::camera_look_at(eye, c, &rc.T_world_camera);
  rc.near_m = 0.05;
  rc.far_m = 5.0;
  // The cube: side 0.2 m, axes along the camera's, its front face where it is 120 px wide
  // (a whole number of pixels, so that the drawn square is the analytic one).
  const double side = 0.2, Z = scene.camera.intrinsics.fx * side / 120.0;
  Eigen::Isometry3d T_world_cube = rc.T_world_camera;
  T_world_cube.translation() = rc.T_world_camera * Eigen::Vector3d(0, 0, Z + 0.5 * side);
  render::GltfModel cube;
  render::GltfPrimitive prim;
  prim.mesh = render::make_cuboid(Eigen::Vector3d::Constant(0.5 * side), 0.0);
  prim.base_colour = {0.2f, 0.8f, 0.3f, 1.0f};
  cube.primitives.push_back(prim);
  cube.bounds = Eigen::AlignedBox3f(Eigen::Vector3f::Constant(-0.5f * side), Eigen::Vector3f::Constant(0.5f * side));

  const render::RenderFrame view = camera.render_view(rc);
  render::ArCompositor compositor;
  const int model = compositor.add_model(cube);
  const std::vector<render::ArInstance> instances = {{model, T_world_cube.matrix().cast<float>()}};
  // The analytic square, in pixels, around the principal point.
  const double half_px_x = rc.K.fx * 0.5 * side / Z, half_px_y = rc.K.fy * 0.5 * side / Z;
  const double square_px = 4.0 * half_px_x * half_px_y;
  int arm_in_square = 0;
  for (int v = 0; v < view.ids.rows; ++v)
    for (int u = 0; u < view.ids.cols; ++u) {
      const bool inside = std::abs(u - rc.K.cx) < half_px_x && std::abs(v - rc.K.cy) < half_px_y;
      if (inside && view.ids.at<uint16_t>(v, u) == hw::sim::kArmInstanceId) ++arm_in_square;
    }
  ASSERT_GT(arm_in_square, 0.05 * square_px) << "the forearm covers part of the cube";
  ASSERT_LT(arm_in_square, 0.8 * square_px) << "... not all of it";

  const int bare = cv::countNonZero(compositor.compose(rc, view.bgr, instances).virtual_mask);
  EXPECT_NEAR(bare, square_px, 0.02 * square_px) << "without occluders: the whole square";

  std::vector<render::ArOccluder> occluders;
  for (size_t i = 0; i < meshes.size(); ++i)
    occluders.push_back({compositor.add_occluder_mesh(hw::arm::arm_render_mesh(meshes[i].mesh)),
                         poses[i].matrix().cast<float>()});
  compositor.set_occluders(occluders);
  const cv::Mat mask = compositor.compose(rc, view.bgr, instances).virtual_mask;
  const int visible = cv::countNonZero(mask);
  const double expected = square_px - arm_in_square;
  int leak = 0, extra = 0;
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      const bool arm = view.ids.at<uint16_t>(v, u) == hw::sim::kArmInstanceId;
      const bool inside = std::abs(u - rc.K.cx) < half_px_x && std::abs(v - rc.K.cy) < half_px_y;
      if (arm && mask.at<uint8_t>(v, u)) ++leak;
      if (inside && !arm && !mask.at<uint8_t>(v, u)) ++extra;
    }
  EXPECT_NEAR(visible, expected, 0.02 * expected) << "square " << square_px << " px (drawn " << bare << "), arm "
                                                  << arm_in_square << " px; virtual over the arm " << leak
                                                  << " px, hidden though no arm " << extra << " px";
}

}  // namespace
}  // namespace activemap
