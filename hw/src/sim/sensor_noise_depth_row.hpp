#pragma once
// The per-pixel depth model of apply_depth_noise on one row, branch-free so that it runs in
// SIMD lanes (an AVX2 clone where the CPU has it); the same double operations in the same
// order as the reference (divisions and square roots are exactly rounded at every width,
// and this file is compiled without FP contraction), hence the same bits.
#include <cstdint>

namespace activemap::hw::sim::detail {

struct DepthRowModel {
  double sigma_a, sigma_b, sigma_z0;  // sigma(z) = a + b (z - z0)^2
  double fb;                          // fx * baseline, px m
  double step;                        // disparity step, px (> 0 when quantising)
  bool quantise;
  double min_z, max_z;                // valid range, m
};

// One row of invalidate_depth: z where valid (in range, finite, no 4-neighbour jumping by
// more than max(edge_m, edge_rel z) or at 0), else 0. `up`/`down` are the rows above and
// below; pass `row` itself at the image border (the pixel stands in for the missing one).
void invalidate_depth_row(const float* up, const float* row, const float* down, int W, double min_z, double max_z,
                          double edge_m, double edge_rel, float* out);

// z: the row after invalidation (0 = invalid, stays 0); n: its standard normal draws.
void depth_noise_row(const float* z, const float* n, int W, const DepthRowModel& m, float* out);

}  // namespace activemap::hw::sim::detail
