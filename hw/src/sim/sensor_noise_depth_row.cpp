#include "sensor_noise_depth_row.hpp"

#include <cmath>

namespace activemap::hw::sim::detail {

namespace {
constexpr double kTwo52 = 4503599627370496.0;

// std::round (halves away from zero) of any double, branch-free: the magic-number rint
// (ties to even) on |t| < 2^52, the ties that went to the even floor moved up.
inline double round_half_away(double t) {
  const double a = std::fabs(t);
  const double rint = (a + kTwo52) - kTwo52;
  double r = a < kTwo52 ? rint : a;
  r = (r - a == -0.5) ? r + 1.0 : r;
  return std::copysign(r, t);
}

template <bool kQuantise>
inline void row(const float* zr, const float* n, int W, const DepthRowModel& m, float* out) {
  const double a = m.sigma_a, b = m.sigma_b, z0 = m.sigma_z0, fb = m.fb, step = m.step;
  const double min_z = m.min_z, max_z = m.max_z;
  for (int u = 0; u < W; ++u) {
    const double z = zr[u];
    const double dz = z - z0;
    const double sigma = a + b * dz * dz;
    const double q = kQuantise ? z * z * step / fb : 0.0;
    const double x = sigma * sigma - q * q / 12.0;
    const double var_gauss = 0.0 < x ? x : 0.0;  // std::max(0.0, x)
    double zn = z + std::sqrt(var_gauss) * static_cast<double>(n[u]);
    if constexpr (kQuantise) {  // computed for every pixel, selected (no branches)
      const double d = round_half_away(fb / zn / step) * step;
      const double fb_over_d = fb / d;
      const double zq = d > 0.0 ? fb_over_d : 0.0;
      zn = zn > 0.0 ? zq : zn;
    }
    const bool in_range = (zn >= min_z) & (zn <= max_z);
    const float noisy = in_range ? static_cast<float>(zn) : 0.0f;
    out[u] = z > 0.0 ? noisy : zr[u];
  }
}
// A valid pixel z keeps a neighbour nb unless nb is not > 0 or |nb - z| (float) > thr.
inline bool neighbour_ok(float nb, float z, double thr) {
  return (nb > 0.0f) & !(static_cast<double>(std::fabs(nb - z)) > thr);
}

inline float invalidated(float l, float z, float r, float up, float down, double min_z, double max_z, double edge_m,
                         double edge_rel) {
  // z > 0, finite (not above FLT_MAX, NaN already failed z > 0) and in [min_z, max_z]
  const bool in_range = (z > 0.0f) & (z <= 3.402823466e+38f) & (static_cast<double>(z) >= min_z) &
                        (static_cast<double>(z) <= max_z);
  const double rel = edge_rel * static_cast<double>(z);
  const double thr = edge_m < rel ? rel : edge_m;  // std::max(edge_m, rel)
  const bool ok = in_range & neighbour_ok(l, z, thr) & neighbour_ok(r, z, thr) & neighbour_ok(up, z, thr) &
                  neighbour_ok(down, z, thr);
  return ok ? z : 0.0f;
}
}  // namespace

__attribute__((target_clones("avx2", "default")))
void invalidate_depth_row(const float* up, const float* row, const float* down, int W, double min_z, double max_z,
                          double edge_m, double edge_rel, float* out) {
  if (W <= 0) return;
  if (W == 1) {
    out[0] = invalidated(row[0], row[0], row[0], up[0], down[0], min_z, max_z, edge_m, edge_rel);
    return;
  }
  out[0] = invalidated(row[0], row[0], row[1], up[0], down[0], min_z, max_z, edge_m, edge_rel);
  for (int u = 1; u + 1 < W; ++u)
    out[u] = invalidated(row[u - 1], row[u], row[u + 1], up[u], down[u], min_z, max_z, edge_m, edge_rel);
  out[W - 1] = invalidated(row[W - 2], row[W - 1], row[W - 1], up[W - 1], down[W - 1], min_z, max_z, edge_m, edge_rel);
}

__attribute__((target_clones("avx2", "default")))
void depth_noise_row(const float* z, const float* n, int W, const DepthRowModel& m, float* out) {
  if (m.quantise)
    row<true>(z, n, W, m, out);
  else
    row<false>(z, n, W, m, out);
}

}  // namespace activemap::hw::sim::detail
