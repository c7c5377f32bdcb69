#include "desk_depth_boxes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"

namespace activemap::testing {

std::optional<std::vector<Eigen::Vector3d>> groundtruth_cloud(const std::filesystem::path& tum_dir,
                                                              const DeskCloudOptions& options,
                                                              std::string* why) {
  hw::replay::TumReaderOptions ro;
  auto reader = hw::replay::TumFolderReader::open(tum_dir, ro, why);
  if (!reader) return std::nullopt;
  if (reader->groundtruth().empty()) {
    *why = tum_dir.string() + ": no groundtruth.txt";
    return std::nullopt;
  }
  std::vector<slam::eval::StampedPose> truth = reader->groundtruth();
  std::sort(truth.begin(), truth.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  std::vector<Eigen::Vector3d> cloud;
  std::vector<cv::Point2f> pixels,
      rays;  // the sampled pixels and their undistorted rays (x/z, y/z)
  for (size_t i = 0; i < reader->size(); i += static_cast<size_t>(options.frame_step)) {
    std::string frame_why;
    const auto frame = reader->read(i, &frame_why);
    if (!frame) continue;
    // The depth image's own time: its pixels were measured then.
    const auto T = slam::eval::interpolate_pose(truth, reader->entries()[i].t_depth);
    if (!T) continue;
    if (rays.empty()) {
      for (int v = 0; v < frame->depth.rows; v += options.pixel_step)
        for (int u = 0; u < frame->depth.cols; u += options.pixel_step) pixels.emplace_back(u, v);
      const cv::Matx33d K(frame->K.fx, 0, frame->K.cx, 0, frame->K.fy, frame->K.cy, 0, 0, 1);
      const std::vector<double> dist(frame->distortion.begin(), frame->distortion.end());
      cv::undistortPoints(pixels, rays, K, dist);
    }
    for (size_t k = 0; k < pixels.size(); ++k) {
      const float z =
          frame->depth.at<float>(static_cast<int>(pixels[k].y), static_cast<int>(pixels[k].x));
      if (!(z > 0.1f) || z > options.max_depth_m) continue;
      cloud.push_back(*T * Eigen::Vector3d(rays[k].x * z, rays[k].y * z, z));
    }
  }
  if (cloud.empty()) {
    *why = tum_dir.string() + ": no depth with a ground-truth pose";
    return std::nullopt;
  }
  return cloud;
}

TableFit fit_table(const std::vector<Eigen::Vector3d>& cloud, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, cloud.size() - 1);
  const double max_tilt_cos = std::cos(25.0 * M_PI / 180.0);
  TableFit best;
  const size_t step = std::max<size_t>(1, cloud.size() / 20000);  // score on about 20k points
  for (int it = 0; it < 400; ++it) {
    const Eigen::Vector3d a = cloud[pick(rng)], b = cloud[pick(rng)], c = cloud[pick(rng)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    if (n.z() < 0) n = -n;
    if (n.z() < max_tilt_cos) continue;
    const double d = -n.dot(a);
    int inliers = 0;
    for (size_t i = 0; i < cloud.size(); i += step) inliers += std::abs(n.dot(cloud[i]) + d) < 0.01;
    if (inliers > best.inliers) best = {n, d, inliers};
  }
  // Least squares on the inliers (all points).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<const Eigen::Vector3d*> in;
  for (const auto& p : cloud)
    if (std::abs(best.height(p)) < 0.01) in.push_back(&p);
  if (in.size() < 3) return best;
  for (const auto* p : in) mean += *p;
  mean /= static_cast<double>(in.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto* p : in) C += (*p - mean) * (*p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.z() < 0) n = -n;
  return {n, -n.dot(mean), static_cast<int>(in.size())};
}

std::vector<DepthBox> boxes_above_table(const std::vector<Eigen::Vector3d>& cloud,
                                        const TableFit& table, const DepthBoxOptions& o) {
  struct Cell {
    int points = 0;
    std::vector<double> heights;
    int component = -1;
  };
  std::map<std::pair<int, int>, Cell> cells;
  for (const auto& p : cloud) {
    const double h = table.height(p);
    if (h < o.min_height_m || h > o.max_height_m) continue;
    if (!o.window.isEmpty() && !o.window.contains(p.head<2>())) continue;
    Cell& c = cells[{static_cast<int>(std::floor(p.x() / o.cell_m)),
                     static_cast<int>(std::floor(p.y() / o.cell_m))}];
    ++c.points;
    c.heights.push_back(h);
  }
  std::vector<DepthBox> boxes;
  int next = 0;
  for (auto& [key, cell] : cells) {
    if (cell.points < o.min_points_per_cell || cell.component >= 0) continue;
    // Flood the 8-connected cells of enough points.
    std::vector<std::pair<int, int>> todo{key}, members;
    cell.component = next;
    while (!todo.empty()) {
      const auto k = todo.back();
      todo.pop_back();
      members.push_back(k);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          auto it = cells.find({k.first + dx, k.second + dy});
          if (it == cells.end() || it->second.component >= 0 ||
              it->second.points < o.min_points_per_cell)
            continue;
          it->second.component = next;
          todo.push_back(it->first);
        }
    }
    ++next;
    if (static_cast<int>(members.size()) < o.min_cells) continue;
    std::vector<cv::Point2f> centres;
    std::vector<double> heights;
    DepthBox b;
    for (const auto& k : members) {
      centres.emplace_back(static_cast<float>((k.first + 0.5) * o.cell_m),
                           static_cast<float>((k.second + 0.5) * o.cell_m));
      const Cell& c = cells[k];
      heights.insert(heights.end(), c.heights.begin(), c.heights.end());
      b.points += c.points;
    }
    const cv::RotatedRect r = cv::minAreaRect(centres);
    std::sort(heights.begin(), heights.end());
    const double top = heights[static_cast<size_t>(o.top_quantile * (heights.size() - 1))];
    b.cells = static_cast<int>(members.size());
    b.yaw_rad = r.angle * M_PI / 180.0;
    b.size = Eigen::Vector3d(r.size.width + o.cell_m, r.size.height + o.cell_m, top);
    const Eigen::Vector2d xy(r.center.x, r.center.y);
    // The table's height under the centre, then half the box's height above it (along z:
    // the table is within a few degrees of level).
    const double z_table =
        -(table.normal.x() * xy.x() + table.normal.y() * xy.y() + table.d) / table.normal.z();
    b.centre = Eigen::Vector3d(xy.x(), xy.y(), z_table + top / 2.0);
    boxes.push_back(b);
  }
  std::sort(boxes.begin(), boxes.end(),
            [](const DepthBox& a, const DepthBox& b) { return a.cells > b.cells; });
  return boxes;
}

std::optional<DepthBox> box_in_window(const std::vector<Eigen::Vector3d>& cloud,
                                      const TableFit& table, const Eigen::AlignedBox2d& window,
                                      DepthBoxOptions options) {
  options.window = window;
  options.min_cells = 1;
  const auto boxes = boxes_above_table(cloud, table, options);
  if (boxes.empty()) return std::nullopt;
  return boxes.front();
}

std::optional<DepthCylinder> cylinder_in_window(const std::vector<Eigen::Vector3d>& cloud,
                                                const TableFit& table,
                                                const Eigen::AlignedBox2d& window,
                                                double band_low_m, double band_high_m) {
  std::vector<Eigen::Vector2d> band;
  for (const auto& p : cloud) {
    const double h = table.height(p);
    if (h >= band_low_m && h <= band_high_m && window.contains(p.head<2>()))
      band.push_back(p.head<2>());
  }
  if (band.size() < 50) return std::nullopt;
  // x^2 + y^2 + a x + b y + c = 0.
  Eigen::MatrixXd A(band.size(), 3);
  Eigen::VectorXd rhs(band.size());
  for (size_t i = 0; i < band.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) << band[i].x(), band[i].y(), 1.0;
    rhs(static_cast<Eigen::Index>(i)) = -band[i].squaredNorm();
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(rhs);
  const Eigen::Vector2d c(-s(0) / 2.0, -s(1) / 2.0);
  const double r = std::sqrt(std::max(0.0, c.squaredNorm() - s(2)));
  std::vector<double> heights;
  for (const auto& p : cloud) {
    const double h = table.height(p);
    if (h > band_low_m && h <= band_high_m + 0.01 && (p.head<2>() - c).norm() <= r)
      heights.push_back(h);
  }
  if (heights.empty()) return std::nullopt;
  std::sort(heights.begin(), heights.end());
  DepthCylinder out;
  out.height_m = heights[static_cast<size_t>(0.98 * (heights.size() - 1))];
  out.diameter_m = 2.0 * r;
  const double z_table =
      -(table.normal.x() * c.x() + table.normal.y() * c.y() + table.d) / table.normal.z();
  out.centre = Eigen::Vector3d(c.x(), c.y(), z_table + out.height_m / 2.0);
  out.points = static_cast<int>(band.size());
  return out;
}

}  // namespace activemap::testing
