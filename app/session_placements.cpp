#include "session_placements.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::app {
namespace {

double footprint_radius(const slam::MapObject& o) { return std::hypot(o.half_extents.x(), o.half_extents.y()); }

double model_radius(const ArModel& m) { return 0.5 * std::hypot(m.size_m.x(), m.size_m.y()); }

}  // namespace

std::vector<SessionPlacement> plan_session_placements(const slam::ObjectMap& map,
                                                      const std::optional<hw::grasp::PlaceTask>& task,
                                                      const std::vector<ArModel>& models,
                                                      const std::vector<Eigen::Vector3d>& drops,
                                                      const hw::sim::Scene& scene) {
  std::vector<SessionPlacement> out;
  for (size_t k = 0; k < models.size() && k < drops.size(); ++k) out.push_back({drops[k], "dropped (--drop)"});
  const slam::MapObject* first = nullptr;
  if (task) {
    const hw::grasp::TaskGoals goals = hw::grasp::plan_task_goals(*task, map);
    if (goals.ok && !goals.goals.empty()) first = map.find(goals.goals.front().map_id);
  } else if (!map.objects.empty()) {
    first = &map.objects.front();
  }
  const double desk_z = scene.desk.height;
  std::vector<Eigen::Vector3d> taken;
  for (const auto& p : out) taken.push_back(p.position);
  for (size_t k = out.size(); k < models.size(); ++k) {
    const size_t auto_k = k - drops.size();
    if (first && auto_k == 0) {
      const Eigen::Vector3d top(first->centre.x(), first->centre.y(), first->centre.z() + first->half_extents.z() + 0.002);
      out.push_back({top, "on top of " + first->class_name + " " + std::to_string(first->id)});
      taken.push_back(top);
      continue;
    }
    if (first && auto_k == 1) {
      out.push_back({Eigen::Vector3d::Zero(), "dropped onto the hand at the first grasp", true});
      continue;
    }
    // A free desk spot, the nearest to the desk's centre.
    const double mr = model_radius(models[k]);
    std::optional<Eigen::Vector3d> best;
    double best_d = 1e9;
    const Eigen::Vector2d lo = scene.desk.min_corner() + Eigen::Vector2d::Constant(0.05 + mr);
    const Eigen::Vector2d hi = scene.desk.max_corner() - Eigen::Vector2d::Constant(0.05 + mr);
    for (double x = lo.x(); x <= hi.x(); x += 0.01)
      for (double y = lo.y(); y <= hi.y(); y += 0.01) {
        const Eigen::Vector2d xy(x, y);
        bool free = true;
        for (const auto& o : map.objects) free = free && (o.centre.head<2>() - xy).norm() > footprint_radius(o) + mr + 0.08;
        for (const auto& t : taken) free = free && (t.head<2>() - xy).norm() > 2 * mr + 0.08;
        const double d = (xy - scene.desk.centre).norm();
        if (free && d < best_d) {
          best_d = d;
          best = Eigen::Vector3d(x, y, desk_z + 0.001);
        }
      }
    if (!best) best = Eigen::Vector3d(scene.desk.centre.x(), scene.desk.centre.y(), desk_z + 0.30);
    out.push_back({*best, "on a free spot of the desk"});
    taken.push_back(*best);
  }
  return out;
}

Eigen::Vector3d hand_way_position(const slam::Isometry3& T_world_ee, double drop_height_m) {
  return T_world_ee.translation() + Eigen::Vector3d(0.0, 0.0, drop_height_m);
}

}  // namespace activemap::app
