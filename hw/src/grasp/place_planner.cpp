#include "activemap/hw/grasp/place_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "activemap/hw/arm/joint_path.hpp"
#include "object_footprint.hpp"

namespace activemap::hw::grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

slam::Isometry3 raised_to(slam::Isometry3 T, double z) {
  T.translation().z() = z;
  return T;
}

slam::Isometry3 lerp(const slam::Isometry3& a, const slam::Isometry3& b, double s) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  T.translation() = (1.0 - s) * a.translation() + s * b.translation();
  return T;
}

// The held object's footprint radius (a disc round its centre covering it), m.
double footprint_radius(const slam::MapObject& o) {
  const FootprintShape f = footprint_of(o);
  return f.disc ? f.half[0] : std::hypot(f.half[0], f.half[1]);
}

}  // namespace

PlacePlanner::PlacePlanner(const arm::ArmModel& model, PlacePlannerOptions options,
                           arm::ArmCollisionOptions collision_options)
    : model_(model),
      options_(std::move(options)),
      collision_options_(collision_options),
      ik_(model, [&] {
        arm::IkOptions o;
        o.random_restarts = options_.ik_restarts;
        o.position_tolerance_m = options_.ik_position_tolerance_m;
        o.orientation_tolerance_rad = options_.ik_orientation_tolerance_rad;
        return o;
      }()) {}

PlacePlanner::~PlacePlanner() = default;

arm::ArmCollision& PlacePlanner::collision_for(double open_gap_m) {
  const long key = open_gap_m > 0.0 ? std::lround(open_gap_m * 1e4) : 0;
  auto it = shaped_.find(key);
  if (it == shaped_.end()) {
    Shaped s;
    const double q = open_gap_m > 0.0 ? finger_joint_for_opening(model_, open_gap_m) : 0.0;
    s.model = std::make_unique<arm::ArmModel>(preshaped_model(model_, q));
    s.collision = std::make_unique<arm::ArmCollision>(*s.model, collision_options_);
    it = shaped_.emplace(key, std::move(s)).first;
  }
  return *it->second.collision;
}

bool PlacePlanner::line_free(const slam::Isometry3& from, const slam::Isometry3& to, const arm::JointVector& q_from,
                             const arm::ArmCollision& coll, arm::JointVector* q_to, std::string* why) {
  const double length = (to.translation() - from.translation()).norm();
  const double angle = Eigen::Quaterniond(from.linear()).angularDistance(Eigen::Quaterniond(to.linear()));
  const int n = std::max({1, static_cast<int>(std::ceil(length / options_.straight_step_m)),
                          static_cast<int>(std::ceil(angle / 0.1))});
  arm::ScopedIkRestarts seeded_only(ik_, 0);
  arm::JointVector q = q_from;
  for (int i = 1; i <= n; ++i) {
    const slam::Isometry3 T = lerp(from, to, static_cast<double>(i) / n);
    const arm::IkResult r = ik_.solve_base_ee(model_.T_world_base().inverse() * T, q);
    if (!r.ok) {
      *why = "unreachable on the way: " + r.why;
      return false;
    }
    if (model_.distance(q, r.q) > options_.max_joint_step_rad) {
      *why = "the straight line needs a joint jump (IK branch change)";
      return false;
    }
    if (const arm::CollisionReport c = coll.check(r.q); c.collides) {
      *why = "in collision on the way: " + c.str();
      return false;
    }
    q = r.q;
  }
  *q_to = q;
  return true;
}

