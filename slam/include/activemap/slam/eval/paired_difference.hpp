#pragma once
// Paired statistics of two strategies over the same runs (the bench's scene x seed runs):
// the differences d_i = first_i - second_i, their mean, the standard error of the mean
// (sample sd / sqrt(n)), mean / se, and the runs where the first is better.
#include <vector>

namespace activemap::slam::eval {

struct PairedDifference {
  int n = 0;
  double mean = 0.0;       // mean of first - second
  double se = 0.0;         // sd(first - second) / sqrt(n), sd with n - 1; 0 when n < 2
  double ratio = 0.0;      // mean / se; +-inf when se is 0 and mean is not, 0 when both are
  int first_better = 0;    // runs where first beats second (higher or lower, as asked); ties do not count
};

// `first` and `second` pair up index by index (std::invalid_argument when their sizes differ).
// higher_is_better: IoU (true), CDE (false).
PairedDifference paired_difference(const std::vector<double>& first, const std::vector<double>& second,
                                   bool higher_is_better);

}  // namespace activemap::slam::eval
