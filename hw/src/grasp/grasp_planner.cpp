#include "activemap/hw/grasp/grasp_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "activemap/hw/arm/joint_path.hpp"
#include "object_footprint.hpp"

namespace activemap::hw::grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt_cm(double m) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100.0 * m << " cm";
  return s.str();
}

// Ee orientation with the approach axis `z` and the closing axis `x` (both unit, orthogonal).
Eigen::Matrix3d ee_rotation(const Eigen::Vector3d& x, const Eigen::Vector3d& z) {
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(2) = z;
  R.col(1) = z.cross(x);
  return R;
}

}  // namespace

const char* grasp_kind_name(GraspKind k) { return k == GraspKind::kTopPinch ? "top pinch" : "side"; }

double desk_height_below(const slam::TablePlane& table, double x, double y) {
  const Eigen::Vector3d& n = table.normal;
  if (std::abs(n.z()) < 1e-6) return 0.0;
  return -(table.d + n.x() * x + n.y() * y) / n.z();
}

arm::CollisionScene map_collision_scene(const slam::ObjectMap& map, double desk_z, int skip) {
  arm::CollisionScene scene;
  scene.has_desk = true;
  scene.desk_height = desk_z;
  for (size_t i = 0; i < map.objects.size(); ++i) {
    if (static_cast<int>(i) == skip) continue;
    const slam::MapObject& o = map.objects[i];
    if (!slam::valid_object(o)) continue;
    arm::Obstacle ob;
    ob.shape = o.shape == slam::ObjectShape::cylinder ? arm::Obstacle::Shape::kCylinder : arm::Obstacle::Shape::kBox;
    ob.T_world_obstacle = o.T_world_object();
    ob.size = 2.0 * o.half_extents;
    ob.name = o.class_name + " " + std::to_string(o.id);
    scene.obstacles.push_back(std::move(ob));
  }
  return scene;
}

GraspPlanner::GraspPlanner(const arm::ArmModel& model, const GripperGeometry& gripper, GraspPlannerOptions options,
                           arm::ArmCollisionOptions collision_options)
    : model_(model),
      gripper_(gripper),
      options_(std::move(options)),
      ik_(model, [&] {
        arm::IkOptions o;
        o.random_restarts = options_.ik_restarts;
        return o;
      }()),
      without_target_(model, collision_options),
      with_target_(model, collision_options) {}

GraspPlanner::~GraspPlanner() = default;

