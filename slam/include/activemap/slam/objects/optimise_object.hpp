#pragma once
// Joint optimisation of one object's pose and size (SPEC 2.6), cameras held: Ceres
// Levenberg-Marquardt over the 9-parameter block of object_parameters.hpp with
//   1. centre projection per observation       (sigma 4 px,  Huber 10 px)
//   2. points inside per object point           (sigma 5 mm,  Cauchy 2 cm)
//   3. tightness per observation                (sigma 4 px)
//   4. yaw vs each supporting line, mod 90 deg  (sigma 2 deg, Huber 5 deg)
//   5. z axis vs the table normal               (sigma 1 deg)
// capped at 20 iterations.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/objects/image_box.hpp"
#include "activemap/slam/objects/oriented_box.hpp"
#include "activemap/slam/objects/status.hpp"

namespace activemap::slam::objects {

struct ObjectObservation {
  Isometry3 T_world_camera = Isometry3::Identity();
  PinholeCamera camera;
  ImageBox detection;
  // Sides (left, top, right, bottom) an occluder cuts (mapping/occluded_sides.hpp): no
  // tightness residual there, and no centre term for the box (its centre is not the
  // object's). Beyond SPEC 2.6.
  std::array<bool, 4> occluded{false, false, false, false};
  bool any_occluded() const { return occluded[0] || occluded[1] || occluded[2] || occluded[3]; }
};

struct OptimiseObjectOptions {
  double centre_sigma_px = 4.0, centre_huber_px = 10.0;
  double point_sigma_m = 0.005, point_cauchy_m = 0.02;
  double tightness_sigma_px = 4.0, tightness_border_px = 10.0;
  double yaw_sigma_deg = 2.0, yaw_huber_deg = 5.0;
  double normal_sigma_deg = 1.0;
  int max_iterations = 20;
  int max_points = 500;    // the points term uses a seeded subsample of at most this many
  std::uint64_t seed = 1;  // that subsample
  bool use_tightness = true;
};

struct OptimiseObjectResult {
  Status status = Status::ok;
  OrientedBox box;  // the optimised box (the initial one when not ok)
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  bool converged = false;  // Ceres reported convergence (not the iteration cap)
  std::string message;     // Ceres' brief report
};

// line_yaws_world: supporting_line_yaws of the observations; table_normal: nullopt leaves
// out term 5. Needs at least one observation or one point.
OptimiseObjectResult optimise_object(const OrientedBox& initial,
                                     const std::vector<ObjectObservation>& observations,
                                     const std::vector<Eigen::Vector3d>& points_world,
                                     const std::vector<double>& line_yaws_world,
                                     const std::optional<Eigen::Vector3d>& table_normal,
                                     const OptimiseObjectOptions& options = {});

}  // namespace activemap::slam::objects
