#include "activemap/hw/grasp/grasp_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "activemap/hw/arm/joint_path.hpp"
#include "format_cm.hpp"
#include "object_footprint.hpp"

namespace activemap::hw::grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;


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

arm::Obstacle map_obstacle(const slam::MapObject& o) {
  arm::Obstacle ob;
  ob.shape = o.shape == slam::ObjectShape::cylinder ? arm::Obstacle::Shape::kCylinder : arm::Obstacle::Shape::kBox;
  ob.T_world_obstacle = o.T_world_object();
  ob.size = 2.0 * o.half_extents;
  ob.name = o.class_name + " " + std::to_string(o.id);
  return ob;
}

arm::CollisionScene map_collision_scene(const slam::ObjectMap& map, double desk_z, int skip) {
  arm::CollisionScene scene;
  scene.has_desk = true;
  scene.desk_height = desk_z;
  for (size_t i = 0; i < map.objects.size(); ++i) {
    if (static_cast<int>(i) == skip) continue;
    const slam::MapObject& o = map.objects[i];
    if (!slam::valid_object(o)) continue;
    scene.obstacles.push_back(map_obstacle(o));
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
        o.max_iterations = options_.ik_max_iterations;
        o.position_tolerance_m = options_.ik_position_tolerance_m;
        o.orientation_tolerance_rad = options_.ik_orientation_tolerance_rad;
        return o;
      }()) {
  arm::ArmCollisionOptions thin = collision_options;
  thin.obstacle_margin_m = options_.target_margin_m;
  thin.self_collision = false;
  std::vector<double> openings{gripper_.max_opening_m};
  for (double o : options_.preshape_openings_m)
    if (o > 0.0 && o < gripper_.max_opening_m) openings.push_back(o);
  for (double opening : openings) {
    Preshape p;
    p.finger_q = opening >= gripper_.max_opening_m ? 0.0 : finger_joint_for_opening(model, opening);
    p.model = std::make_unique<arm::ArmModel>(preshaped_model(model, p.finger_q));
    p.geometry = opening >= gripper_.max_opening_m ? gripper_ : gripper_geometry(*p.model);
    p.opening_m = p.geometry.max_opening_m;
    p.without_target = std::make_unique<arm::ArmCollision>(*p.model, collision_options);
    p.with_target = std::make_unique<arm::ArmCollision>(*p.model, collision_options);
    p.target_only = std::make_unique<arm::ArmCollision>(*p.model, thin);
    preshapes_.push_back(std::move(p));
  }
}

GraspPlanner::~GraspPlanner() = default;

int GraspPlanner::preshape_for(double width_m) const {
  int best = 0;
  for (size_t k = 0; k < preshapes_.size(); ++k)
    if (preshapes_[k].opening_m >= width_m + 2.0 * options_.min_margin_m &&
        preshapes_[k].opening_m < preshapes_[static_cast<size_t>(best)].opening_m)
      best = static_cast<int>(k);
  return best;
}

