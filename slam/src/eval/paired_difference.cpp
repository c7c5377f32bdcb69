#include "activemap/slam/eval/paired_difference.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace activemap::slam::eval {

PairedDifference paired_difference(const std::vector<double>& first, const std::vector<double>& second,
                                   bool higher_is_better) {
  if (first.size() != second.size())
    throw std::invalid_argument("paired_difference: the two lists pair up run for run (sizes differ)");
  PairedDifference p;
  p.n = static_cast<int>(first.size());
  if (p.n == 0) return p;
  double sum = 0.0;
  for (size_t i = 0; i < first.size(); ++i) {
    const double d = first[i] - second[i];
    sum += d;
    if (higher_is_better ? d > 0.0 : d < 0.0) ++p.first_better;
  }
  p.mean = sum / p.n;
  if (p.n >= 2) {
    double ss = 0.0;
    for (size_t i = 0; i < first.size(); ++i) {
      const double e = first[i] - second[i] - p.mean;
      ss += e * e;
    }
    p.se = std::sqrt(ss / (p.n - 1)) / std::sqrt(static_cast<double>(p.n));
  }
  if (p.se > 0.0)
    p.ratio = p.mean / p.se;
  else if (p.mean != 0.0)
    p.ratio = std::copysign(std::numeric_limits<double>::infinity(), p.mean);
  return p;
}

}  // namespace activemap::slam::eval
