#pragma once
// Per-object and per-scene object-map metrics (SPEC 6): CDE, YAE, 3D IoU, 2D IoU, with
// the estimated objects matched to the true ones (same class, Hungarian on centre
// distance). An unmatched true object scores IoU 0 and counts as missed.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/eval/object_solid.hpp"

namespace activemap::slam::eval {

enum class YawSymmetry {
  none,     // cylinders: yaw is meaningless, no YAE
  quarter,  // square footprint: yaw repeats every 90 deg
  half,     // rectangle: every 180 deg
};

// Symmetry of a true solid: cylinder -> none; cuboid with |sx - sy| <= tol * max(sx, sy)
// -> quarter; else half.
YawSymmetry yaw_symmetry(const ObjectSolid& truth, double square_tolerance_rel = 0.05);

// |wrap(yaw_est - yaw_true)| reduced by the symmetry period, degrees in [0, period/2];
// 0 for YawSymmetry::none; NaN for non-finite input.
double yaw_error_deg(double yaw_est, double yaw_true, YawSymmetry symmetry);

// The yaw of a box's longer footprint axis (rad): yaw() when sx >= sy, else yaw() + 90 deg.
// YAE compares these, so that a box fitted with its extents swapped (the same solid)
// is not counted as 90 deg off.
double long_axis_yaw(const ObjectSolid& s);

// Distance of the centres, cm.
double centre_distance_error_cm(const ObjectSolid& est, const ObjectSolid& truth);

struct ObjectMetricOptions {
  double square_tolerance_rel = 0.05;  // see yaw_symmetry
  // Pairs farther apart than this (m) are not matched. Default: no gate.
  double max_match_distance = std::numeric_limits<double>::infinity();
};

struct ObjectMetricRow {
  std::string name;  // the true object
  std::string class_name;
  ObjectShape shape = ObjectShape::cuboid;
  bool matched = false;
  std::string estimated_name;     // the matched estimate ("" when missed)
  double iou3d = 0.0;             // [0, 1]; 0 when missed
  double iou2d = 0.0;             // [0, 1]; 0 when missed
  std::optional<double> cde_cm;   // when matched
  std::optional<double> yae_deg;  // when matched and the shape has a yaw (not a cylinder)
};

struct SceneObjectMetrics {
  std::vector<ObjectMetricRow> rows;  // one per true object, in the order given
  double mean_iou3d = 0.0;            // over all true objects (missed count as 0)
  double mean_iou2d = 0.0;
  double mean_cde_cm = 0.0;   // over matched objects (0 when none)
  double mean_yae_deg = 0.0;  // over matched objects that have a YAE (0 when none)
  int matched = 0;
  int missed = 0;           // true objects without an estimate
  int false_positives = 0;  // estimates matched to no true object
  int invalid = 0;          // solids skipped as invalid (NaN, size <= 0)
};

// Matches and scores. Invalid solids (ObjectSolid::valid() false) never match: an
// invalid true object counts as missed, an invalid estimate is ignored (and counted).
SceneObjectMetrics evaluate_objects(const std::vector<ObjectSolid>& estimated,
                                    const std::vector<ObjectSolid>& truth,
                                    const ObjectMetricOptions& options = {});

// Index of the matched estimate for each true object, or -1.
std::vector<int> match_objects(const std::vector<ObjectSolid>& estimated,
                               const std::vector<ObjectSolid>& truth,
                               double max_match_distance = std::numeric_limits<double>::infinity());

}  // namespace activemap::slam::eval