std::vector<GraspCandidate> GraspPlanner::candidate_poses(const slam::MapObject& o, double desk_z) const {
  std::vector<GraspCandidate> out;
  const UprightSolid solid = upright_solid(o);
  const double top_z = solid.top_z;
  const Eigen::Vector3d down(0, 0, -1);
  const double pad_y = gripper_.pad_centre_y_m;
  // Top pinch: the fingertip plane grip_depth below the top (not below the desk margin);
  // the pads centred on the object (the pads sit at ee y = pad_y).
  // Lean directions: azimuths about the base-to-object direction (the hand leaning outward).
  const Eigen::Vector3d base = model_.T_world_base().translation();
  Eigen::Vector2d radial(o.centre.x() - base.x(), o.centre.y() - base.y());
  if (radial.norm() < 1e-6) radial = Eigen::Vector2d(1, 0);
  const double radial_az = std::atan2(radial.y(), radial.x());
  auto lean_direction = [&](double deg) {
    const double a = radial_az + deg * kPi / 180.0;
    return Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  };
  auto leaning = [&](const Eigen::Vector3d& lean, double tilt_deg) {
    const double t = tilt_deg * kPi / 180.0;
    return Eigen::Vector3d(-std::cos(t) * Eigen::Vector3d::UnitZ() + std::sin(t) * lean).normalized();
  };
  // approach: unit, pointing down-ish; closing: unit, orthogonal to it.
  auto top_pinch_at = [&](const Eigen::Vector3d& closing, const Eigen::Vector3d& approach, double width,
                          double grip_depth) {
    GraspCandidate c;
    c.kind = GraspKind::kTopPinch;
    c.tilt_rad = std::acos(std::clamp(-approach.z(), -1.0, 1.0));
    const Eigen::Matrix3d R = ee_rotation(closing, approach);
    c.preshape = preshape_for(width);
    const GripperGeometry& shaped = preshapes_[static_cast<size_t>(c.preshape)].geometry;
    c.open_gap_m = shaped.max_opening_m;
    c.pad_front_z_m = shaped.pad_front_z_m;
    // Leaning, the pads' lower corners (half the pad width along ee y) dip below the
    // fingertip centre: the desk margin holds for them.
    const double dip = 0.5 * gripper_.pad_width_m * std::sin(c.tilt_rad);
    const double tip_z = std::max(top_z - grip_depth, desk_z + options_.min_tip_above_desk_m + dip);
    const Eigen::Vector3d tip_centre(o.centre.x(), o.centre.y(), tip_z);
    // ee origin: pads' far end (ee z = pad_front_z) at tip_z, pads' y centre on the object.
    const Eigen::Vector3d p = tip_centre - R * Eigen::Vector3d(0.0, pad_y, c.pad_front_z_m);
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
  // Top pinches at grip_depth_m; leaning ones also at the shallower depth (the palm, which
  // leans over the object's top, keeps clear of it).
  // First gripped deeper (more pad on the object: a small block slipped from leaning
  // 2.5 cm grips; and the pre-grasp lower: above a 22 cm bottle it is at the top of the
  // MICO's workspace), as deep as the desk margin allows; then at grip_depth_m.
  auto top_pinch = [&](const Eigen::Vector3d& closing, const Eigen::Vector3d& approach, double width) {
    if (options_.deep_grip_depth_m > options_.grip_depth_m)
      top_pinch_at(closing, approach, width, options_.deep_grip_depth_m);
    top_pinch_at(closing, approach, width, options_.grip_depth_m);
    const double tilt_deg = std::acos(std::clamp(-approach.z(), -1.0, 1.0)) * 180.0 / kPi;
    if (tilt_deg >= options_.shallow_grip_min_tilt_deg && options_.shallow_grip_depth_m > 0.0 &&
        2.0 * solid.half_height >= options_.shallow_grip_min_height_m &&
        options_.shallow_grip_depth_m < options_.grip_depth_m)
      top_pinch_at(closing, approach, width, options_.shallow_grip_depth_m);
  };
  if (o.shape == slam::ObjectShape::cylinder) {
    const double d = 2.0 * o.radius();
    const int n = std::max(1, options_.top_cylinder_directions);
    for (int k = 0; k < n; ++k) {
      const double a = kPi * k / n;
      top_pinch(Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), down, d);
    }
    // Leaning: the closing axis horizontal, across the lean.
    for (double tilt : options_.top_tilts_deg) {
      if (tilt <= 0.0) continue;
      for (double lean_deg : options_.lean_azimuths_deg) {
        const Eigen::Vector3d lean = lean_direction(lean_deg);
        const Eigen::Vector3d approach = leaning(lean, tilt);
        top_pinch(Eigen::Vector3d::UnitZ().cross(lean).normalized(), approach, d);
      }
    }
    // Side grasps: approach horizontally towards the axis, from the arm's side.
    const Eigen::Vector3d base = model_.T_world_base().translation();
    Eigen::Vector2d towards(o.centre.x() - base.x(), o.centre.y() - base.y());
    if (towards.norm() < 1e-6) towards = Eigen::Vector2d(1, 0);
    const double az0 = std::atan2(towards.y(), towards.x());
    const double bottom_z = top_z - 2.0 * solid.half_height;
    // At 60 % of the height, level; then also pitched down (the wrist higher: a level hand
    // far from the base brings the forearm down onto low neighbours) and higher up.
    std::vector<double> heights{options_.side_height_fraction};
    heights.insert(heights.end(), options_.side_extra_height_fractions.begin(), options_.side_extra_height_fractions.end());
    for (double fraction : heights)
      for (double pitch_deg : options_.side_pitches_deg)
        for (double az_deg : options_.side_azimuths_deg) {
          const double az = az0 + az_deg * kPi / 180.0, pitch = pitch_deg * kPi / 180.0;
          const Eigen::Vector3d level(std::cos(az), std::sin(az), 0.0);
          const Eigen::Vector3d dir = std::cos(pitch) * level - std::sin(pitch) * Eigen::Vector3d::UnitZ();
          const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(level).normalized();
          const Eigen::Matrix3d R = ee_rotation(x, dir);
          // The axis at the pads' middle, but the palm face (ee z = palm_max.z) 5 mm clear
          // of the cylinder's near side (farther along a pitched axis).
          const double front = preshapes_[static_cast<size_t>(preshape_for(d))].geometry.pad_front_z_m;
          const double axis_ee_z = std::max(front - 0.5 * gripper_.pad_length_m,
                                            gripper_.palm_max.z() + o.radius() + 0.005);
          const Eigen::Vector3d axis_point(o.centre.x(), o.centre.y(), bottom_z + fraction * 2.0 * solid.half_height);
          const Eigen::Vector3d p = axis_point - R * Eigen::Vector3d(0.0, pad_y, axis_ee_z);
          GraspCandidate c;
          c.kind = GraspKind::kSide;
          c.tilt_rad = pitch;
          c.preshape = preshape_for(d);
          c.open_gap_m = preshapes_[static_cast<size_t>(c.preshape)].opening_m;
          c.pad_front_z_m = preshapes_[static_cast<size_t>(c.preshape)].geometry.pad_front_z_m;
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
    // Cuboid: across the narrower horizontal side, both ways round the approach axis. A
    // box whose two horizontal sides differ by less than square_tolerance_m (a square
    // footprint, up to the map's error) is also tried across the other side.
    const double narrow_half = std::min(solid.horizontal_half[0], solid.horizontal_half[1]);
    for (int axis = 0; axis < 2; ++axis) {
      const bool narrower = solid.horizontal_half[axis] <= solid.horizontal_half[1 - axis] &&
                            (axis == 0 || solid.horizontal_half[0] != solid.horizontal_half[1]);
      if (!narrower && 2.0 * (solid.horizontal_half[axis] - narrow_half) > options_.square_tolerance_m) continue;
      const Eigen::Vector2d closing = solid.horizontal_axis[axis];
      const double width = 2.0 * solid.horizontal_half[axis];
      const Eigen::Vector3d c3(closing.x(), closing.y(), 0.0);
      top_pinch(c3, down, width);
      top_pinch(-c3, down, width);
      // Leaning: the closing axis the box's narrow axis made orthogonal to the approach, kept
      // when that leaves the pinch within max_pinch_incline_deg of horizontal. Besides the
      // lean azimuths about the outward direction, leans square to the closing axis (the
      // pinch stays horizontal), on its outward side, and 25 deg either way of it.
      std::vector<Eigen::Vector3d> leans;
      for (double lean_deg : options_.lean_azimuths_deg) leans.push_back(lean_direction(lean_deg));
      Eigen::Vector3d square = Eigen::Vector3d::UnitZ().cross(c3).normalized();
      if (square.head<2>().dot(radial) < 0.0) square = -square;
      for (double d : {0.0, 25.0, -25.0}) leans.push_back(Eigen::AngleAxisd(d * kPi / 180.0, Eigen::Vector3d::UnitZ()) * square);
      for (double tilt : options_.top_tilts_deg) {
        if (tilt <= 0.0) continue;
        for (const Eigen::Vector3d& lean : leans) {
          const Eigen::Vector3d approach = leaning(lean, tilt);
          const Eigen::Vector3d x = (c3 - c3.dot(approach) * approach);
          if (x.norm() < 1e-6 || std::abs(x.normalized().z()) > std::sin(options_.max_pinch_incline_deg * kPi / 180.0))
            continue;
          // Leans already listed (within 5 deg) are not repeated.
          bool repeated = false;
          for (const auto& k : out)
            if (k.kind == GraspKind::kTopPinch && k.T_world_ee_grasp.linear().col(2).dot(approach) > std::cos(5.0 * kPi / 180.0) &&
                k.T_world_ee_grasp.linear().col(0).dot(x.normalized()) > 0.99)
              repeated = true;
          if (repeated) continue;
          top_pinch(x.normalized(), approach, width);
          top_pinch(-x.normalized(), approach, width);
        }
      }
    }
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

bool GraspPlanner::straight_step(const slam::Isometry3& T, const arm::JointVector& q_from, bool check_target,
                                 arm::JointVector* q_to, std::string* why, const arm::ArmCollision* coll) {
  arm::JointVector qi;
  if (!reach_free(T, q_from, coll ? *coll : *current_->without_target, &qi, why)) return false;
  if (check_target) {
    const arm::CollisionReport c = current_->target_only->check(qi);
    if (c.collides) {
      *why = "the hand would hit the target: " + c.str();
      return false;
    }
  }
  // A straight line of the hand needs small joint steps; a jump means IK changed branch.
  if (model_.distance(q_from, qi) > options_.max_step_joint_jump_rad) {
    *why = "the straight line needs a joint jump (IK branch change)";
    return false;
  }
  *q_to = qi;
  return true;
}

bool GraspPlanner::straight_free(const slam::Isometry3& from, const slam::Isometry3& to,
                                 const arm::JointVector& q_from, bool check_target, arm::JointVector* q_to,
                                 std::string* why, const arm::ArmCollision* coll) {
  const double length = (to.translation() - from.translation()).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / options_.straight_step_m)));
  auto at = [&](double s) {
    slam::Isometry3 T = from;
    T.translation() = (1.0 - s) * from.translation() + s * to.translation();
    return T;
  };
  arm::JointVector q = q_from;
  for (int i = 1; i <= n; ++i) {
    const double s0 = static_cast<double>(i - 1) / n, s1 = static_cast<double>(i) / n;
    arm::JointVector qi;
    bool ok = false;
    {
      // Seeded by the last step alone (no random restarts: a restart's answer may sit on
      // another IK branch); when that misses, the step in smaller pieces, each seeded by
      // the one before.
      arm::ScopedIkRestarts seeded_only(ik_, 0);
      std::string ignored;
      ok = straight_step(at(s1), q, check_target, &qi, &ignored, coll);
      for (int pieces = 2; !ok && pieces <= options_.straight_max_subdivision; pieces *= 2) {
        arm::JointVector qk = q;
        ok = true;
        for (int k = 1; k <= pieces && ok; ++k)
          ok = straight_step(at(s0 + (s1 - s0) * k / pieces), qk, check_target, &qk, &ignored, coll);
        if (ok) qi = qk;
      }
    }
    // Last resort: IK with its restarts (its why names what failed).
    if (!ok && !straight_step(at(s1), q, check_target, &qi, why, coll)) return false;
    q = qi;
  }
  *q_to = q;
  return true;
}