std::vector<GraspCandidate> GraspPlanner::candidate_poses(const slam::MapObject& o, double desk_z) const {
  std::vector<GraspCandidate> out;
  const UprightSolid solid = upright_solid(o);
  const double top_z = solid.top_z;
  const Eigen::Vector3d down(0, 0, -1);
  const double pad_y = gripper_.pad_centre_y_m;
  // Top pinch: the fingertip plane grip_depth below the top (not below the desk margin);
  // the pads centred on the object (the pads sit at ee y = pad_y).
  auto top_pinch = [&](const Eigen::Vector2d& closing, double width) {
    GraspCandidate c;
    c.kind = GraspKind::kTopPinch;
    const Eigen::Vector3d x(closing.x(), closing.y(), 0.0);
    const Eigen::Matrix3d R = ee_rotation(x.normalized(), down);
    const double tip_z = std::max(top_z - options_.grip_depth_m, desk_z + options_.min_tip_above_desk_m);
    const Eigen::Vector3d tip_centre(o.centre.x(), o.centre.y(), tip_z);
    // ee origin: pads' far end (ee z = pad_front_z) at tip_z, pads' y centre on the object.
    const Eigen::Vector3d p = tip_centre - R * Eigen::Vector3d(0.0, pad_y, gripper_.pad_front_z_m);
    c.T_world_ee_grasp.linear() = R;
    c.T_world_ee_grasp.translation() = p;
    c.T_world_ee_pregrasp = c.T_world_ee_grasp;
    c.T_world_ee_pregrasp.translation() = p - options_.pregrasp_m * R.col(2);
    c.T_world_ee_lift = c.T_world_ee_grasp;
    c.T_world_ee_lift.translation() = p + Eigen::Vector3d(0, 0, options_.lift_m);
    c.width_m = width;
    c.margin_m = 0.5 * (gripper_.max_opening_m - width);
    out.push_back(std::move(c));
  };
  if (o.shape == slam::ObjectShape::cylinder) {
    const double d = 2.0 * o.radius();
    const int n = std::max(1, options_.top_cylinder_directions);
    for (int k = 0; k < n; ++k) {
      const double a = kPi * k / n;
      top_pinch(Eigen::Vector2d(std::cos(a), std::sin(a)), d);
    }
    // Side grasps: approach horizontally towards the axis, from the arm's side.
    const Eigen::Vector3d base = model_.T_world_base().translation();
    Eigen::Vector2d towards(o.centre.x() - base.x(), o.centre.y() - base.y());
    if (towards.norm() < 1e-6) towards = Eigen::Vector2d(1, 0);
    const double az0 = std::atan2(towards.y(), towards.x());
    const double bottom_z = top_z - 2.0 * solid.half_height;
    const double grasp_z = bottom_z + options_.side_height_fraction * 2.0 * solid.half_height;
    for (double az_deg : options_.side_azimuths_deg) {
      const double az = az0 + az_deg * kPi / 180.0;
      const Eigen::Vector3d dir(std::cos(az), std::sin(az), 0.0);
      const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(dir).normalized();
      const Eigen::Matrix3d R = ee_rotation(x, dir);
      // The axis at the pads' middle, but the palm face (ee z = palm_max.z) 5 mm clear of
      // the cylinder's near side.
      const double axis_ee_z = std::max(gripper_.pad_front_z_m - 0.5 * gripper_.pad_length_m,
                                        gripper_.palm_max.z() + o.radius() + 0.005);
      const Eigen::Vector3d axis_point(o.centre.x(), o.centre.y(), grasp_z);
      const Eigen::Vector3d p = axis_point - R * Eigen::Vector3d(0.0, pad_y, axis_ee_z);
      GraspCandidate c;
      c.kind = GraspKind::kSide;
      c.T_world_ee_grasp.linear() = R;
      c.T_world_ee_grasp.translation() = p;
      c.T_world_ee_pregrasp = c.T_world_ee_grasp;
      c.T_world_ee_pregrasp.translation() = p - options_.pregrasp_m * dir;
      c.T_world_ee_lift = c.T_world_ee_grasp;
      c.T_world_ee_lift.translation() = p + Eigen::Vector3d(0, 0, options_.lift_m);
      c.width_m = d;
      c.margin_m = 0.5 * (gripper_.max_opening_m - d);
      out.push_back(std::move(c));
    }
  } else {
    // Cuboid: across the narrower horizontal side, both ways round the approach axis.
    const bool first_narrower = solid.horizontal_half[0] <= solid.horizontal_half[1];
    const Eigen::Vector2d closing = first_narrower ? solid.horizontal_axis[0] : solid.horizontal_axis[1];
    const double width = 2.0 * std::min(solid.horizontal_half[0], solid.horizontal_half[1]);
    top_pinch(closing, width);
    top_pinch(-closing, width);
  }
  return out;
}

bool GraspPlanner::reach_free(const slam::Isometry3& T_world_ee, const arm::JointVector& seed,
                              const arm::ArmCollision& coll, arm::JointVector* q, std::string* why) {
  const slam::Isometry3 T_base_ee = model_.T_world_base().inverse() * T_world_ee;
  const arm::IkResult r = ik_.solve_base_ee(T_base_ee, seed);
  if (!r.ok) {
    *why = "unreachable: " + r.why;
    return false;
  }
  const arm::CollisionReport c = coll.check(r.q);
  if (c.collides) {
    *why = "in collision: " + c.str();
    return false;
  }
  *q = r.q;
  return true;
}

bool GraspPlanner::straight_free(const slam::Isometry3& from, const slam::Isometry3& to,
                                 const arm::JointVector& q_from, arm::JointVector* q_to, std::string* why) {
  const double length = (to.translation() - from.translation()).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / options_.straight_step_m)));
  arm::JointVector q = q_from;
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    slam::Isometry3 T = from;
    T.translation() = (1.0 - s) * from.translation() + s * to.translation();
    arm::JointVector qi;
    if (!reach_free(T, q, without_target_, &qi, why)) return false;
    // A straight line of the hand needs small joint steps; a jump means IK changed branch.
    if (model_.distance(q, qi) > 0.35) {
      *why = "the straight line needs a joint jump (IK branch change)";
      return false;
    }
    q = qi;
  }
  *q_to = q;
  return true;
}

