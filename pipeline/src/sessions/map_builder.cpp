#include "activemap/pipeline/map_builder.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "activemap/pipeline/timing.hpp"
#include "activemap/slam/frames/line_extractor.hpp"

namespace activemap::pipeline {

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool MapBuilderOptions::validate(std::string* why) const {
  if (up_world && (!up_world->allFinite() || up_world->norm() < 1e-9)) {
    *why = "up_world must be a finite, non-zero direction";
    return false;
  }
  for (double t : {max_tilt_known_up_deg, max_tilt_camera_up_deg})
    if (!(t > 0.0 && t <= 90.0)) {
      *why = "the table's tilt limits must be in (0, 90] deg";
      return false;
    }
  return true;
}

std::optional<slam::TablePlane> table_from_frame(const slam::RgbdFrame& f, const slam::Isometry3& T_wc,
                                                 const Eigen::Vector3d& up_world, double max_tilt_deg) {
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < f.depth.rows; v += 4)
    for (int u = 0; u < f.depth.cols; u += 4) {
      const float z = f.depth.at<float>(v, u);
      if (z > 0.0f && std::isfinite(z)) pts.push_back(T_wc * f.K.backproject(u, v, z));
    }
  slam::TablePlaneFitOptions po;
  po.up_hint = up_world;
  po.max_tilt_deg = max_tilt_deg;
  const slam::TablePlaneFit fit = slam::fit_table_plane(pts, po);
  if (!fit.ok) {
    spdlog::warn("table plane: {}; trying again on the next mapped frame", fit.why);
    return std::nullopt;
  }
  spdlog::info("table plane: normal ({:.4f} {:.4f} {:.4f}), d {:.4f} m, {} inliers, rms {:.1f} mm",
               fit.plane.normal.x(), fit.plane.normal.y(), fit.plane.normal.z(), fit.plane.d, fit.inliers.size(),
               fit.rms_m * 1e3);
  return fit.plane;
}

MapBuilder::MapBuilder(slam::objects::ShapeTable shapes, MapBuilderOptions options)
    : mapper_(std::move(shapes), options.mapper), options_(std::move(options)) {}

bool MapBuilder::add(const slam::RgbdFrame& frame, const slam::Isometry3& T_wc,
                     const std::vector<slam::LineSegment2>* lines) {
  const auto tm = Clock::now();
  if (!have_table_) {
    const bool known = options_.up_world.has_value();
    const Eigen::Vector3d up = known ? options_.up_world->normalized()
                                     : Eigen::Vector3d(T_wc.linear() * Eigen::Vector3d(0.0, -1.0, 0.0));
    if (const auto plane = table_from_frame(frame, T_wc, up,
                                            known ? options_.max_tilt_known_up_deg : options_.max_tilt_camera_up_deg)) {
      mapper_.set_table_plane(*plane);
      have_table_ = true;
    }
  }
  if (!have_table_) return false;  // no object points without the table (background removal)
  std::vector<slam::LineSegment2> own_lines;
  if (!lines) {
    cv::Mat gray;
    cv::cvtColor(frame.bgr, gray, cv::COLOR_BGR2GRAY);
    own_lines = slam::extract_lines(gray);
    lines = &own_lines;
  }
  const slam::MapperFrameReport rep = mapper_.add_keyframe(frame, T_wc, *lines);
  const double frame_s = seconds_since(tm);
  mapping_s_ += frame_s;
  ++mapped_frames_;
  association_ms_.push_back(rep.association_ms);
  isolation_ms_.push_back(rep.isolation_ms);
  initial_pose_ms_.push_back(rep.initial_pose_ms);
  optimise_ms_.push_back(rep.optimise_ms);
  frame_ms_.push_back(frame_s * 1e3);
  spdlog::info("frame {} (t {:.3f}): {} detections, {} associated, {} new, {} skipped, {} merged; {} objects, "
               "the largest seen {} points; {:.1f} ms",
               frame.index, frame.timestamp, rep.detections, rep.associated, rep.created, rep.skipped, rep.merged,
               mapper_.object_count(), rep.object_points, frame_s * 1e3);
  for (const auto& n : rep.notes) spdlog::debug("  {}", n);
  last_frame_ = frame;
  last_pose_ = T_wc;
  return true;
}

std::vector<std::pair<std::string, double>> MapBuilder::timings_s() const {
  spdlog::info("per mapped frame (median, ms): association {:.2f}, isolation forest {:.2f}, initial pose {:.2f}, "
               "optimisation {:.2f}, total {:.2f}",
               median_of(association_ms_), median_of(isolation_ms_), median_of(initial_pose_ms_),
               median_of(optimise_ms_), median_of(frame_ms_));
  return {{"mapping", mapping_s_},
          {"median_frame_association", 1e-3 * median_of(association_ms_)},
          {"median_frame_isolation_forest", 1e-3 * median_of(isolation_ms_)},
          {"median_frame_initial_pose", 1e-3 * median_of(initial_pose_ms_)},
          {"median_frame_optimisation", 1e-3 * median_of(optimise_ms_)},
          {"median_frame_total", 1e-3 * median_of(frame_ms_)}};
}

}  // namespace activemap::pipeline
