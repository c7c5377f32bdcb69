#pragma once
// The AR physics world (issue 7): the desk as a static plane, every map object as a static
// box or cylinder, and dynamic (or kinematic) virtual bodies from glTF models, simulated
// with Bullet at a fixed time step. Units: metres, kilograms, seconds; poses are in the
// world frame: the arm base frame (z up, gravity along -z, the default), or any other
// world with its up direction given (WorldConfig::up_world, e.g. a recorded camera's world
// with the table's normal as up). docs/physics.md describes it.
//
// Body ids:
//   kDeskId (-1)                      the desk plane (after set_desk)
//   kMapIdBase + map id (>= 1'000'000) a map object (map ids must be in [0, 1'000'000))
//   1, 2, 3, ...                       virtual bodies, in the order they were added;
//                                      an id is never reused after remove_body
//
// Bullet stays behind this header (no Bullet include here), so users of World need not
// know how Bullet was built.
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::physics {

using BodyId = int;
inline constexpr BodyId kDeskId = -1;
inline constexpr BodyId kMapIdBase = 1'000'000;
inline constexpr BodyId map_body_id(int map_object_id) { return kMapIdBase + map_object_id; }
inline constexpr bool is_map_body(BodyId id) { return id >= kMapIdBase; }

struct WorldConfig {
  double gravity_mps2 = 9.81;     // along -up_world
  Eigen::Vector3d up_world = Eigen::Vector3d::UnitZ();  // world frame, any length > 0 (normalised)
  double fixed_step_s = 1.0 / 240;
  int max_substeps = 16;          // per step(); time beyond that is dropped (slow-motion)
  double desk_friction = 0.6;
  double object_friction = 0.6;   // map objects and virtual bodies
  double restitution = 0.1;
  double collision_margin_m = 0.001;  // Bullet's margin; shapes keep their true size
  double fall_depth_m = 1.0;  // a dynamic body this far below the desk (or up_world . x = 0
                              // without a desk) is removed and listed in fallen_bodies()
  double contact_report_distance_m = 5e-4;  // contacts closer than this are reported
};

// A virtual body's collision shape in its model frame (the glTF model's frame).
struct VirtualBodyShape {
  std::vector<Eigen::Vector3d> points_m;  // model frame; their convex hull is the shape
  // Optional compound of boxes (T_model_box, half extents in m), used instead of the hull
  // when non-empty. Boxes should not overlap (the volume is their sum).
  std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>> boxes;
};

struct Contact {
  BodyId a = 0, b = 0;  // a < b; kDeskId, map bodies or virtual bodies
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();   // m, midway between the surfaces
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitZ(); // unit, from a towards b
  double depth_m = 0.0;     // penetration (>= 0); 0 when the surfaces touch or are apart
  double impulse_Ns = 0.0;  // normal impulse applied in this internal step
  bool is_new = false;      // a and b had no reported contact in the previous internal step
};

class World {
 public:
  explicit World(const WorldConfig& config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // The desk: a static infinite plane n . x + d = 0 (n up). Replaces an earlier desk.
  void set_desk(const slam::TablePlane& table);
  // Static boxes / cylinders for the map's objects: new ids are added, changed ones are
  // moved / resized, ids no longer in the map are removed (bodies resting on them wake
  // up). Also sets the desk from map.table. Throws std::invalid_argument on an invalid
  // object (slam::valid_object), an unknown shape or an id out of range; then the world
  // is unchanged.
  void sync_map(const slam::ObjectMap& map);

  // A virtual body at T_world_body (pose of its model frame). Mass = density x volume;
  // inertia and centre of mass from the solid. kinematic = no gravity, never pushed by
  // other bodies, never listed as fallen; moves only by set_body_pose (a teleport) and
  // drive_kinematic (a motion the solver sees). Throws std::invalid_argument on a non-finite pose, non-positive
  // density, a degenerate hull (fewer than 4 non-coplanar points) or a box with a
  // non-positive half extent.
  BodyId add_virtual_body(const VirtualBodyShape& shape, double density_kgpm3,
                          const Eigen::Isometry3d& T_world_body, bool kinematic = false);
  // Removes a virtual body; throws std::out_of_range for an unknown id.
  void remove_body(BodyId id);
  // Teleports a virtual body (velocities set to zero); cancels a pending drive_kinematic.
  void set_body_pose(BodyId id, const Eigen::Isometry3d& T_world_body);
  // Moves a kinematic body (add_virtual_body(..., kinematic = true)) to T_world_body_target
  // (pose of its model frame) over the internal steps of the next step() call that runs
  // at least one: internal step i of n puts it at the translation lerp / rotation slerp
  // i/n of the way from its pose at the start of that call to the target (the last one
  // exactly at the target), with its linear and angular velocity set to that step's
  // motion divided by fixed_step_s, so the solver pushes and drags dynamic bodies at
  // the arm's speed and with friction. A step() call with no internal step keeps the
  // target pending; a second call before the step replaces it. Once there, the body
  // stands still (zero velocities) until the next target. The body's path is exactly the
  // targets': dynamic bodies never push it back. Throws std::out_of_range for an unknown
  // id, std::invalid_argument for a body that is not kinematic (a dynamic one, the desk,
  // a map object) or a target that is not a finite rigid transform.
  void drive_kinematic(BodyId id, const Eigen::Isometry3d& T_world_body_target);
  // A push: adds delta_v_mps to a dynamic body's velocity (the impulse mass x delta_v
  // through its centre of mass) and wakes it. Throws std::out_of_range for an unknown id,
  // std::invalid_argument for a body that is not dynamic or a non-finite delta_v.
  void push(BodyId id, const Eigen::Vector3d& delta_v_mps);
  bool has_body(BodyId id) const;
  std::vector<BodyId> virtual_bodies() const;  // ascending

  // Advances the clock by dt_s (>= 0, finite): as many fixed internal steps as the
  // accumulated time allows (at most max_substeps); the remainder is kept.
  void step(double dt_s);
  double time_s() const;        // simulated time of the last internal step
  long internal_steps() const;  // internal steps so far

  // Pose of a body's model frame for rendering: interpolated between the last two
  // internal steps by the time left over in the accumulator, i.e. the pose at
  // time_s() - fixed_step_s + remainder (it lags the physics by at most one fixed step,
  // and moves smoothly when frames and steps do not line up). Map bodies: their map pose;
  // the desk: a frame on the plane, z along its normal. Throws std::out_of_range.
  Eigen::Isometry3d T_world_body(BodyId id) const;
  // Pose after the last internal step (no interpolation).
  Eigen::Isometry3d T_world_body_latest(BodyId id) const;
  Eigen::Vector3d linear_velocity(BodyId id) const;   // of the centre of mass, m/s
  Eigen::Vector3d angular_velocity(BodyId id) const;  // rad/s, world frame
  Eigen::Vector3d centre_of_mass_world(BodyId id) const;
  double mass_kg(BodyId id) const;  // density x volume (also for kinematic bodies); 0 for static
  double volume_m3(BodyId id) const;
  double kinetic_energy_J() const;    // dynamic bodies: translation + rotation
  double potential_energy_J() const;  // dynamic bodies: m g (up_world . x) of the centre of mass

  // Called after each internal step for every contact point (new and ongoing) closer
  // than contact_report_distance_m, or farther but pushed on by the solver in that step
  // (a speculative contact: Bullet stops a fast body before it reaches the surface).
  // One callback; a second call replaces it. It may add or remove bodies, not call step().
  void on_contact(std::function<void(const Contact&)> callback);
  // Deepest penetration (m, >= 0) over the internal steps of the last step() call.
  double max_penetration_m() const;
  // Dynamic bodies removed in the last step() because they fell below the desk.
  const std::vector<BodyId>& fallen_bodies() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace activemap::physics
