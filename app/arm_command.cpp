// activemap arm: the arm's kinematics report (links, joint limits, reach over the desk),
// or the joint solution of one camera view.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/desk_reach.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "commands.hpp"
#include "scene_input.hpp"
#include "number_list.hpp"

namespace activemap::app {
namespace {

namespace arm = hw::arm;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string joints_deg(const arm::JointVector& q) {
  std::string s;
  char buf[32];
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.2f", i ? " " : "", q[i] / kDeg);
    s += buf;
  }
  return s;
}

std::string pose_str(const slam::Isometry3& T) {
  const Eigen::Vector3d rpy = slam::rpy_from_rotation(T.linear());
  char buf[160];
  std::snprintf(buf, sizeof buf, "xyz %.4f %.4f %.4f m, rpy %.2f %.2f %.2f deg", T.translation().x(),
                T.translation().y(), T.translation().z(), rpy.x() / kDeg, rpy.y() / kDeg, rpy.z() / kDeg);
  return buf;
}

void print_report(const hw::sim::Scene& scene, const arm::ArmModel& model, const arm::ArmCollision& collision,
                  arm::InverseKinematics& ik) {
  const auto& d = model.description();
  std::printf("arm: %s (%s)\n", d.robot_name.c_str(), d.urdf.string().c_str());
  std::printf("chain: %s -> %s, %zu joints\n", d.base_link.c_str(), d.tip_link.c_str(), model.dof());
  std::printf("\njoints (deg, deg/s):\n");
  for (const auto& j : model.joints()) {
    if (j.continuous())
      std::printf("  %-22s continuous (wrapped to -180..180)   v_max %.1f\n", j.name.c_str(), j.velocity_limit / kDeg);
    else
      std::printf("  %-22s revolute   %7.2f .. %7.2f      v_max %.1f\n", j.name.c_str(), j.lower / kDeg,
                  j.upper / kDeg, j.velocity_limit / kDeg);
  }
  std::printf("\nlinks (pose at home in the world; collision geometry):\n");
  const auto T_links = model.T_base_links(model.home());
  for (size_t i = 0; i < model.links().size(); ++i) {
    const auto& l = model.links()[i];
    std::string geometry = l.collisions.empty() ? "-" : "";
    for (const auto& c : l.collisions)
      geometry += (geometry.empty() ? "" : ", ") +
                  (c.kind == arm::CollisionGeometry::Kind::kMesh ? c.mesh.filename().string() : std::string("primitive"));
    const Eigen::Vector3d p = (model.T_world_base() * T_links[i]).translation();
    std::printf("  %-28s %s  at %.3f %.3f %.3f  %s\n", l.name.c_str(), l.in_chain ? "chain   " : "attached",
                p.x(), p.y(), p.z(), geometry.c_str());
  }
  std::printf("  collision: %zu bodies, %zu triangles, %zu self-collision pairs, desk margin %.0f mm, object margin %.0f mm\n",
              collision.body_names().size(), collision.triangle_count(), collision.self_pairs().size(),
              collision.options().desk_margin_m * 1e3, collision.options().obstacle_margin_m * 1e3);
  std::printf("\nbase in world: %s\n", pose_str(model.T_world_base()).c_str());
  std::printf("camera mount T_ee_camera%s: %s\n", scene.arm.has_camera_mount ? "" : " (default)",
              pose_str(model.T_ee_camera()).c_str());
  const arm::CollisionReport home_collision = collision.check(model.home());
  std::printf("home joints (deg): %s  [%s]\n", joints_deg(model.home()).c_str(), home_collision.str().c_str());
  std::printf("camera at home: %s\n", pose_str(model.T_world_camera(model.home())).c_str());

  const arm::DeskReachOptions ro;
  const arm::DeskReachReport reach = arm::desk_reach(ik, collision, scene.desk, model.home(), ro);
  std::printf("\ndesk reach: camera %.0f cm above the desk looking down, %.0f cm grid (x rows away from the arm, "
              "y columns; # reachable, . not)\n",
              ro.camera_height_m * 100, ro.grid_m * 100);
  for (int ix = reach.nx - 1; ix >= 0; --ix) {
    std::printf("  x %5.2f  ", reach.cells[static_cast<size_t>(ix)].xy.x());
    for (int iy = reach.ny - 1; iy >= 0; --iy)
      std::printf("%c", reach.cells[static_cast<size_t>(iy * reach.nx + ix)].reachable ? '#' : '.');
    std::printf("\n");
  }
  std::printf("  (columns from y = %+.2f on the left to y = %+.2f on the right)\n", reach.cells.back().xy.y(),
              reach.cells.front().xy.y());
  std::printf("reachable fraction of the desk: %.1f %% (%d of %zu cells)\n", 100.0 * reach.fraction(),
              reach.reachable, reach.cells.size());

  const auto init = slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height);
  std::printf("\ninit views (SPEC section 5):\n");
  for (size_t i = 0; i < init.size(); ++i) {
    const arm::IkResult r = ik.reach_camera_pose(init[i], model.home());
    const arm::CollisionReport c = r.ok ? collision.check(r.q) : arm::CollisionReport{};
    std::printf("  %zu: camera at %.3f %.3f %.3f: %s\n", i, init[i].translation().x(), init[i].translation().y(),
                init[i].translation().z(),
                !r.ok ? ("unreachable: " + r.why).c_str()
                      : c.collides ? ("collides: " + c.str()).c_str() : ("reachable, joints (deg) " + joints_deg(r.q)).c_str());
  }
}

