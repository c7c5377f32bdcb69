#include "activemap/slam/tracking/feature_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <opencv2/core.hpp>

namespace activemap::slam::tracking {

namespace {
// Bits that differ between two 32-byte ORB descriptors, four 64-bit words at a time
// (cv::norm on two row headers costs more in Mat bookkeeping than in counting).
int hamming32(const uint8_t* a, const uint8_t* b) {
  int bits = 0;
  for (int w = 0; w < 4; ++w) {
    uint64_t x = 0, y = 0;
    std::memcpy(&x, a + 8 * w, 8);
    std::memcpy(&y, b + 8 * w, 8);
    bits += __builtin_popcountll(x ^ y);
  }
  return bits;
}
bool is_orb_row(const cv::Mat& m) { return m.type() == CV_8U && m.rows == 1 && m.cols == 32 && m.isContinuous(); }
}  // namespace

int hamming(const cv::Mat& a, const cv::Mat& b) {
  if (is_orb_row(a) && is_orb_row(b)) return hamming32(a.ptr<uint8_t>(), b.ptr<uint8_t>());
  return static_cast<int>(cv::norm(a, b, cv::NORM_HAMMING));
}

namespace {
// Keypoints bucketed in square cells of the undistorted image.
struct KeypointGrid {
  static constexpr double kCell = 16.0;
  int cols = 0, rows = 0;
  std::vector<std::vector<int>> cells;
  KeypointGrid(const FrameFeatures& f, const PinholeCamera& K) {
    cols = std::max(1, static_cast<int>(std::ceil(K.width / kCell)));
    rows = std::max(1, static_cast<int>(std::ceil(K.height / kCell)));
    cells.resize(static_cast<size_t>(cols * rows));
    for (size_t i = 0; i < f.size(); ++i) {
      const int cx = std::clamp(static_cast<int>(f.uv[i].x() / kCell), 0, cols - 1);
      const int cy = std::clamp(static_cast<int>(f.uv[i].y() / kCell), 0, rows - 1);
      cells[static_cast<size_t>(cy * cols + cx)].push_back(static_cast<int>(i));
    }
  }
};

// Keeps the closest match per keypoint.
std::vector<Match> unique_by_keypoint(std::vector<Match> m, size_t n_keypoints) {
  std::vector<int> best(n_keypoints, -1);
  for (size_t i = 0; i < m.size(); ++i) {
    int& b = best[static_cast<size_t>(m[i].keypoint)];
    if (b < 0 || m[i].distance < m[static_cast<size_t>(b)].distance) b = static_cast<int>(i);
  }
  std::vector<Match> out;
  for (int b : best)
    if (b >= 0) out.push_back(m[static_cast<size_t>(b)]);
  return out;
}
}  // namespace

std::vector<Match> match_by_projection(const FrameFeatures& f, const PinholeCamera& K,
                                       const Isometry3& T_world_camera,
                                       const std::vector<MatchCandidate>& candidates,
                                       const MatchOptions& options, std::vector<uint64_t>* visible) {
  std::vector<Match> raw;
  if (f.size() == 0 || f.descriptors.rows != static_cast<int>(f.size())) return raw;
  const KeypointGrid grid(f, K);
  const Isometry3 T_cw = T_world_camera.inverse();
  const double r2 = options.radius_px * options.radius_px;
  const bool frame_orb = f.descriptors.type() == CV_8U && f.descriptors.cols == 32 && f.descriptors.isContinuous();
  for (const auto& c : candidates) {
    const bool orb_rows = frame_orb && is_orb_row(c.descriptor);
    const auto uv = K.project(T_cw * c.p_world);
    if (!uv || !K.inside(*uv)) continue;
    if (visible) visible->push_back(c.point_id);
    const int x0 = std::max(0, static_cast<int>((uv->x() - options.radius_px) / KeypointGrid::kCell));
    const int x1 = std::min(grid.cols - 1, static_cast<int>((uv->x() + options.radius_px) / KeypointGrid::kCell));
    const int y0 = std::max(0, static_cast<int>((uv->y() - options.radius_px) / KeypointGrid::kCell));
    const int y1 = std::min(grid.rows - 1, static_cast<int>((uv->y() + options.radius_px) / KeypointGrid::kCell));
    int best = std::numeric_limits<int>::max(), second = std::numeric_limits<int>::max(), best_i = -1;
    for (int gy = y0; gy <= y1; ++gy)
      for (int gx = x0; gx <= x1; ++gx)
        for (int i : grid.cells[static_cast<size_t>(gy * grid.cols + gx)]) {
          if ((f.uv[static_cast<size_t>(i)] - *uv).squaredNorm() > r2) continue;
          const int d = orb_rows ? hamming32(f.descriptors.ptr<uint8_t>(i), c.descriptor.ptr<uint8_t>())
                                   : hamming(f.descriptors.row(i), c.descriptor);
          if (d < best) {
            second = best;
            best = d;
            best_i = i;
          } else if (d < second) {
            second = d;
          }
        }
    if (best_i < 0 || best > options.max_distance) continue;
    if (second != std::numeric_limits<int>::max() && best > options.ratio * second) continue;
    raw.push_back({best_i, c.point_id, best});
  }
  return unique_by_keypoint(std::move(raw), f.size());
}

std::vector<Match> match_by_descriptor(const FrameFeatures& f, const std::vector<MatchCandidate>& candidates,
                                       const MatchOptions& options) {
  std::vector<Match> raw;
  if (f.size() == 0 || candidates.size() < 2 || f.descriptors.rows != static_cast<int>(f.size())) return raw;
  const bool frame_orb = f.descriptors.type() == CV_8U && f.descriptors.cols == 32 && f.descriptors.isContinuous();
  for (int i = 0; i < f.descriptors.rows; ++i) {
    const cv::Mat d = f.descriptors.row(i);
    int best = std::numeric_limits<int>::max(), second = best;
    size_t best_j = 0;
    for (size_t j = 0; j < candidates.size(); ++j) {
      const cv::Mat& cd = candidates[j].descriptor;
      const int h = frame_orb && is_orb_row(cd) ? hamming32(d.ptr<uint8_t>(), cd.ptr<uint8_t>()) : hamming(d, cd);
      if (h < best) {
        second = best;
        best = h;
        best_j = j;
      } else if (h < second) {
        second = h;
      }
    }
    if (best > options.max_distance || best > options.bf_ratio * second) continue;
    raw.push_back({i, candidates[best_j].point_id, best});
  }
  // One keypoint per point too: keep the closest.
  std::sort(raw.begin(), raw.end(), [](const Match& a, const Match& b) {
    return a.point_id != b.point_id ? a.point_id < b.point_id : a.distance < b.distance;
  });
  std::vector<Match> out;
  for (size_t i = 0; i < raw.size(); ++i)
    if (i == 0 || raw[i].point_id != raw[i - 1].point_id) out.push_back(raw[i]);
  std::sort(out.begin(), out.end(), [](const Match& a, const Match& b) { return a.keypoint < b.keypoint; });
  return out;
}

}  // namespace activemap::slam::tracking
