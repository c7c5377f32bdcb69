#pragma once
// Pose refinement by slice sparsity (SPEC 2.4, paper section 4.2 "Pose refinement"):
// voxelise the object's points (object frame) inside the current box at 0.5 cm, slice
// the box along an axis, count occupied cells per slice n_0..n_K, and walking inward from
// each end drop edge slices with n_i < n_{i+1} / 3 (lower half) or n_i < n_{i-1} / 3
// (upper half); shrink the box to the kept slices. Axes x, y, z in turn, each on the
// cells the previous axes kept.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "activemap/slam/objects/status.hpp"

namespace activemap::slam::objects {

struct SliceRefinementOptions {
  double cell = 0.005;       // m (m / 2 with m = 1 cm)
  double ratio = 1.0 / 3.0;  // drop n_i < ratio * n_neighbour
  // The bottom (-z end) stays: the object stands on the table and its lowest centimetre
  // of points was removed with the table, so a sparse bottom is not an outlier.
  bool keep_bottom = true;
  int max_cells_per_axis = 2000;  // larger boxes are refused (degenerate)
};

struct SliceRefinementResult {
  Status status = Status::ok;
  // The refined box in the input (object) frame: its centre and half extents, m.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
  std::array<int, 3> dropped_low{};   // slices dropped at the - end, per axis
  std::array<int, 3> dropped_high{};  // and at the + end
  std::vector<char> keep;             // per input point: inside the refined box
};

// points_object: in the object frame (the box is centred at the origin, axis-aligned).
SliceRefinementResult refine_by_slice_sparsity(const std::vector<Eigen::Vector3d>& points_object,
                                               const Eigen::Vector3d& half_extents,
                                               const SliceRefinementOptions& options = {});

// The rule on one sequence of slice counts: the kept index range [first, last].
// Returns {0, -1} for an empty sequence.
std::pair<int, int> kept_slice_range(const std::vector<int>& counts, double ratio,
                                     bool keep_low_end = false, bool keep_high_end = false);

}  // namespace activemap::slam::objects