int solve_view(const arm::ArmModel& model, const arm::ArmCollision& collision, arm::InverseKinematics& ik,
               const std::string& text) {
  std::string error;
  const auto v = parse_number_list(text, 6, &error);
  if (!v) {
    std::fprintf(stderr, "activemap arm: --view: %s\n", error.c_str());
    return kExitBadInput;
  }
  const Eigen::Vector3d eye((*v)[0], (*v)[1], (*v)[2]), target((*v)[3], (*v)[4], (*v)[5]);
  slam::Isometry3 T_world_camera;
  if (!slam::camera_look_at(eye, target, &T_world_camera)) {
    std::fprintf(stderr, "activemap arm: --view: eye and target are the same point\n");
    return kExitBadInput;
  }
  std::printf("view: camera %s\n", pose_str(T_world_camera).c_str());
  const arm::IkResult r = ik.reach_camera_pose(T_world_camera, model.home());
  if (!r.ok) {
    std::fprintf(stderr, "activemap arm: --view: no joint solution: %s\n", r.why.c_str());
    return kExitBadInput;
  }
  const arm::CollisionReport c = collision.check(r.q);
  if (c.collides) {
    std::fprintf(stderr, "activemap arm: --view: no collision-free joint solution: the IK answer (deg) %s collides: %s\n",
                 joints_deg(r.q).c_str(),
                c.str().c_str());
    return kExitBadInput;
  }
  std::printf("joints (rad): ");
  for (Eigen::Index i = 0; i < r.q.size(); ++i) std::printf("%s%.6f", i ? " " : "", r.q[i]);
  std::printf("\njoints (deg): %s\n", joints_deg(r.q).c_str());
  std::printf("residual: %.3f mm, %.4f deg (%d IK attempts)\n", r.position_error_m * 1e3,
              r.orientation_error_rad / kDeg, r.attempts);
  const arm::PathResult path = arm::plan_joint_path(model, &collision, model.home(), r.q);
  if (path.ok)
    std::printf("joint path from home: free, %.2f s, end effector travels %.3f m\n", path.path.duration_s(),
                path.path.ee_travel_m);
  else
    std::printf("joint path from home: blocked (%s)\n", path.why.c_str());
  return kExitOk;
}

}  // namespace

int run_arm(const ArmOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::optional<hw::sim::Scene> loaded = load_scene_for_command(o.scene);
  if (!loaded) return kExitBadInput;
  const hw::sim::Scene& scene = *loaded;
  try {
    const arm::ArmModel model = arm::load_arm_model(scene.arm);
    arm::ArmCollision collision(model);
    collision.set_scene(arm::collision_scene(scene));
    arm::InverseKinematics ik(model);
    spdlog::info("arm: {} ({} joints, {} collision triangles) loaded in {:.2f} s", model.description().robot_name,
                 model.dof(), collision.triangle_count(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    int status = kExitOk;
    if (o.report) print_report(scene, model, collision, ik);
    if (!o.view.empty()) status = solve_view(model, collision, ik, o.view);
    spdlog::info("arm: done in {:.2f} s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return status;
  } catch (const arm::ArmError& e) {
    std::fprintf(stderr, "activemap arm: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace activemap::app
