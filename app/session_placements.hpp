#pragma once
// Where the mission session puts its virtual models (issue 16), from the object map alone:
// the --drop positions first (in order), then for the other models: the first on top of the
// first object the task moves (it rides along or is knocked off when the arm takes that
// object away), the second in the arm's way (dropped onto the hand when the hand of the
// first grasp stands above the object: it lands on the hand or the wrist and the arm knocks
// it aside; `in_hands_way`, hand_way_position), the rest on free desk spots (8 cm clear of
// every map object and of each other).
// Positions are of a model's body frame: the bottom centre of its footprint.
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/grasp/place_tasks.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "ar_model.hpp"

namespace activemap::app {

struct SessionPlacement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, m (unset for in_hands_way)
  std::string what;                                     // for the log and the report
  bool in_hands_way = false;                            // placed at the first grasp's start
};

// task unset: a pick of every object (the map's first object is taken first for this).
std::vector<SessionPlacement> plan_session_placements(const slam::ObjectMap& map,
                                                      const std::optional<hw::grasp::PlaceTask>& task,
                                                      const std::vector<ArModel>& models,
                                                      const std::vector<Eigen::Vector3d>& drops,
                                                      const hw::sim::Scene& scene);

// Where the model in the arm's way is dropped from: drop_height_m above the hand.
Eigen::Vector3d hand_way_position(const slam::Isometry3& T_world_ee, double drop_height_m);

}  // namespace activemap::app
