// The desk survey of the object strategy (desk_survey.hpp).
#include "activemap/slam/nbv/desk_survey.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace activemap::slam::nbv {

DeskSurvey::DeskSurvey(const Eigen::Vector2d& desk_min, const Eigen::Vector2d& desk_max, double desk_z,
                       const DeskSurveyOptions& options)
    : o_(options), min_(desk_min), z_(desk_z) {
  const Eigen::Vector2d size = desk_max - desk_min;
  if (!desk_min.allFinite() || !desk_max.allFinite() || !std::isfinite(desk_z) || size.minCoeff() <= 0.0 ||
      size.maxCoeff() > 10.0)
    throw std::invalid_argument("DeskSurvey: the desk needs finite corners, min < max, at most 10 m across");
  if (!(o_.cell_m >= 0.005) || !(o_.min_object_m > 0.0) || !(o_.min_object_px > 0.0) || !(o_.detect_p > 0.0) ||
      !(o_.detect_p <= 1.0) || !(o_.margin_px >= 0.0))
    throw std::invalid_argument("DeskSurvey: cell_m >= 0.005, min_object_m > 0, min_object_px > 0, "
                                "detect_p in (0, 1], margin_px >= 0");
  cols_ = std::max(1, static_cast<int>(std::ceil(size.x() / o_.cell_m)));
  rows_ = std::max(1, static_cast<int>(std::ceil(size.y() / o_.cell_m)));
  m_.assign(static_cast<size_t>(cols_) * rows_, 1.0);
}

double DeskSurvey::range_m(const PinholeCamera& K) const { return K.fx * o_.min_object_m / o_.min_object_px; }

Eigen::Vector3d DeskSurvey::cell_centre(int col, int row) const {
  return {min_.x() + (col + 0.5) * o_.cell_m, min_.y() + (row + 0.5) * o_.cell_m, z_};
}

template <class F>
void DeskSurvey::for_each_cell_in_view(const Isometry3& T_world_camera, const PinholeCamera& K, F&& f) const {
  if (m_.empty()) return;
  const Isometry3 T_camera_world = T_world_camera.inverse();
  const double range = range_m(K), range_sq = range * range;
  // Only cells within range of the camera's position can count.
  const Eigen::Vector3d eye = T_world_camera.translation();
  const double dz = eye.z() - z_;
  if (dz * dz >= range_sq) return;
  const double reach = std::sqrt(range_sq - dz * dz);
  const int c0 = std::max(0, static_cast<int>(std::floor((eye.x() - reach - min_.x()) / o_.cell_m)));
  const int c1 = std::min(cols_ - 1, static_cast<int>(std::floor((eye.x() + reach - min_.x()) / o_.cell_m)));
  const int r0 = std::max(0, static_cast<int>(std::floor((eye.y() - reach - min_.y()) / o_.cell_m)));
  const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((eye.y() + reach - min_.y()) / o_.cell_m)));
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const Eigen::Vector3d p_c = T_camera_world * cell_centre(c, r);
      if (p_c.squaredNorm() > range_sq) continue;
      const auto uv = K.project(p_c);
      if (!uv || uv->x() < o_.margin_px || uv->y() < o_.margin_px || uv->x() > K.width - 1 - o_.margin_px ||
          uv->y() > K.height - 1 - o_.margin_px)
        continue;
      f(static_cast<size_t>(r * cols_ + c));
    }
}

void DeskSurvey::add_frame(const Isometry3& T_world_camera, const PinholeCamera& K) {
  const double keep = 1.0 - o_.detect_p;
  for_each_cell_in_view(T_world_camera, K, [&](size_t i) { m_[i] *= keep; });
}

double DeskSurvey::gain(const Isometry3& T_world_camera, const PinholeCamera& K) const {
  double g = 0.0;
  for_each_cell_in_view(T_world_camera, K, [&](size_t i) { g += m_[i]; });
  return g * o_.detect_p;
}

double DeskSurvey::remaining() const {
  if (m_.empty()) return 0.0;
  double s = 0.0;
  for (double v : m_) s += v;
  return s / static_cast<double>(m_.size());
}

std::vector<Eigen::Vector3d> DeskSurvey::targets(int max_targets, double window_m, double min_mass) const {
  std::vector<Eigen::Vector3d> out;
  if (m_.empty() || max_targets <= 0) return out;
  const int w = std::clamp(static_cast<int>(std::lround(window_m / o_.cell_m)), 1, std::min(cols_, rows_));
  // Summed-area table of m: S(c, r) = sum over cells < (c, r).
  std::vector<double> S(static_cast<size_t>(cols_ + 1) * (rows_ + 1), 0.0);
  const auto at = [&](int c, int r) -> double& { return S[static_cast<size_t>(r) * (cols_ + 1) + c]; };
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) at(c + 1, r + 1) = mass(c, r) + at(c, r + 1) + at(c + 1, r) - at(c, r);
  std::vector<Eigen::Vector2i> taken;  // window corners already chosen
  for (int t = 0; t < max_targets; ++t) {
    double best = min_mass;
    int bc = -1, br = -1;
    for (int r = 0; r + w <= rows_; ++r)
      for (int c = 0; c + w <= cols_; ++c) {
        bool clear = true;
        for (const auto& k : taken)
          if (std::abs(k.x() - c) < w && std::abs(k.y() - r) < w) clear = false;
        if (!clear) continue;
        const double s = at(c + w, r + w) - at(c, r + w) - at(c + w, r) + at(c, r);
        if (s > best + 1e-12) best = s, bc = c, br = r;
      }
    if (bc < 0) break;
    taken.emplace_back(bc, br);
    out.emplace_back(min_.x() + (bc + 0.5 * w) * o_.cell_m, min_.y() + (br + 0.5 * w) * o_.cell_m, z_);
  }
  return out;
}

}  // namespace activemap::slam::nbv