bool GraspPlanner::joint_path_to(const arm::JointVector& q_start, const arm::JointVector& q_pre,
                                 const slam::Isometry3& T_world_ee_pregrasp, arm::JointPath* path,
                                 std::string* why) {
  const arm::PathResult direct = arm::plan_joint_path(model_, current_->with_target.get(), q_start, q_pre);
  if (direct.ok) {
    *path = direct.path;
    return true;
  }
  // Through a via pose straight above the pre-grasp (the hand first rises clear of the
  // objects, then comes down to the pre-grasp in a straight line).
  for (double up : options_.via_heights_m) {
    slam::Isometry3 T_via = T_world_ee_pregrasp;
    T_via.translation().z() += up;
    arm::JointVector q_via;
    std::string ignored;
    if (!straight_free(T_world_ee_pregrasp, T_via, q_pre, false, &q_via, &ignored, current_->with_target.get()))
      continue;
    const arm::PathResult first = arm::plan_joint_path(model_, current_->with_target.get(), q_start, q_via);
    if (!first.ok) continue;
    // The straight descent, as joint waypoints (checked above), timed by the path options.
    const arm::PathResult down = arm::plan_joint_path(model_, nullptr, q_via, q_pre);
    *path = first.path;
    const double t0 = path->duration_s();
    for (size_t k = 1; k < down.path.q.size(); ++k) {
      path->q.push_back(down.path.q[k]);
      path->t_s.push_back(t0 + down.path.t_s[k]);
    }
    path->ee_travel_m += down.path.ee_travel_m;
    return true;
  }
  *why = "no free joint path to the pre-grasp: " + direct.why;
  return false;
}

