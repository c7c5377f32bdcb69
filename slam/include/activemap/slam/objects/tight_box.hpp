#pragma once
// Tight boxes of object points and the yaw candidates of the initial pose (SPEC 2.5).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "activemap/slam/objects/oriented_box.hpp"

namespace activemap::slam::objects {

// n yaws evenly over [lo, hi): lo + k (hi - lo) / n. Default: 30 over [-45 deg, 45 deg)
// (a cuboid repeats every 90 deg).
std::vector<double> yaw_candidates(int n = 30, double lo = -0.25 * 3.14159265358979323846,
                                   double hi = 0.25 * 3.14159265358979323846);

// The rotation whose z axis is the table normal n (objects stand on the table: roll and
// pitch from n) and whose yaw about n is `yaw`: R = R_min(z -> n) * Rz(yaw), with R_min
// the smallest rotation taking +z to n. For n = +z this is Rz(yaw).
Eigen::Matrix3d table_aligned_rotation(const Eigen::Vector3d& table_normal, double yaw);

// Puts a table-aligned box's bottom face on the table plane n . x + d = 0 (n unit, up),
// keeping its top face: a box lifted off the table is extended down to it, one that sinks
// through it is cut at it. False (box unchanged) when the top is not above the table.
bool stand_on_table(OrientedBox* box, const Eigen::Vector3d& table_normal, double table_d);

// Min/max box of the points in the frame R_world_object (centre in the world).
// nullopt when there is no finite point.
std::optional<OrientedBox> tight_box(const std::vector<Eigen::Vector3d>& points_world,
                                     const Eigen::Matrix3d& R_world_object);

// Yaw (about the table normal, rad, [-pi/4, pi/4)) of the minimum-area rectangle of the
// points' footprint in the table frame. nullopt for fewer than 3 finite points.
std::optional<double> min_area_rect_yaw(const std::vector<Eigen::Vector3d>& points_world,
                                        const Eigen::Vector3d& table_normal);

}  // namespace activemap::slam::objects