PlacePlan PlacePlanner::plan(const slam::ObjectMap& map, size_t held, const GraspCandidate& grasp,
                             const PlaceGoal& goal) {
  if (held >= map.objects.size()) throw std::out_of_range("place planner: no map object " + std::to_string(held));
  if (static_cast<size_t>(grasp.q_lift.size()) != model_.dof())
    throw std::invalid_argument("place planner: the grasp has no lift joints (plan a feasible grasp first)");
  PlacePlan plan;
  const slam::MapObject& o = map.objects[held];
  if (!slam::valid_object(o) || !goal.centre_world.allFinite()) {
    plan.why = "the held object or the goal is not a valid solid / point";
    return plan;
  }
  const double desk_z = desk_height_below(map.table, o.centre.x(), o.centre.y());
  arm::ArmCollision& coll = collision_for(grasp.open_gap_m);
  coll.set_scene(map_collision_scene(map, desk_z, static_cast<int>(held)));

  const slam::Isometry3 T_world_object = o.T_world_object();
  const slam::Isometry3 T_object_ee = T_world_object.inverse() * grasp.T_world_ee_grasp;
  const UprightSolid solid = upright_solid(o);
  const double bottom_below_ee = grasp.T_world_ee_grasp.translation().z() - (solid.top_z - 2.0 * solid.half_height);
  const double r_held = footprint_radius(o);
  // The carry height: the held object's bottom clears every object near its way.
  const Eigen::Vector2d from_xy = o.centre.head<2>(), to_xy = goal.centre_world.head<2>();
  double need_z = -1e9;
  for (size_t i = 0; i < map.objects.size(); ++i) {
    if (i == held || !slam::valid_object(map.objects[i])) continue;
    const FootprintShape f = footprint_of(map.objects[i]);
    const int n = std::max(1, static_cast<int>(std::ceil((to_xy - from_xy).norm() / 0.01)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = from_xy + (to_xy - from_xy) * (static_cast<double>(k) / n);
      if (distance_to_footprint(p, f) < r_held + options_.carry_corridor_m) {
        need_z = std::max(need_z, upright_solid(map.objects[i]).top_z + options_.carry_clearance_m + bottom_below_ee);
        break;
      }
    }
  }

  std::vector<std::pair<std::string, int>> kinds;  // reason kind -> count
  std::string first_why;
  auto fail = [&](const std::string& why) {
    const std::string k = why.substr(0, why.find(':'));
    auto it = std::find_if(kinds.begin(), kinds.end(), [&](const auto& p) { return p.first == k; });
    if (it == kinds.end())
      kinds.push_back({k, 1});
    else
      ++it->second;
    if (first_why.empty()) first_why = why;
  };
  Eigen::Vector3d radial = goal.centre_world - model_.T_world_base().translation();
  radial.z() = 0.0;
  if (radial.norm() < 1e-6) radial = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d lean_axis = Eigen::Vector3d::UnitZ().cross(radial.normalized());  // top away from the base for > 0
  int tried = 0;
  for (double tilt_deg : goal.tilts_deg)
  for (double yaw_deg : options_.yaw_offsets_deg) {
    ++tried;
    const double yaw = yaw_deg * kPi / 180.0, tilt = tilt_deg * kPi / 180.0;
    slam::Isometry3 T_goal = slam::Isometry3::Identity();
    T_goal.linear() = Eigen::AngleAxisd(tilt, lean_axis).toRotationMatrix() *
                      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T_world_object.linear();
    T_goal.translation() = goal.centre_world;
    const slam::Isometry3 T_place = T_goal * T_object_ee;
    const slam::Isometry3 T_above = raised_to(T_place, T_place.translation().z() + options_.above_m);
    const slam::Isometry3 T_retreat = raised_to(T_place, T_place.translation().z() + options_.retreat_m);
    const arm::IkResult r = ik_.solve_base_ee(model_.T_world_base().inverse() * T_place, grasp.q_lift);
    if (!r.ok) {
      fail("place pose out of reach: " + r.why);
      continue;
    }
    if (const arm::CollisionReport c = coll.check(r.q); c.collides) {
      fail("place pose in collision: " + c.str());
      continue;
    }
    std::string why;
    const slam::Isometry3& T_lift = grasp.T_world_ee_lift;
    const double carry_z = std::max({T_lift.translation().z(), T_above.translation().z(), need_z});
    const slam::Isometry3 T_lift_up = raised_to(T_lift, carry_z), T_above_up = raised_to(T_above, carry_z);
    // The descent from above, checked upwards from the place.
    arm::JointVector q_above, q_retreat;
    if (!line_free(T_place, T_above, r.q, coll, &q_above, &why)) {
      fail("descent " + why);
      continue;
    }
    if (!line_free(T_place, T_retreat, r.q, coll, &q_retreat, &why)) {
      fail("retreat " + why);
      continue;
    }
    // Over to above the goal, the held object above what it passes over and kept upright
    // (a hand that turns on the way lets a pinched object swing round the closing axis, and
    // it stays swung). First straight lines of the hand (its orientation slerped: an upright
    // object stays upright): straight over when nothing near the way is taller, else up to
    // the carry height, over and down. Where those meet a wrist singularity (IK branch
    // change), a collision-checked joint path, straight or raised, with the checks on its
    // poses.
    const double up_tilt_limit =
        std::max(std::acos(std::clamp((T_lift * T_object_ee.inverse()).linear()(2, 2), -1.0, 1.0)),
                 std::acos(std::clamp(T_goal.linear()(2, 2), -1.0, 1.0))) +
        options_.max_carry_tilt_deg * kPi / 180.0;
    auto poses_hit = [&](const std::vector<slam::Isometry3>& poses) {
      for (const slam::Isometry3& T : poses) {
        const slam::Isometry3 T_world_held = T * T_object_ee.inverse();
        const double up_tilt = std::acos(std::clamp(T_world_held.linear()(2, 2), -1.0, 1.0));
        if (up_tilt > up_tilt_limit)
          return "the held object would tilt by " + std::to_string(static_cast<int>(std::lround(up_tilt * 180.0 / kPi))) +
                 " deg";
        const Eigen::Vector2d xy = T_world_held.translation().head<2>();
        const double bottom = T.translation().z() - bottom_below_ee;
        for (size_t i = 0; i < map.objects.size(); ++i) {
          if (i == held || !slam::valid_object(map.objects[i])) continue;
          if (distance_to_footprint(xy, footprint_of(map.objects[i])) < r_held + 0.5 * options_.carry_corridor_m &&
              bottom < upright_solid(map.objects[i]).top_z + 0.5 * options_.carry_clearance_m)
            return "the held object would pass through " + map.objects[i].class_name + " " +
                   std::to_string(map.objects[i].id);
        }
      }
      return std::string();
    };
    const bool raise = need_z > std::min(T_lift.translation().z(), T_above.translation().z()) + 1e-4;
    std::vector<slam::Isometry3> carry;
    std::string carry_why;
    {  // straight lines
      std::vector<slam::Isometry3> lines{T_lift};
      if (raise) {
        lines.push_back(T_lift_up);
        lines.push_back(T_above_up);
      }
      lines.push_back(T_above);
      arm::JointVector q = grasp.q_lift;
      bool ok = true;
      for (size_t k = 1; k < lines.size() && ok; ++k) ok = line_free(lines[k - 1], lines[k], q, coll, &q, &carry_why);
      if (ok && model_.distance(q, q_above) > options_.max_joint_step_rad) {
        ok = false;
        carry_why = "the straight carry ends on another IK branch than the descent starts";
      }
      if (ok) carry = lines;
    }
    for (int raised = 0; raised < 2 && carry.empty(); ++raised) {  // joint paths
      std::vector<slam::Isometry3> poses{T_lift};
      arm::JointVector q_from = grasp.q_lift, q_to = q_above;
      if (raised) {
        if (!line_free(T_lift, T_lift_up, grasp.q_lift, coll, &q_from, &carry_why) ||
            !line_free(T_above, T_above_up, q_above, coll, &q_to, &carry_why))
          break;
        poses.push_back(T_lift_up);
      }
      const arm::PathResult path = arm::plan_joint_path(model_, &coll, q_from, q_to);
      if (!path.ok) {
        carry_why = "no free joint path: " + path.why;
        continue;
      }
      for (size_t k = 1; k < path.path.q.size(); ++k) poses.push_back(model_.T_world_ee(path.path.q[k]));
      if (const std::string hit = poses_hit(poses); !hit.empty()) {
        carry_why = "joint path: " + hit;
        continue;
      }
      if (raised) poses.push_back(T_above_up);
      carry = std::move(poses);
    }
    if (carry.empty()) {
      fail("carry " + carry_why);
      continue;
    }
    carry.pop_back();  // T_above (or the FK of the joints there), pushed below
    carry.push_back(T_above);
    plan.ok = true;
    plan.yaw_offset_rad = yaw;
    plan.tilt_rad = tilt;
    plan.carry_z_m = carry_z;
    plan.T_world_ee_carry = std::move(carry);
    plan.T_world_ee_place = T_place;
    plan.T_world_ee_retreat = T_retreat;
    plan.T_world_object_goal = T_goal;
    plan.q_place = r.q;
    plan.q_retreat = q_retreat;
    return plan;
  }
  std::stable_sort(kinds.begin(), kinds.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::ostringstream w;
  w << "no feasible place among " << tried << " poses (" << options_.yaw_offsets_deg.size() << " yaws x "
    << goal.tilts_deg.size() << " tilts)";
  for (size_t k = 0; k < kinds.size(); ++k) w << (k == 0 ? ": " : ", ") << kinds[k].second << " " << kinds[k].first;
  if (!first_why.empty()) w << " (first: " << first_why << ")";
  plan.why = w.str();
  return plan;
}

}  // namespace activemap::hw::grasp
