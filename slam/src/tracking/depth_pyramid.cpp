#include "activemap/slam/tracking/depth_pyramid.hpp"

#include <cmath>
#include <limits>

namespace activemap::slam::tracking {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Halves a depth image: per 2x2 block, the mean of the valid depths within edge_ratio of
// the block's nearest valid depth (0 when none is valid).
cv::Mat downsample_depth(const cv::Mat& d, double edge_ratio) {
  cv::Mat out(d.rows / 2, d.cols / 2, CV_32F, cv::Scalar(0.0f));
  for (int y = 0; y < out.rows; ++y) {
    const float* r0 = d.ptr<float>(2 * y);
    const float* r1 = d.ptr<float>(2 * y + 1);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < out.cols; ++x) {
      const float v[4] = {r0[2 * x], r0[2 * x + 1], r1[2 * x], r1[2 * x + 1]};
      float nearest = std::numeric_limits<float>::infinity();
      for (float z : v)
        if (z > 0.0f && z < nearest) nearest = z;
      if (!std::isfinite(nearest)) continue;
      const float tol = static_cast<float>(edge_ratio) * nearest;
      float sum = 0.0f;
      int n = 0;
      for (float z : v)
        if (z > 0.0f && z - nearest <= tol) {
          sum += z;
          ++n;
        }
      o[x] = sum / static_cast<float>(n);
    }
  }
  return out;
}

// Valid depth in [min, max] m; NaN, infinity and out-of-range values become 0.
cv::Mat clean_depth(const cv::Mat& d, double min_m, double max_m) {
  cv::Mat out = d.clone();
  for (int y = 0; y < out.rows; ++y) {
    float* p = out.ptr<float>(y);
    for (int x = 0; x < out.cols; ++x)
      if (!(p[x] >= min_m && p[x] <= max_m)) p[x] = 0.0f;
  }
  return out;
}

void fill_geometry(DepthLevel* L, double edge_ratio) {
  const cv::Mat& d = L->depth;
  L->vertex.create(d.size(), CV_32FC3);
  L->normal.create(d.size(), CV_32FC3);
  L->vertex.setTo(cv::Scalar(kNaN, kNaN, kNaN));
  L->normal.setTo(cv::Scalar(kNaN, kNaN, kNaN));
  const auto& K = L->K;
  for (int y = 0; y < d.rows; ++y) {
    const float* dz = d.ptr<float>(y);
    auto* v = L->vertex.ptr<cv::Vec3f>(y);
    for (int x = 0; x < d.cols; ++x) {
      const float z = dz[x];
      if (z <= 0.0f) continue;
      v[x] = cv::Vec3f(static_cast<float>((x - K.cx) / K.fx) * z, static_cast<float>((y - K.cy) / K.fy) * z, z);
    }
  }
  // Normal: cross product of the central differences, when all four neighbours are valid
  // and close in depth to the centre.
  for (int y = 1; y + 1 < d.rows; ++y) {
    const auto* vu = L->vertex.ptr<cv::Vec3f>(y - 1);
    const auto* vc = L->vertex.ptr<cv::Vec3f>(y);
    const auto* vd = L->vertex.ptr<cv::Vec3f>(y + 1);
    auto* n = L->normal.ptr<cv::Vec3f>(y);
    for (int x = 1; x + 1 < d.cols; ++x) {
      const float z = vc[x][2];
      if (!(z > 0.0f)) continue;
      const cv::Vec3f* nb[4] = {&vc[x - 1], &vc[x + 1], &vu[x], &vd[x]};
      bool ok = true;
      for (const cv::Vec3f* q : nb)
        ok = ok && (*q)[2] > 0.0f && std::abs((*q)[2] - z) <= static_cast<float>(edge_ratio) * z;
      if (!ok) continue;
      const cv::Vec3f dx = vc[x + 1] - vc[x - 1];
      const cv::Vec3f dy = vd[x] - vu[x];
      cv::Vec3f c = dx.cross(dy);
      const float len = static_cast<float>(cv::norm(c));
      if (!(len > 0.0f)) continue;
      c /= len;
      if (c.dot(vc[x]) > 0.0f) c = -c;  // towards the camera
      n[x] = c;
    }
  }
}
}  // namespace

PinholeCamera half_resolution(const PinholeCamera& K) {
  PinholeCamera h;
  h.width = K.width / 2;
  h.height = K.height / 2;
  h.fx = K.fx / 2.0;
  h.fy = K.fy / 2.0;
  h.cx = (K.cx + 0.5) / 2.0 - 0.5;
  h.cy = (K.cy + 0.5) / 2.0 - 0.5;
  return h;
}

int DepthPyramid::valid_normals(size_t level) const {
  if (level >= levels.size()) return 0;
  int n = 0;
  const cv::Mat& m = levels[level].normal;
  for (int y = 0; y < m.rows; ++y) {
    const auto* p = m.ptr<cv::Vec3f>(y);
    for (int x = 0; x < m.cols; ++x) n += std::isfinite(p[x][0]) ? 1 : 0;
  }
  return n;
}

DepthPyramid build_depth_pyramid(const cv::Mat& depth_m, const PinholeCamera& K, const DepthPyramidOptions& o) {
  DepthPyramid pyr;
  if (depth_m.empty() || depth_m.type() != CV_32F || o.levels <= 0 || o.first_level < 0) return pyr;
  cv::Mat d = clean_depth(depth_m, o.min_depth_m, o.max_depth_m);
  PinholeCamera k = K;
  k.width = d.cols;
  k.height = d.rows;
  for (int i = 0; i < o.first_level && d.rows >= 4 && d.cols >= 4; ++i) {
    d = downsample_depth(d, o.edge_ratio);
    k = half_resolution(k);
  }
  for (int l = 0; l < o.levels && d.rows >= 8 && d.cols >= 8; ++l) {
    DepthLevel L;
    L.depth = d;
    L.K = k;
    fill_geometry(&L, o.edge_ratio);
    pyr.levels.push_back(std::move(L));
    d = downsample_depth(d, o.edge_ratio);
    k = half_resolution(k);
  }
  return pyr;
}

}  // namespace activemap::slam::tracking