void GraspPlanner::check_candidate(GraspCandidate& c, const arm::JointVector& q_start) {
  std::string why;
  arm::JointVector q_pre, q_grasp, q_lift;
  if (!reach_free(c.T_world_ee_pregrasp, q_start, with_target_, &q_pre, &why)) {
    c.why = "pre-grasp " + why;
    return;
  }
  if (!straight_free(c.T_world_ee_pregrasp, c.T_world_ee_grasp, q_pre, &q_grasp, &why)) {
    c.why = "approach " + why;
    return;
  }
  if (!straight_free(c.T_world_ee_grasp, c.T_world_ee_lift, q_grasp, &q_lift, &why)) {
    c.why = "lift " + why;
    return;
  }
  const arm::PathResult path = arm::plan_joint_path(model_, &with_target_, q_start, q_pre);
  if (!path.ok) {
    c.why = "no free joint path to the pre-grasp: " + path.why;
    return;
  }
  c.q_pregrasp = q_pre;
  c.q_grasp = q_grasp;
  c.q_lift = q_lift;
  c.approach = path.path;
  c.feasible = true;
}

GraspPlan GraspPlanner::plan(const slam::ObjectMap& map, size_t target, const arm::JointVector& q_start) {
  if (target >= map.objects.size()) throw std::out_of_range("grasp planner: no map object " + std::to_string(target));
  const slam::MapObject& o = map.objects[target];
  GraspPlan plan;
  if (!slam::valid_object(o)) {
    plan.why = "the map object has no valid solid";
    return plan;
  }
  const double desk_z = desk_height_below(map.table, o.centre.x(), o.centre.y());
  plan.candidates = candidate_poses(o, desk_z);
  // Too wide: the smallest width across the fingers must leave the margin on each side.
  double min_width = 1e9;
  for (const auto& c : plan.candidates) min_width = std::min(min_width, c.width_m);
  const double usable = gripper_.max_opening_m - 2.0 * options_.min_margin_m;
  if (min_width > usable) {
    plan.why = "too wide for the gripper: " + fmt_cm(min_width) + " across its narrowest grasp, the gripper opens " +
               fmt_cm(gripper_.max_opening_m) + " (at most " + fmt_cm(usable) + " with the margin)";
    for (auto& c : plan.candidates) c.why = "too wide";
    return plan;
  }
  without_target_.set_scene(map_collision_scene(map, desk_z, static_cast<int>(target)));
  with_target_.set_scene(map_collision_scene(map, desk_z, -1));
  std::vector<FootprintShape> neighbours;
  for (size_t i = 0; i < map.objects.size(); ++i)
    if (i != target && slam::valid_object(map.objects[i])) neighbours.push_back(footprint_of(map.objects[i]));

  for (auto& c : plan.candidates) {
    if (c.width_m > usable) {
      c.why = "too wide";
      continue;
    }
    c.clearance_m = finger_clearance(c.T_world_ee_grasp, gripper_, neighbours);
    c.score = options_.clearance_weight * std::min(c.clearance_m, options_.clearance_cap_m) / options_.clearance_cap_m +
              options_.margin_weight * std::min(c.margin_m, options_.margin_cap_m) / options_.margin_cap_m -
              (c.kind == GraspKind::kSide ? options_.side_penalty : 0.0);
  }
  // Check the best-scored first; stop at the first feasible one (it is the best feasible).
  std::vector<size_t> order;
  for (size_t i = 0; i < plan.candidates.size(); ++i)
    if (plan.candidates[i].width_m <= usable) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return plan.candidates[a].score > plan.candidates[b].score; });
  for (size_t i : order) {
    check_candidate(plan.candidates[i], q_start);
    if (plan.candidates[i].feasible) {
      plan.best = static_cast<int>(i);
      plan.ok = true;
      return plan;
    }
  }
  std::ostringstream why;
  why << "no feasible grasp among " << order.size() << " candidates";
  if (!order.empty()) why << " (best-scored: " << plan.candidates[order.front()].why << ")";
  plan.why = why.str();
  return plan;
}

}  // namespace activemap::hw::grasp