bool GraspPlanner::finish_candidate(GraspCandidate& c, const arm::JointVector& q_start, const arm::JointVector& q_grasp,
                                    const arm::JointVector& q_pre) {
  std::string why;
  if (const arm::CollisionReport t = current_->with_target->check(q_pre); t.collides) {
    c.why = "pre-grasp in collision: " + t.str();
    return false;
  }
  arm::JointVector q_lift;
  if (!straight_free(c.T_world_ee_grasp, c.T_world_ee_lift, q_grasp, false, &q_lift, &why)) {
    c.why = "lift " + why;
    return false;
  }
  arm::JointPath path;
  if (!joint_path_to(q_start, q_pre, c.T_world_ee_pregrasp, &path, &why)) {
    c.why = why;
    return false;
  }
  c.q_pregrasp = q_pre;
  c.q_grasp = q_grasp;
  c.q_lift = q_lift;
  c.approach = std::move(path);
  c.feasible = true;
  c.why.clear();
  return true;
}

void GraspPlanner::check_candidate(GraspCandidate& c, const arm::JointVector& q_start) {
  current_ = &preshapes_.at(static_cast<size_t>(c.preshape));
  std::string why;
  arm::JointVector q_pre, q_grasp;
  // The grasp first (the farthest pose, by IK with restarts), then the straight line back
  // to the pre-grasp, each step seeded by the last: the hand's hardest pose decides.
  if (!reach_free(c.T_world_ee_grasp, q_start, *current_->without_target, &q_grasp, &why)) {
    c.why = "grasp " + why;
    return;
  }
  if (const arm::CollisionReport t = current_->target_only->check(q_grasp); t.collides) {
    c.why = "grasp the hand would hit the target: " + t.str();
    return;
  }
  if (!straight_free(c.T_world_ee_grasp, c.T_world_ee_pregrasp, q_grasp, true, &q_pre, &why))
    c.why = "approach " + why;
  else if (finish_candidate(c, q_start, q_grasp, q_pre))
    return;
  // The IK answer at the grasp may sit on a branch that cannot rise to the pre-grasp (a
  // joint limit or a wrist flip on the way): the pre-grasp first, then down to the grasp.
  const std::string first_why = c.why;
  arm::JointVector q_pre2, q_grasp2;
  if (reach_free(c.T_world_ee_pregrasp, q_start, *current_->with_target, &q_pre2, &why) &&
      straight_free(c.T_world_ee_pregrasp, c.T_world_ee_grasp, q_pre2, true, &q_grasp2, &why) &&
      finish_candidate(c, q_start, q_grasp2, q_pre2))
    return;
  c.why = first_why;
}

