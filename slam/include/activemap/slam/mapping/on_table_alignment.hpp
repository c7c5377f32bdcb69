#pragma once
// The rigid motion along the table that takes one view of an object onto the object's
// model points (beyond SPEC; issue 16's living map): after the robot moved an object, its
// map points are where the robot believes it put them; the first view of it afterwards says
// where it really is. Objects stay upright on the table, so the motion has three degrees of
// freedom: a shift in the table plane and a turn about the table's normal.
// Trimmed point-to-point ICP: each source point is paired with its nearest model point
// (a hash grid of max_pair_m cells), the worst (1 - trim) of the pairs within max_pair_m are
// dropped, and the closed-form 2-D Procrustes solution in the table plane (centred
// coordinates: theta = atan2(sum s x m, sum s . m), t = mean_m - R mean_s) is applied; up
// to `iterations` times or until the step is below 0.1 mm and 0.01 deg.
// Residual per pair i: r_i = R_n(theta) s_i + t - m_i projected on the table plane (m).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam {

struct OnTableAlignmentOptions {
  int iterations = 150;
  double max_pair_m = 0.03;   // pairs farther apart are not pairs
  double trim = 0.8;          // the best share of the pairs kept per iteration
  int min_pairs = 30;         // fewer kept pairs: no alignment
  double max_shift_m = 0.06;  // a larger answer is refused (a wrong object, not a slip)
  double max_turn_rad = 0.6;
  int max_source_points = 600;  // the source is thinned evenly to this many points
};

struct OnTableAlignment {
  bool ok = false;
  std::string why;  // when !ok
  // Takes source points onto the model: m ~ T_model_source * s (a turn about the table
  // normal and a shift along the table).
  Isometry3 T_model_source = Isometry3::Identity();
  double shift_m = 0.0, turn_rad = 0.0;
  double rms_m = 0.0;  // of the kept pairs at the end
  int pairs = 0;       // kept pairs at the end
};

OnTableAlignment align_on_table(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& model,
                                const Eigen::Vector3d& table_normal, const OnTableAlignmentOptions& options = {});

}  // namespace activemap::slam
