#pragma once
// Two-sample Welch t test on the centroid histories of two objects (duplicate merging,
// SPEC 2.2): per axis t = (m_a - m_b) / sqrt(s_a^2/n_a + s_b^2/n_b), Welch-Satterthwaite
// degrees of freedom; "same object" (pass) when the two-sided p > alpha on every axis.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "activemap/slam/objects/status.hpp"

namespace activemap::slam::objects {

struct WelchTTestResult {
  Status status = Status::ok;
  std::array<double, 3> t{};
  std::array<double, 3> df{};
  std::array<double, 3> p{};  // two-sided
  bool pass = false;
};

// One axis; returns false (and leaves outputs) for n < 2 or non-finite data. Zero
// variance on both sides: t = 0, p = 1 when the means are equal, else t = inf, p = 0.
bool welch_t_statistic(const std::vector<double>& a, const std::vector<double>& b, double* t,
                       double* df, double* p);

WelchTTestResult welch_t_test(const std::vector<Eigen::Vector3d>& a,
                              const std::vector<Eigen::Vector3d>& b, double alpha = 0.05);

}  // namespace activemap::slam::objects
