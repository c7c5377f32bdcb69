#pragma once
// Pairs two streams of timestamps (colour and depth images) one-to-one, in time order (no
// crossing pairs), at most max_dt apart: the most pairs, then the least total |dt|. Used by
// the TUM folders (rgb.txt, depth.txt) and the ROS bags.
#include <cstddef>
#include <utility>
#include <vector>

namespace activemap::hw::replay {

// (index into a, index into b) of every pair, sorted by the index into a. The lists need
// not be sorted.
std::vector<std::pair<size_t, size_t>> associate_in_order(const std::vector<double>& a,
                                                          const std::vector<double>& b,
                                                          double max_dt);

}  // namespace activemap::hw::replay
