#pragma once
// pipeline::Evaluation: the one door through which truth enters a session. A session calls
// it only to score what it did (camera pose errors, the map against the true objects, the
// executed arm paths against the true scene) and never steers by the answers: the views,
// paths, poses and map are the same with or without it. The simulator implements it
// (pipeline/simulated_rig.hpp); a recording with ground truth may; a live robot has none.
#include <optional>
#include <string>

#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::pipeline {

class Evaluation {
 public:
  virtual ~Evaluation() = default;
  virtual std::string name() const = 0;
  // Where the camera truly was for a frame the session received (nullopt: unknown).
  virtual std::optional<slam::Isometry3> truth_T_world_camera(const slam::RgbdFrame& /*frame*/) const {
    return std::nullopt;
  }
  // The map scored against the true objects (SPEC 6; nullopt: no truth).
  virtual std::optional<slam::eval::SceneObjectMetrics> score(const slam::ObjectMap& /*map*/) const {
    return std::nullopt;
  }
  // An executed joint path checked against the true scene: what the arm hit ("link_3 hits
  // cup1"), or empty when it stayed free (or nothing is known).
  virtual std::string arm_path_collision(const hw::arm::JointPath& /*path*/) const { return {}; }
};

}  // namespace activemap::pipeline