GraspPlan GraspPlanner::plan(const slam::ObjectMap& map, size_t target, const arm::JointVector& q_start,
                             const std::function<bool(GraspCandidate&)>& accept) {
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
    plan.why = "too wide for the gripper: " + format_cm(min_width) + " across its narrowest grasp, the gripper opens " +
               format_cm(gripper_.max_opening_m) + " (at most " + format_cm(usable) + " with the margin)";
    for (auto& c : plan.candidates) c.why = "too wide";
    return plan;
  }
  {
    const arm::CollisionScene without = map_collision_scene(map, desk_z, static_cast<int>(target));
    const arm::CollisionScene with = map_collision_scene(map, desk_z, -1);
    arm::CollisionScene only;
    only.has_desk = false;
    only.obstacles = {map_obstacle(o)};
    for (auto& p : preshapes_) {
      p.without_target->set_scene(without);
      p.with_target->set_scene(with);
      p.target_only->set_scene(only);
    }
  }
  std::vector<FootprintShape> neighbours;
  for (size_t i = 0; i < map.objects.size(); ++i)
    if (i != target && slam::valid_object(map.objects[i])) neighbours.push_back(footprint_of(map.objects[i]));

  for (auto& c : plan.candidates) {
    if (c.width_m > usable) {
      c.why = "too wide";
      continue;
    }
    GripperGeometry shaped = gripper_;
    shaped.max_opening_m = c.open_gap_m;
    c.clearance_m = finger_clearance(c.T_world_ee_grasp, shaped, neighbours);
    c.score = options_.clearance_weight * std::min(c.clearance_m, options_.clearance_cap_m) / options_.clearance_cap_m +
              options_.margin_weight * std::min(c.margin_m, options_.margin_cap_m) / options_.margin_cap_m -
              (c.kind == GraspKind::kSide ? options_.side_penalty : 0.0) -
              options_.tilt_penalty_per_45deg * std::abs(c.tilt_rad) / (0.25 * kPi) -
              options_.incline_penalty_per_10deg * std::asin(std::min(1.0, std::abs(c.T_world_ee_grasp.linear()(2, 0)))) /
                  (kPi / 18.0);
  }
  // Check the best-scored first; stop at the first feasible one (it is the best feasible).
  std::vector<size_t> order;
  for (size_t i = 0; i < plan.candidates.size(); ++i)
    if (plan.candidates[i].width_m <= usable) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return plan.candidates[a].score > plan.candidates[b].score; });
  for (size_t i : order) {
    check_candidate(plan.candidates[i], q_start);
    if (plan.candidates[i].feasible && accept && !accept(plan.candidates[i])) {
      plan.candidates[i].feasible = false;
      if (plan.candidates[i].why.empty()) plan.candidates[i].why = "rejected by the caller";
    }
    if (plan.candidates[i].feasible) {
      plan.best = static_cast<int>(i);
      plan.ok = true;
      return plan;
    }
  }
  // Why they failed, by kind of reason (the text before the first ':'), most common first.
  std::vector<std::pair<std::string, int>> kinds;
  for (size_t i : order) {
    const std::string& w = plan.candidates[i].why;
    const std::string k = w.substr(0, w.find(':'));
    auto it = std::find_if(kinds.begin(), kinds.end(), [&](const auto& p) { return p.first == k; });
    if (it == kinds.end())
      kinds.push_back({k, 1});
    else
      ++it->second;
  }
  std::stable_sort(kinds.begin(), kinds.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::ostringstream why;
  why << "no feasible grasp among " << order.size() << " candidates";
  for (size_t k = 0; k < kinds.size(); ++k) why << (k == 0 ? ": " : ", ") << kinds[k].second << " " << kinds[k].first;
  if (!order.empty()) why << " (best-scored: " << plan.candidates[order.front()].why << ")";
  plan.why = why.str();
  return plan;
}

}  // namespace activemap::hw::grasp
