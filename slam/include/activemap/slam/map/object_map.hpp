#pragma once
// The object map: every object as an upright-or-not cuboid or cylinder with a 9-DoF pose
// in the world (= arm base) frame, plus the table plane. This is what map.json holds
// (docs/formats.md) and what physics, AR and grasping read.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/objects/object_shape.hpp"

namespace activemap::slam {


struct MapObject {
  int id = 0;
  std::string class_name;
  ObjectShape shape = ObjectShape::cuboid;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();        // world, m
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();           // roll, pitch, yaw, rad
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // m; cylinder: (r, r, h/2)
  int observations = 0;
  int class_votes = 0;        // of the observations, the detections of class_name (0: not counted)
  double entropy = 0.0;       // H_obj of the surface grid (nats), 0 when unknown
  double completeness = 0.0;  // occupied ratio R_o in [0, 1]
  std::optional<Eigen::Matrix<double, 9, 9>> covariance;  // of (t, rpy, s) when known

  Isometry3 T_world_object() const { return pose_from_xyz_rpy(centre, rpy); }
  double radius() const { return half_extents.x(); }       // cylinders
  double half_height() const { return half_extents.z(); }
  double volume() const;  // m^3
};

// Plane n . x + d = 0 in the world, n unit, pointing up (away from the table).
struct TablePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  double height_at(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
};

struct ObjectMap {
  TablePlane table;
  std::vector<MapObject> objects;
  const MapObject* find(int id) const;
};

// An object's solid is valid when every number is finite and every half extent > 0.
bool valid_object(const MapObject& o);

// True when p (world) lies within o's footprint grown by margin_m (the object's yaw
// frame, x-y only; a cylinder's footprint as its bounding square).
bool footprint_holds(const MapObject& o, const Eigen::Vector3d& p, double margin_m);

}  // namespace activemap::slam
