#include "activemap/slam/objects/yaw_line_score.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace activemap::slam::objects {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

double distance_to_line(const Eigen::Vector2d& p, const Eigen::Vector2d& origin,
                        const Eigen::Vector2d& dir) {
  const Eigen::Vector2d d = p - origin;
  return std::abs(d.x() * dir.y() - d.y() * dir.x());
}
}  // namespace

double undirected_angle_difference(double a, double b) {
  double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

std::vector<LineSegment2> merge_collinear_segments(const std::vector<LineSegment2>& lines,
                                                   const LineScoreOptions& o) {
  std::vector<LineSegment2> sorted;
  for (const auto& l : lines)
    if (l.a.allFinite() && l.b.allFinite() && l.length() > 0.0) sorted.push_back(l);
  std::sort(sorted.begin(), sorted.end(),
            [](const LineSegment2& x, const LineSegment2& y) { return x.length() > y.length(); });
  std::vector<LineSegment2> merged;
  for (const auto& s : sorted) {
    bool absorbed = false;
    for (auto& g : merged) {
      if (undirected_angle_difference(s.angle(), g.angle()) > o.merge_angle_deg * kDeg) continue;
      const Eigen::Vector2d dir = (g.b - g.a).normalized();
      if (distance_to_line(s.a, g.a, dir) > o.merge_distance_px ||
          distance_to_line(s.b, g.a, dir) > o.merge_distance_px)
        continue;
      const double L = g.length();
      const double ta = (s.a - g.a).dot(dir), tb = (s.b - g.a).dot(dir);
      const double smin = std::min(ta, tb), smax = std::max(ta, tb);
      const double gap = std::max(smin - L, -smax);  // > 0: separated by this much
      if (gap > o.merge_gap_px) continue;
      const double lo = std::min(0.0, smin), hi = std::max(L, smax);
      const Eigen::Vector2d origin = g.a;
      g.a = origin + lo * dir;
      g.b = origin + hi * dir;
      absorbed = true;
      break;
    }
    if (!absorbed) merged.push_back(s);
  }
  return merged;
}

std::vector<LineSegment2> select_object_lines(const std::vector<LineSegment2>& lines,
                                              const ImageBox& detection,
                                              const LineScoreOptions& o) {
  if (!detection.valid()) return {};
  const ImageBox grown = detection.grown(o.box_margin_px);
  std::vector<LineSegment2> inside;
  for (const auto& l : lines)
    if (l.a.allFinite() && l.b.allFinite() && grown.contains(l.a) && grown.contains(l.b))
      inside.push_back(l);
  std::vector<LineSegment2> out;
  for (const auto& l : merge_collinear_segments(inside, o))
    if (l.length() >= o.min_length_px) out.push_back(l);
  return out;
}

ProjectedEdges project_box_edges(const OrientedBox& box, const Isometry3& T_world_camera,
                                 const PinholeCamera& camera) {
  ProjectedEdges out;
  const Isometry3 T_camera_world = T_world_camera.inverse();
  const auto corners = box.corners_world();
  std::array<Eigen::Vector3d, 8> pc;
  for (int i = 0; i < 8; ++i) pc[i] = T_camera_world * corners[i];
  for (int e = 0; e < 12; ++e) {
    const auto [i, j] = kBoxEdges[e];
    if (pc[i].z() < 0.01 || pc[j].z() < 0.01) continue;
    const auto ui = camera.project(pc[i]), uj = camera.project(pc[j]);
    if (!ui || !uj || !ui->allFinite() || !uj->allFinite()) continue;
    if ((*uj - *ui).norm() < 1.0) continue;
    out.angle.push_back(LineSegment2{*ui, *uj}.angle());
    out.edge_index.push_back(e);
  }
  return out;
}

namespace {
// Best edge for a line: its index in `edges` and the angle error (rad); -1 when none.
std::pair<int, double> best_edge(const ProjectedEdges& edges, double line_angle) {
  int best = -1;
  double err = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < edges.angle.size(); ++k) {
    const double d = undirected_angle_difference(edges.angle[k], line_angle);
    if (d < err) {
      err = d;
      best = static_cast<int>(k);
    }
  }
  return {best, err};
}
}  // namespace

LineScore line_yaw_score(const OrientedBox& box, const Isometry3& T_world_camera,
                         const PinholeCamera& camera, const std::vector<LineSegment2>& lines,
                         const LineScoreOptions& o) {
  LineScore s;
  s.n_lines = static_cast<int>(lines.size());
  if (lines.empty()) return s;
  const ProjectedEdges edges = project_box_edges(box, T_world_camera, camera);
  if (edges.angle.empty()) return s;
  double sum_err_deg = 0.0;
  for (const auto& l : lines) {
    const auto [k, err] = best_edge(edges, l.angle());
    if (k >= 0 && err <= o.max_angle_deg * kDeg) {
      ++s.n_supporting;
      sum_err_deg += err / kDeg;
    }
  }
  if (s.n_supporting == 0) return s;
  s.mean_error_deg = sum_err_deg / s.n_supporting;
  s.score = (static_cast<double>(s.n_supporting) / s.n_lines) *
            (1.0 + 0.1 * (o.max_angle_deg - s.mean_error_deg));
  return s;
}

std::vector<double> supporting_line_yaws(const OrientedBox& box, const LineView& view,
                                         const LineScoreOptions& o) {
  std::vector<double> yaws;
  const auto lines = select_object_lines(view.lines, view.detection, o);
  if (lines.empty()) return yaws;
  const ProjectedEdges edges = project_box_edges(box, view.T_world_camera, view.camera);
  const auto corners = box.corners_world();
  const Eigen::Vector3d up = box.R_world_object.col(2);
  const Eigen::Vector3d origin = view.T_world_camera.translation();
  const Eigen::Matrix3d R_wc = view.T_world_camera.rotation();
  const PinholeCamera& cam = view.camera;
  for (const auto& l : lines) {
    const auto [k, err] = best_edge(edges, l.angle());
    if (k < 0 || err > o.max_angle_deg * kDeg) continue;
    const int e = edges.edge_index[k];
    if (e >= 8) continue;  // a vertical edge says nothing about the yaw
    const auto [ci, cj] = kBoxEdges[e];
    const Eigen::Vector3d q = 0.5 * (corners[ci] + corners[cj]);
    Eigen::Vector3d hit[2];
    bool ok = true;
    const Eigen::Vector2d ends[2] = {l.a, l.b};
    for (int m = 0; m < 2 && ok; ++m) {
      const Eigen::Vector3d d = R_wc * cam.backproject(ends[m].x(), ends[m].y(), 1.0);
      const double den = up.dot(d);
      if (std::abs(den) < 1e-9) {
        ok = false;
        break;
      }
      const double t = up.dot(q - origin) / den;
      if (!(t > 0.0)) ok = false;
      hit[m] = origin + t * d;
    }
    if (!ok) continue;
    const Eigen::Vector3d dir = hit[1] - hit[0];
    if (dir.head<2>().norm() < 1e-9) continue;
    yaws.push_back(std::atan2(dir.y(), dir.x()));
  }
  return yaws;
}

}  // namespace activemap::slam::objects
