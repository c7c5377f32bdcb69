#pragma once
// Collision of the arm's links (their STL meshes as FCL bounding-volume hierarchies, OBBRSS)
// against the desk plane, the object cuboids / cylinders of a scene or a map, and against
// themselves (link pairs two or more actuated joints apart). The wrist camera is a small
// box on the hand. The links on the base (no joint between them and the base) stand on
// the desk and are left out of the desk test.
// Thread-safe: check() builds its own FCL objects over shared, immutable geometry.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"

namespace activemap::hw::arm {

struct Obstacle {
  enum class Shape { kBox, kCylinder };
  Shape shape = Shape::kBox;
  slam::Isometry3 T_world_obstacle = slam::Isometry3::Identity();  // the solid's centre
  Eigen::Vector3d size{0.1, 0.1, 0.1};  // full extents, m (cylinder: d, d, h along its z)
  std::string name;
};

struct CollisionScene {
  bool has_desk = true;
  double desk_height = 0.0;  // the plane z = desk_height (world); the arm stays above it
  std::vector<Obstacle> obstacles;
};

struct ArmCollisionOptions {
  double desk_margin_m = 0.01;      // links keep at least this above the desk plane
  double obstacle_margin_m = 0.01;  // obstacles grow by this on every side
  bool self_collision = true;
  double mesh_cell_m = 0.004;       // link meshes simplified by vertex clustering (0 = off)
  bool camera_body = true;          // a box for the wrist camera, attached to the ee
  Eigen::Vector3d camera_body_size{0.09, 0.025, 0.025};  // m, along camera x, y, z
};

struct CollisionReport {
  bool collides = false;
  std::string first;   // a body of the arm
  std::string second;  // "desk", an obstacle's name, or another body of the arm
  std::string str() const { return collides ? first + " hits " + second : "free"; }
};

class ArmCollision {
 public:
  // Loads every link's collision meshes (throws ArmError on a bad mesh). `model` must
  // outlive this object.
  explicit ArmCollision(const ArmModel& model, ArmCollisionOptions options = {});
  ~ArmCollision();
  ArmCollision(ArmCollision&&) noexcept;

  void set_scene(const CollisionScene& scene);
  const CollisionScene& scene() const { return scene_; }
  const ArmCollisionOptions& options() const { return options_; }
  const ArmModel& model() const { return model_; }

  // First contact found at joint vector q (rad), or collides = false.
  CollisionReport check(const JointVector& q) const;
  bool in_collision(const JointVector& q) const { return check(q).collides; }

  // The arm's collision bodies (link names, "camera") and the self-collision pairs tested.
  std::vector<std::string> body_names() const;
  std::vector<std::pair<std::string, std::string>> self_pairs() const;
  size_t triangle_count() const;

 private:
  struct Bodies;
  struct World;
  const ArmModel& model_;
  ArmCollisionOptions options_;
  CollisionScene scene_;
  std::unique_ptr<Bodies> bodies_;
  std::unique_ptr<World> world_;
};

}  // namespace activemap::hw::arm
