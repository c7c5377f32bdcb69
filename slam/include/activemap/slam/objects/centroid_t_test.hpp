#pragma once
// Per-axis t test of a new centroid against the object's centroid history (SPEC 2.2):
//   t = (c - mean) / (s * sqrt(1 + 1/n)),  s = sample std (n - 1), df = n - 1,
// passes when |t| <= t_{1 - alpha/2, n-1} on every axis; needs n > 8.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "activemap/slam/objects/status.hpp"

namespace activemap::slam::objects {

struct CentroidTTestOptions {
  double alpha = 0.05;
  int min_history = 9;  // n > 8
  // An axis whose history has s below this (m) uses this s instead (a static object seen
  // without noise would otherwise reject any new centroid).
  double min_std = 1e-6;
};

struct CentroidTTestResult {
  Status status = Status::ok;
  std::array<double, 3> t{};
  double critical = 0.0;  // t_{1 - alpha/2, n-1}
  bool pass = false;
};

CentroidTTestResult centroid_t_test(const Eigen::Vector3d& centroid,
                                    const std::vector<Eigen::Vector3d>& history,
                                    const CentroidTTestOptions& options = {});

}  // namespace activemap::slam::objects
