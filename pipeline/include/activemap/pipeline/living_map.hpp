#pragma once
// The living map (issue 16): the object map while the arm manipulates. It follows the pick
// and place sessions' events (manipulation_events.hpp) and the hand's pose frame by frame:
//   - a grasped object is believed to move rigidly with the hand once the hand, having
//     reached the planned grasp pose (within reach_m), rises above it by lift_m; until then
//     (the approach, the closing) it stays where the map has it;
//   - a placed object gets its placed pose (the mapper's points move with it:
//     slam::ObjectMapper::move_object; one put into a cup stays there, hidden and never
//     merged with the cup: set_inside), a put-away one leaves the map, a failed grasp leaves
//     it where the map had it;
//   - frames given afterwards (the wrist camera's views of the placed objects) are mapped as
//     usual: the first view of a moved object aligns it (slam/mapping/on_table_alignment)
//     and refines it, no duplicate.
// Everything here is the robot's belief (the map, the hand's forward kinematics), no truth.
#include <optional>
#include <vector>

#include "activemap/pipeline/manipulation_events.hpp"
#include "activemap/pipeline/map_builder.hpp"

namespace activemap::pipeline {

struct LivingMapOptions {
  double reach_m = 0.01;  // the hand within this of the planned grasp pose: it reached it
  double lift_m = 0.005;  // ... and then this far above it along world +z: the object is in the hand
};

class LivingMap {
 public:
  // `builder` (the exploration's or a mapping session's) must outlive this.
  explicit LivingMap(MapBuilder& builder, LivingMapOptions options = {});

  // Give this to PickSession::set_observer / PlaceSession::set_observer.
  ManipulationObserver observer();
  void on_event(const ManipulationEvent& event);
  // The hand's pose now (FK of the joint readings), every frame while the arm moves.
  void set_hand(const slam::Isometry3& T_world_ee);

  // The map now: the builder's map with the object in the hand (if any) at the hand.
  slam::ObjectMap map() const;
  // The object in the hand now (attached), if any.
  std::optional<slam::MapObject> held() const;
  // Ids of the objects placed so far (in order) and put away.
  const std::vector<int>& placed_ids() const { return placed_; }
  const std::vector<int>& put_away_ids() const { return put_away_; }
  // The object a placed object was put into (-1: on the desk).
  int container_of(int id) const;

  // Maps a frame (e.g. a view of a placed object); false when the frame was not mapped.
  bool add_frame(const slam::RgbdFrame& frame, const slam::Isometry3& T_world_camera);
  MapBuilder& builder() { return builder_; }

 private:
  MapBuilder& builder_;
  LivingMapOptions options_;
  struct Grasp {
    slam::MapObject object;                 // as the map had it at the grasp's start
    slam::Isometry3 T_world_ee_grasp;       // the planned grasp pose
    slam::Isometry3 T_ee_object;            // the object in the hand frame
    bool reached = false, attached = false;
  };
  std::optional<Grasp> grasp_;
  slam::Isometry3 T_world_ee_ = slam::Isometry3::Identity();
  std::vector<int> placed_, put_away_;
  std::vector<std::pair<int, int>> containers_;  // (placed id, container id)
};

}  // namespace activemap::pipeline
