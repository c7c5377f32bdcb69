#include "activemap/slam/mapping/box_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace activemap::slam {

namespace {
int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}
}  // namespace

std::vector<char> segment_box(const std::vector<BoxSample>& samples, int u0, int v0, int u1, int v1, int stride,
                              const BoxSegmentationOptions& o) {
  const size_t n = samples.size();
  std::vector<char> keep(n, 1);
  if (n == 0 || stride < 1 || u1 < u0 || v1 < v0) return keep;
  const int gw = (u1 - u0) / stride + 1, gh = (v1 - v0) / stride + 1;
  std::vector<int> cell(static_cast<size_t>(gw) * static_cast<size_t>(gh), -1);
  for (size_t i = 0; i < n; ++i) {
    const int gx = (samples[i].u - u0) / stride, gy = (samples[i].v - v0) / stride;
    if (gx < 0 || gy < 0 || gx >= gw || gy >= gh) continue;
    cell[static_cast<size_t>(gy) * static_cast<size_t>(gw) + static_cast<size_t>(gx)] = static_cast<int>(i);
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto join = [&](int a, int b) {
    if (a < 0 || b < 0) return;
    const double za = samples[static_cast<size_t>(a)].z, zb = samples[static_cast<size_t>(b)].z;
    if (std::abs(za - zb) >= std::max(o.jump_m, o.jump_rel * std::min(za, zb))) return;
    const int ra = find_root(parent, a), rb = find_root(parent, b);
    if (ra != rb) parent[static_cast<size_t>(std::max(ra, rb))] = std::min(ra, rb);
  };
  for (int gy = 0; gy < gh; ++gy)
    for (int gx = 0; gx < gw; ++gx) {
      const int c = cell[static_cast<size_t>(gy) * static_cast<size_t>(gw) + static_cast<size_t>(gx)];
      if (c < 0) continue;
      if (gx + 1 < gw) join(c, cell[static_cast<size_t>(gy) * static_cast<size_t>(gw) + static_cast<size_t>(gx + 1)]);
      if (gy + 1 < gh) join(c, cell[static_cast<size_t>(gy + 1) * static_cast<size_t>(gw) + static_cast<size_t>(gx)]);
    }
  struct Region {
    int count = 0;
    int umin = 1 << 30, umax = -(1 << 30), vmin = 1 << 30, vmax = -(1 << 30);
  };
  std::vector<Region> regions(n);
  std::vector<int> root(n);
  for (size_t i = 0; i < n; ++i) {
    root[i] = find_root(parent, static_cast<int>(i));
    Region& r = regions[static_cast<size_t>(root[i])];
    ++r.count;
    r.umin = std::min(r.umin, samples[i].u);
    r.umax = std::max(r.umax, samples[i].u);
    r.vmin = std::min(r.vmin, samples[i].v);
    r.vmax = std::max(r.vmax, samples[i].v);
  }
  const double box_area = static_cast<double>(u1 - u0 + 1) * static_cast<double>(v1 - v0 + 1);
  int best = -1;
  double best_score = -1.0;
  for (size_t i = 0; i < n; ++i) {
    if (root[i] != static_cast<int>(i)) continue;
    const Region& r = regions[i];
    if (r.count < o.min_region) continue;
    // The region's rectangle lies inside the box: IoU = its area / the box's.
    const double area = static_cast<double>(r.umax - r.umin + stride) * static_cast<double>(r.vmax - r.vmin + stride);
    const double iou = std::min(1.0, area / box_area);
    const double score = iou * std::sqrt(static_cast<double>(r.count) / static_cast<double>(n));
    if (score > best_score) {
      best_score = score;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return keep;
  for (size_t i = 0; i < n; ++i) keep[i] = root[i] == best ? 1 : 0;
  return keep;
}

}  // namespace activemap::slam
