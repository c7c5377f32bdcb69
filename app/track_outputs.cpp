#include "track_outputs.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "activemap/pipeline/timing.hpp"
#include "activemap/slam/io/atomic_file.hpp"

namespace activemap::app {

namespace {
using pipeline::median_of;
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
}  // namespace

TrackSummary summarise(const std::vector<FrameLog>& log, const slam::tracking::Tracker* tracker) {
  TrackSummary s;
  std::vector<double> t, c, b;
  for (const auto& f : log) {
    ++s.frames;
    // Tracked: the tracker's own pose (not the prior), or a pose source's usable pose.
    if (f.usable && f.state != "lost_prior") ++s.tracked_frames;
    if (f.state != "skipped") t.push_back(f.track_ms);
    if (f.state != "skipped") c.push_back(f.track_cpu_ms);
    if (f.ba_ms > 0.0) b.push_back(f.ba_ms);
  }
  if (tracker) {
    s.keyframes = static_cast<int>(tracker->map().keyframes().size());
    s.points = static_cast<int>(tracker->map().points().size());
  } else {
    for (const auto& f : log) s.keyframes += f.keyframe ? 1 : 0;
  }
  s.track_ms_median = median_of(t);
  s.track_ms_mean = mean(t);
  s.track_cpu_ms_median = median_of(c);
  s.ba_ms_median = median_of(b);
  s.ba_ms_mean = mean(b);
  s.ba_ms_max = b.empty() ? 0.0 : *std::max_element(b.begin(), b.end());
  s.ba_runs = static_cast<int>(b.size());
  return s;
}

void write_tracking_log(const std::filesystem::path& file, const std::vector<FrameLog>& log) {
  std::ostringstream os;
  os << "# index timestamp state features matches inliers keyframe track_ms ba_ms note\n";
  char buf[256];
  for (const auto& f : log) {
    std::snprintf(buf, sizeof buf, "%llu %.6f %s %d %d %d %d %.3f %.3f ", static_cast<unsigned long long>(f.index),
                  f.timestamp, f.state.c_str(), f.features, f.matches, f.inliers, f.keyframe ? 1 : 0, f.track_ms,
                  f.ba_ms);
    os << buf << (f.note.empty() ? "-" : f.note) << '\n';
  }
  slam::io::write_file_atomic(file, os.str());
}

void write_cloud_ply(const std::filesystem::path& file, const slam::tracking::LocalMap& map) {
  std::vector<uint64_t> ids;
  for (const auto& [id, p] : map.points()) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  std::ostringstream os;
  os << "ply\nformat ascii 1.0\ncomment activemap point map, world frame, metres\nelement vertex " << ids.size()
     << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nproperty int observations\nend_header\n";
  char buf[160];
  for (uint64_t id : ids) {
    const auto& p = map.points().at(id);
    std::snprintf(buf, sizeof buf, "%.5f %.5f %.5f %d %d %d %d\n", p.p_world.x(), p.p_world.y(), p.p_world.z(),
                  p.colour[2], p.colour[1], p.colour[0], p.keyframe_observations);
    os << buf;
  }
  slam::io::write_file_atomic(file, os.str());
}

void write_ate_json(const std::filesystem::path& file, const slam::eval::TrajectoryErrors& e, const TrackSummary& s,
                    const std::string& source, bool same_world_frame) {
  nlohmann::json j;
  j["source"] = source;
  j["ate_rmse_m"] = e.ate_rmse_m;
  j["ate_mean_m"] = e.ate_mean_m;
  j["ate_median_m"] = e.ate_median_m;
  j["ate_max_m"] = e.ate_max_m;
  j["ate_unaligned_rmse_m"] = e.ate_unaligned_rmse_m;
  j["unaligned_meaningful"] = same_world_frame;
  j["rpe_trans_rmse_m"] = e.rpe_trans_rmse_m;
  j["rpe_rot_rmse_deg"] = e.rpe_rot_rmse_rad * 180.0 / M_PI;
  j["alignment"] = "SE(3) Horn/Umeyama (no scale) of estimated to true positions";
  j["pairs"] = e.pairs;
  j["frames"] = s.frames;
  j["tracked_frames"] = s.tracked_frames;
  j["keyframes"] = s.keyframes;
  j["map_points"] = s.points;
  j["track_ms_median"] = s.track_ms_median;
  j["track_ms_mean"] = s.track_ms_mean;
  j["track_cpu_ms_median"] = s.track_cpu_ms_median;
  j["ba_runs"] = s.ba_runs;
  j["ba_ms_median"] = s.ba_ms_median;
  j["ba_ms_mean"] = s.ba_ms_mean;
  j["ba_ms_max"] = s.ba_ms_max;
  std::vector<double> m(16);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[static_cast<size_t>(4 * r + c)] = e.T_truth_estimate.matrix()(r, c);
  j["T_truth_estimate_row_major"] = m;
  slam::io::write_file_atomic(file, j.dump(2) + "\n");
}

void write_trajectory_png(const std::filesystem::path& file, const slam::eval::TrajectoryPair& pair,
                          const slam::Isometry3& T_truth_estimate, const std::string& title) {
  constexpr int W = 800, H = 800, margin = 60;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<Eigen::Vector2d> truth, est;
  for (size_t i = 0; i < pair.truth.size(); ++i) {
    truth.push_back(pair.truth[i].T.translation().head<2>());
    est.push_back((T_truth_estimate * pair.estimate[i].T.translation()).head<2>());
  }
  if (truth.empty()) return;
  Eigen::Vector2d lo = truth[0], hi = truth[0];
  for (const auto* v : {&truth, &est})
    for (const auto& p : *v) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-3});
  const double scale = (W - 2 * margin) / span;
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(W / 2 + (p.x() - mid.x()) * scale),
                     static_cast<int>(H / 2 - (p.y() - mid.y()) * scale));
  };
  // Grid lines 1, 2 or 5 times a power of ten apart, at most about 10 across.
  double step = 1.0;
  for (double c : {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0})
    if (span / c <= 10) {
      step = c;
      break;
    }
  for (double x = std::floor((mid.x() - span) / step) * step; x < mid.x() + span; x += step) {
    const cv::Point a = px({x, mid.y() - span}), b = px({x, mid.y() + span});
    cv::line(img, a, b, cv::Scalar(230, 230, 230), 1);
  }
  for (double y = std::floor((mid.y() - span) / step) * step; y < mid.y() + span; y += step) {
    const cv::Point a = px({mid.x() - span, y}), b = px({mid.x() + span, y});
    cv::line(img, a, b, cv::Scalar(230, 230, 230), 1);
  }
  for (size_t i = 1; i < truth.size(); ++i) {
    cv::line(img, px(truth[i - 1]), px(truth[i]), cv::Scalar(60, 60, 60), 2, cv::LINE_AA);
    cv::line(img, px(est[i - 1]), px(est[i]), cv::Scalar(40, 40, 220), 2, cv::LINE_AA);
  }
  for (size_t i = 0; i < truth.size(); ++i) cv::line(img, px(truth[i]), px(est[i]), cv::Scalar(200, 160, 60), 1);
  cv::putText(img, title, {15, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "grey: truth   red: estimate   blue: error   top view x-y, grid " +
                       std::to_string(static_cast<int>(std::lround(step * 1000))) + " mm",
              {15, H - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<uint8_t> png;
  cv::imencode(".png", img, png);
  slam::io::write_file_atomic(file, png);
}

}  // namespace activemap::app
