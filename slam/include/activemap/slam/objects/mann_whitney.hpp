#pragma once
// Nonparametric Mann-Whitney U test per axis on two point clouds (SPEC 2.2): the new
// detection's points P and the map object's points Q. |P|, |Q| >= 20; Q is subsampled
// (seeded) to at most 3 |P| points; normal approximation of U with tie correction; the
// clouds are "the same object" when |z| <= 1.282 on every axis.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "activemap/slam/objects/status.hpp"

namespace activemap::slam::objects {

struct MannWhitneyOptions {
  int min_points = 20;       // for each of P and Q
  double max_q_per_p = 3.0;  // Q subsampled to this many times |P|
  double z_threshold = 1.282;
  std::uint64_t seed = 1;  // the subsampling
};

struct MannWhitneyResult {
  Status status = Status::ok;
  std::array<double, 3> z{};  // per axis (x, y, z)
  bool pass = false;          // |z| <= threshold on all axes (false unless status ok)
};

// z statistic of U for samples a, b (tie-corrected variance); NaN when a or b is empty
// or all values are tied (zero variance).
double mann_whitney_z(const std::vector<double>& a, const std::vector<double>& b);

MannWhitneyResult mann_whitney_test(const std::vector<Eigen::Vector3d>& P,
                                    const std::vector<Eigen::Vector3d>& Q,
                                    const MannWhitneyOptions& options = {});

}  // namespace activemap::slam::objects
